/* Tests for firmware/behaviours/neighbourhood.c: Alg. 9 over scripted dirt
 * readings: hold over dirt, turn to the dirtiest camera, margin, window;
 * gaps and the reaction to a stall. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/heuristic.h"
#include "bhv_test.h"
#include "behaviours/neighbourhood.h"
#include "hal_fake.h"
#include "util/fw_math.h"

#define EPS 1e-5f
#define TICK_MS 50u

typedef struct fixture {
    neighbourhood_config_t cfg;
    target_reaching_config_t reach;
    diff_drive_config_t drive;
    neighbourhood_state_t st;
    sense_t s;
} fixture_t;

static void setup(fixture_t *f, float front, float left, float back, float right)
{
    f->cfg = neighbourhood_default_config();
    f->reach = target_reaching_default_config();
    f->drive = diff_drive_default_config();
    f->s = (sense_t){ 0 };
    f->s.dirt[HAL_DIRT_FRONT] = front;
    f->s.dirt[HAL_DIRT_LEFT] = left;
    f->s.dirt[HAL_DIRT_BACK] = back;
    f->s.dirt[HAL_DIRT_RIGHT] = right;
    neighbourhood_enter(&f->st, &f->s);
}

static body_twist_t step(fixture_t *f)
{
    f->s.now_ms += TICK_MS;
    return neighbourhood_step(&f->st, &f->cfg, &f->reach, &f->drive, &f->s);
}

/* Steps until just before the first check (19 of the 20 readings). */
static void run_to_before_check(fixture_t *f)
{
    const unsigned n = f->cfg.check_period_ms / TICK_MS - 1u;
    for (unsigned k = 0; k < n; ++k) {
        const body_twist_t t = step(f);
        assert_float_equal(t.v_mps, 0.5f, EPS);
        assert_float_equal(t.omega_radps, 0.0f, 0.0f);
    }
}

static void test_defaults_are_v_max_and_a_threshold_above_a_cleaned_pass(void **state)
{
    (void)state;
    const neighbourhood_config_t cfg = neighbourhood_default_config();
    assert_float_equal(cfg.v_mps, 0.5f, EPS);
    assert_true(cfg.t_neigh > 0.851f && cfg.t_neigh < 1.0f); /* 1 − 0.149 < T_neigh */
    assert_int_equal(cfg.check_period_ms, 1000u);
}

static void test_camera_bearings_are_front_left_back_right(void **state)
{
    (void)state;
    assert_float_equal(neighbourhood_camera_bearing_rad(HAL_DIRT_FRONT), 0.0f, EPS);
    assert_float_equal(neighbourhood_camera_bearing_rad(HAL_DIRT_LEFT), FW_HALF_PI, EPS);
    assert_float_equal(neighbourhood_camera_bearing_rad(HAL_DIRT_BACK), FW_PI, EPS);
    assert_float_equal(neighbourhood_camera_bearing_rad(HAL_DIRT_RIGHT), -FW_HALF_PI, EPS);
}

static void test_dirt_ahead_above_t_neigh_holds_the_direction_even_if_a_side_is_dirtier(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, 0.95f, 1.0f, 0.2f, 0.2f);
    for (unsigned k = 0; k < 60u; ++k) { /* three checks */
        const body_twist_t t = step(&f);
        assert_float_equal(t.v_mps, 0.5f, EPS);
        assert_float_equal(t.omega_radps, 0.0f, 0.0f); /* line 6 */
    }
    assert_int_equal(f.st.turns, 0);
    assert_float_equal(f.st.expected[HAL_DIRT_LEFT], 1.0f, EPS);
}

static void test_clean_ahead_turns_on_the_spot_towards_the_dirtiest_camera(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, 0.3f, 0.2f, 0.5f, 0.8f);
    run_to_before_check(&f);
    const body_twist_t t = step(&f); /* 20th reading: the check */
    assert_int_equal(f.st.phase, NEIGHBOURHOOD_TURN);
    assert_int_equal(f.st.turns, 1);
    assert_float_equal(f.st.expected[HAL_DIRT_FRONT], 0.3f, EPS);
    assert_float_equal(f.st.expected[HAL_DIRT_RIGHT], 0.8f, EPS);
    assert_float_equal(f.st.target_heading_rad, -FW_HALF_PI, EPS); /* right */
    assert_float_equal(t.v_mps, 0.0f, EPS);
    assert_float_equal(t.omega_radps, -0.66f, EPS); /* clockwise at Ω_max */
    /* Facing the new direction it drives straight again. */
    f.s.heading_rad = -FW_HALF_PI;
    const body_twist_t t2 = step(&f);
    assert_int_equal(f.st.phase, NEIGHBOURHOOD_MOVE);
    assert_float_equal(t2.v_mps, 0.5f, EPS);
    assert_float_equal(t2.omega_radps, 0.0f, 0.0f);
}

static void test_left_is_a_quarter_turn_and_back_a_half_turn_from_the_current_heading(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, 0.1f, 0.9f, 0.2f, 0.2f);
    f.s.heading_rad = 1.0f;
    run_to_before_check(&f);
    const body_twist_t t = step(&f);
    assert_float_equal(f.st.target_heading_rad, 1.0f + FW_HALF_PI, EPS);
    assert_float_equal(t.omega_radps, 0.66f, EPS);

    setup(&f, 0.1f, 0.2f, 0.9f, 0.2f);
    f.s.heading_rad = 2.0f;
    run_to_before_check(&f);
    step(&f);
    assert_float_equal(f.st.target_heading_rad, 2.0f + FW_PI - FW_TWO_PI, EPS); /* wrapped */
}

static void test_a_side_within_the_margin_of_the_front_does_not_turn(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, 0.5f, 0.2f, 0.2f, 0.54f); /* 0.54 < 0.5 + 0.05 */
    for (unsigned k = 0; k < 40u; ++k) {
        assert_float_equal(step(&f).omega_radps, 0.0f, 0.0f);
    }
    assert_int_equal(f.st.turns, 0);
}

static void test_the_check_uses_the_mean_over_the_period_not_one_reading(void **state)
{
    (void)state;
    fixture_t f;
    /* One reading of 1.0 among 19 of 0.5: mean 0.525, within the margin. */
    setup(&f, 0.5f, 0.5f, 0.5f, 1.0f);
    step(&f);
    f.s.dirt[HAL_DIRT_RIGHT] = 0.5f;
    for (unsigned k = 1; k < 20u; ++k) {
        step(&f);
    }
    assert_float_equal(f.st.expected[HAL_DIRT_RIGHT], 0.525f, EPS);
    assert_int_equal(f.st.turns, 0);
    /* Four of 1.0 in the next window: mean 0.6 > 0.55, a turn right. */
    f.s.dirt[HAL_DIRT_RIGHT] = 1.0f;
    for (unsigned k = 0; k < 4u; ++k) {
        step(&f);
    }
    f.s.dirt[HAL_DIRT_RIGHT] = 0.5f;
    for (unsigned k = 4; k < 20u; ++k) {
        step(&f);
    }
    assert_float_equal(f.st.expected[HAL_DIRT_RIGHT], 0.6f, EPS);
    assert_int_equal(f.st.turns, 1);
    assert_int_equal(f.st.phase, NEIGHBOURHOOD_TURN);
}

static void test_a_turn_that_cannot_finish_ends_at_its_timeout(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, 0.1f, 0.9f, 0.1f, 0.1f);
    run_to_before_check(&f);
    step(&f); /* the turn starts; the heading never changes */
    const unsigned n = f.cfg.turn_timeout_ms / TICK_MS;
    for (unsigned k = 1; k < n; ++k) {
        assert_float_equal(step(&f).omega_radps, 0.66f, EPS);
    }
    const body_twist_t t = step(&f);
    assert_int_equal(f.st.phase, NEIGHBOURHOOD_MOVE);
    assert_float_equal(t.v_mps, 0.5f, EPS);
    assert_float_equal(t.omega_radps, 0.0f, 0.0f);
}

static void test_a_gap_ahead_ends_a_turn_and_the_robot_drives_on(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, 0.1f, 0.9f, 0.1f, 0.1f);
    run_to_before_check(&f);
    step(&f); /* a turn left starts */
    assert_int_equal(f.st.phase, NEIGHBOURHOOD_TURN);
    f.s.gap[HAL_GAP_FRONT] = true; /* Alg. 5 takes over */
    const body_twist_t t = step(&f);
    assert_int_equal(f.st.phase, NEIGHBOURHOOD_MOVE);
    assert_float_equal(t.v_mps, 0.5f, EPS);
    assert_float_equal(t.omega_radps, 0.0f, 0.0f);
    assert_int_equal(f.st.samples, 1); /* a new window */
}

static void test_blocked_turns_to_the_dirtiest_of_back_left_right_and_back_on_a_tie(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, 0.9f, 0.2f, 0.3f, 0.6f);
    neighbourhood_blocked(&f.st, &f.cfg, &f.s);
    assert_int_equal(f.st.phase, NEIGHBOURHOOD_TURN);
    assert_float_equal(f.st.target_heading_rad, -FW_HALF_PI, EPS); /* right */
    setup(&f, 0.9f, 0.0f, 0.0f, 0.0f); /* a cleaned corner: all alike */
    neighbourhood_blocked(&f.st, &f.cfg, &f.s);
    assert_float_equal(f.st.target_heading_rad, FW_PI, EPS); /* back, the way out */
}

static void test_blocked_leaves_out_a_side_with_an_obstacle_and_the_back_over_a_gap(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, 0.0f, 0.2f, 0.3f, 0.6f);
    f.s.ir[9] = 0.7f; /* right, 0.16 m: blocked */
    f.s.gap[HAL_GAP_BACK] = true;
    neighbourhood_blocked(&f.st, &f.cfg, &f.s);
    assert_float_equal(f.st.target_heading_rad, FW_HALF_PI, EPS); /* left, the one free way */
    f.s.ir[3] = 0.7f; /* and left too: all blocked, the back is over a gap: left */
    neighbourhood_blocked(&f.st, &f.cfg, &f.s);
    assert_float_equal(f.st.target_heading_rad, FW_HALF_PI, EPS);
}

static void test_dispatch_runs_neighbourhood_search(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    const bhv_config_t cfg = bhv_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    sense_t s = { 0 };
    const neighbours_t none = { .count = 0u, .replaced = 0u };
    const target_reaching_config_t reach = target_reaching_default_config();
    const bhv_test_ctx_t ctx = { &fake.hal, &s, &none, &drive, &cfg, &reach, NULL };
    bhv_state_t st;
    assert_true(bhv_implemented(BHV_NEIGHBOURHOOD));
    assert_true(bhv_test_enter(&st, BHV_NEIGHBOURHOOD, &ctx));
    s.now_ms = TICK_MS;
    bhv_output_t out;
    bhv_test_step(&st, &ctx, &out);
    assert_float_equal(out.cmd.v_mps, cfg.neighbourhood.v_mps, EPS);
    assert_float_equal(out.cmd.omega_radps, 0.0f, 0.0f);
    assert_true(out.avoid_collisions);
    assert_true(out.avoid_gaps);
    assert_int_equal(fake.random_calls, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults_are_v_max_and_a_threshold_above_a_cleaned_pass),
        cmocka_unit_test(test_camera_bearings_are_front_left_back_right),
        cmocka_unit_test(test_dirt_ahead_above_t_neigh_holds_the_direction_even_if_a_side_is_dirtier),
        cmocka_unit_test(test_clean_ahead_turns_on_the_spot_towards_the_dirtiest_camera),
        cmocka_unit_test(test_left_is_a_quarter_turn_and_back_a_half_turn_from_the_current_heading),
        cmocka_unit_test(test_a_side_within_the_margin_of_the_front_does_not_turn),
        cmocka_unit_test(test_the_check_uses_the_mean_over_the_period_not_one_reading),
        cmocka_unit_test(test_a_turn_that_cannot_finish_ends_at_its_timeout),
        cmocka_unit_test(test_a_gap_ahead_ends_a_turn_and_the_robot_drives_on),
        cmocka_unit_test(test_blocked_turns_to_the_dirtiest_of_back_left_right_and_back_on_a_tie),
        cmocka_unit_test(test_blocked_leaves_out_a_side_with_an_obstacle_and_the_back_over_a_gap),
        cmocka_unit_test(test_dispatch_runs_neighbourhood_search),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
