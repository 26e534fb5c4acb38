/* Tests for firmware/behaviours/docking.c: approach, align, creep and the
 * LED handshake, by hand through the fake HAL. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/docking.h"
#include "bhv_test.h"
#include "hal_fake.h"

#define EPS 1e-4f
#define PI 3.14159265f

typedef struct fx {
    hal_fake_t fake;
    docking_config_t cfg;
    target_reaching_config_t reach;
    diff_drive_config_t drive;
    docking_t d;
    sense_t s;
    body_twist_t cmd;
} fx_t;

/* A partner at the origin, docked to facing −x: the approach point is
 * d_dock + approach_extra = 0.895 m along +x. */
static void setup(fx_t *f, float x, float heading)
{
    hal_fake_init(&f->fake);
    f->cfg = docking_default_config();
    f->reach = target_reaching_default_config();
    f->drive = diff_drive_default_config();
    f->s = (sense_t){ 0 };
    f->s.position = (hal_position_t){ x, 0.0f };
    f->s.heading_rad = heading;
    docking_start(&f->d, &f->s, 0.0f, 0.0f, PI);
}

/* One docking tick; the gripper command is applied to the fake HAL as the
 * robot would. */
static docking_phase_t step(fx_t *f)
{
    bhv_output_t out = { .gripper = BHV_GRIPPER_KEEP };
    const docking_phase_t ph = docking_step(&f->d, &f->cfg, &f->reach, &f->drive, &f->s, &f->cmd, &out.gripper);
    bhv_test_apply(&f->fake.hal, &out);
    return ph;
}

static void test_default_spacing_is_inside_the_gripper_reach_and_wider_than_a_gap(void **state)
{
    (void)state;
    const docking_config_t c = docking_default_config();
    assert_true(c.d_dock_m >= 0.55f && c.d_dock_m <= 0.75f); /* hal_sim: 0.6 + [−0.05, 0.15] */
    assert_true(c.d_dock_m > 0.67f);                         /* §3.3 gap width */
    assert_true(c.d_dock_m + c.approach_extra_m > 0.75f);    /* the approach point is out of reach */
}

static void test_far_off_it_drives_to_the_approach_point_at_v_max(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 3.0f, PI); /* 2.105 m behind the approach point, facing it */
    assert_int_equal(step(&f), DOCKING_APPROACH);
    assert_float_equal(f.cmd.v_mps, 0.5f, EPS);      /* Eq. 3.3 saturates at V_max */
    assert_float_equal(f.cmd.omega_radps, 0.0f, EPS);
    assert_float_equal(docking_to_approach_m(&f.d, &f.cfg, &f.s), 2.105f, EPS);
}

static void test_at_the_approach_point_it_turns_on_the_spot(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 0.895f, 0.5f * PI);
    assert_int_equal(step(&f), DOCKING_ALIGN);
    assert_float_equal(f.cmd.v_mps, 0.0f, EPS);
    assert_float_equal(f.cmd.omega_radps, 0.66f, EPS); /* 6 · π/2 capped at Ω_max */
}

static void test_it_connects_only_to_green(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 0.895f, PI);
    f.s.gripper_camera = HAL_LED_OFF; /* nobody in reach: creep */
    assert_int_equal(step(&f), DOCKING_CREEP);
    assert_float_equal(f.cmd.v_mps, 0.05f, EPS);
    assert_int_equal(f.fake.connect_calls, 0);
    f.s.gripper_camera = HAL_LED_RED; /* in reach, not docked: wait */
    assert_int_equal(step(&f), DOCKING_CREEP);
    assert_float_equal(f.cmd.v_mps, 0.0f, EPS);
    assert_int_equal(f.fake.connect_calls, 0);
    assert_int_equal(f.d.waits, 1);
    f.s.gripper_camera = HAL_LED_GREEN; /* rule 7 */
    assert_int_equal(step(&f), DOCKING_DONE);
    assert_int_equal(f.fake.connect_calls, 1);
    assert_int_equal(f.fake.gripper, HAL_GRIPPER_CONNECTED);
}

/* Docking ends with the connect command: a refusal is not retried here but
 * shows in the next snapshot as an open gripper (the line machinery lets go,
 * test_line.c). Held partners are waited for. */
static void test_a_refused_connect_still_ends_docking_and_held_partners_are_waited_for(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 0.895f, PI);
    f.fake.connect_result = HAL_ERR_NOT_ALIGNED;
    f.s.gripper_camera = HAL_LED_GREEN;
    assert_int_equal(step(&f), DOCKING_DONE);
    assert_int_equal(f.fake.connect_calls, 1);
    assert_int_equal(f.fake.gripper, HAL_GRIPPER_OPEN);
    setup(&f, 0.895f, PI);
    f.d.hold = true; /* the robot ahead is not there yet */
    f.s.gripper_camera = HAL_LED_OFF;
    assert_int_equal(step(&f), DOCKING_CREEP);
    assert_float_equal(f.cmd.v_mps, 0.0f, EPS);
}

static void test_off_the_docking_line_it_approaches_again(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 0.895f, PI);
    assert_int_equal(step(&f), DOCKING_CREEP);
    f.s.position.y_m = 0.2f; /* pushed sideways, more than 2 · 5 cm */
    assert_int_equal(step(&f), DOCKING_APPROACH);
}

static void test_at_the_partner_without_a_connection_it_fails(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 0.895f, PI);
    assert_int_equal(step(&f), DOCKING_CREEP);
    f.s.position.x_m = 0.59f; /* closer than creep_min 0.6 m, camera sees nothing */
    assert_int_equal(step(&f), DOCKING_FAILED);
}

static void test_every_attempt_times_out(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 3.0f, PI);
    f.s.now_ms = 59999u;
    assert_int_equal(step(&f), DOCKING_APPROACH);
    f.s.now_ms = 60000u; /* 60 s */
    assert_int_equal(step(&f), DOCKING_FAILED);
    assert_float_equal(f.cmd.v_mps, 0.0f, EPS);
}

static void test_handshake_colours_and_release(void **state)
{
    (void)state;
    bhv_output_t out = { .led_set = false, .gripper = BHV_GRIPPER_KEEP };
    docking_signal(&out, false);
    assert_true(out.led_set);
    assert_int_equal(out.led, HAL_LED_RED);
    docking_signal(&out, true);
    assert_int_equal(out.led, HAL_LED_GREEN); /* §5.4.2 rule 6 */
    sense_t s = { 0 };
    s.gripper = HAL_GRIPPER_CONNECTED;
    out = (bhv_output_t){ .led_set = false, .gripper = BHV_GRIPPER_KEEP };
    docking_release(&out, &s);
    assert_int_equal(out.gripper, BHV_GRIPPER_RELEASE);
    assert_true(out.led_set);
    assert_int_equal(out.led, HAL_LED_OFF);
    s.gripper = HAL_GRIPPER_OPEN;
    out = (bhv_output_t){ .led_set = false, .gripper = BHV_GRIPPER_KEEP };
    docking_release(&out, &s);
    assert_int_equal(out.gripper, BHV_GRIPPER_KEEP); /* nothing held, nothing released */
    assert_int_equal(out.led, HAL_LED_OFF);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_spacing_is_inside_the_gripper_reach_and_wider_than_a_gap),
        cmocka_unit_test(test_far_off_it_drives_to_the_approach_point_at_v_max),
        cmocka_unit_test(test_at_the_approach_point_it_turns_on_the_spot),
        cmocka_unit_test(test_it_connects_only_to_green),
        cmocka_unit_test(test_a_refused_connect_still_ends_docking_and_held_partners_are_waited_for),
        cmocka_unit_test(test_off_the_docking_line_it_approaches_again),
        cmocka_unit_test(test_at_the_partner_without_a_connection_it_fails),
        cmocka_unit_test(test_every_attempt_times_out),
        cmocka_unit_test(test_handshake_colours_and_release),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
