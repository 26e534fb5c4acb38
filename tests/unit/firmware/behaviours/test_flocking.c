/* Tests for firmware/behaviours/flocking.c: the §4.3.5 target by hand. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/flocking.h"
#include "bhv_test.h"
#include "behaviours/heuristic.h"
#include "hal_fake.h"

#include <math.h>

#define EPS 1e-4f

static neighbour_t mate(uint16_t id, float x, float y, float o, int8_t heuristic)
{
    neighbour_t b = { .id = id, .heuristic = heuristic, .state = 0, .x_m = x, .y_m = y, .heading_rad = o, .heard_ms = 0u };
    return b;
}

typedef struct fx {
    flocking_config_t cfg;
    target_reaching_config_t reach;
    diff_drive_config_t drive;
    flocking_state_t st;
    neighbours_t nbrs;
    sense_t s;
} fx_t;

static fx_t make(void)
{
    fx_t f;
    f.cfg = flocking_default_config();
    f.reach = target_reaching_default_config();
    f.drive = diff_drive_default_config();
    flocking_enter(&f.st);
    neighbours_init(&f.nbrs);
    f.s = (sense_t){ 0 };
    return f;
}

static void test_default_s_is_table_4_2(void **state)
{
    (void)state;
    const flocking_config_t c = flocking_default_config();
    assert_float_equal(c.s_x, 0.5f, EPS);
    assert_float_equal(c.s_z, 0.5f, EPS);
}

static void test_alone_it_runs_straight_ahead(void **state)
{
    (void)state;
    fx_t f = make();
    f.s.position = (hal_position_t){ 1.0f, 2.0f };
    f.s.heading_rad = 1.5707963f;
    const body_twist_t t = flocking_step(&f.st, &f.cfg, &f.reach, &f.drive, &f.s, &f.nbrs, BHV_FLOCKING);
    assert_int_equal(f.st.teammates, 0);
    assert_float_equal(f.st.target_x_m, 1.0f, EPS);
    assert_float_equal(f.st.target_y_m, 2.5f, EPS); /* 0.5 m ahead, heading +y */
    assert_float_equal(t.v_mps, 0.5f, EPS);
    assert_float_equal(t.omega_radps, 0.0f, EPS);
}

static void test_target_is_mean_position_plus_s_along_mean_orientation(void **state)
{
    (void)state;
    fx_t f = make();
    const neighbour_t a = mate(2, 2.0f, 0.0f, 0.0f, BHV_FLOCKING);
    const neighbour_t b = mate(3, 2.0f, 2.0f, 1.5707963f, BHV_FLOCKING);
    const neighbour_t other = mate(4, -1.0f, 0.0f, 3.0f, BHV_EXPLORING); /* not flocking */
    const neighbour_t far = mate(5, 9.0f, 0.0f, 3.0f, BHV_FLOCKING);     /* beyond 5 m */
    neighbours_heard(&f.nbrs, &a, 0u);
    neighbours_heard(&f.nbrs, &b, 0u);
    neighbours_heard(&f.nbrs, &other, 0u);
    neighbours_heard(&f.nbrs, &far, 0u);
    flocking_step(&f.st, &f.cfg, &f.reach, &f.drive, &f.s, &f.nbrs, BHV_FLOCKING);
    /* x̄ = (2, 1); Ō = atan2(0 + 1, 1 + 0) = π/4; target = x̄ + 0.5(cos, sin)(π/4) */
    assert_int_equal(f.st.teammates, 2);
    assert_float_equal(f.st.target_x_m, 2.353553f, EPS);
    assert_float_equal(f.st.target_y_m, 1.353553f, EPS);
}

static void test_circular_mean_handles_headings_across_pi(void **state)
{
    (void)state;
    fx_t f = make();
    const neighbour_t a = mate(2, 1.0f, 0.0f, 3.1f, BHV_FLOCKING);
    const neighbour_t b = mate(3, 1.0f, 0.0f, -3.1f, BHV_FLOCKING);
    neighbours_heard(&f.nbrs, &a, 0u);
    neighbours_heard(&f.nbrs, &b, 0u);
    flocking_step(&f.st, &f.cfg, &f.reach, &f.drive, &f.s, &f.nbrs, BHV_FLOCKING);
    /* Both face −x: Ō = π (the arithmetic mean would say 0, facing +x). */
    assert_float_equal(f.st.target_x_m, 0.5f, 1e-3f);
    assert_float_equal(f.st.target_y_m, 0.0f, 1e-3f);
}

static void test_nearest_obstacle_pushes_the_target_away(void **state)
{
    (void)state;
    fx_t f = make();
    f.s.ir[0] = 0.5f; /* straight ahead, heading 0: D_minobs = (1, 0) */
    flocking_step(&f.st, &f.cfg, &f.reach, &f.drive, &f.s, &f.nbrs, BHV_FLOCKING);
    assert_float_equal(f.st.target_x_m, 0.5f - 1.0f, EPS);
    assert_float_equal(f.st.target_y_m, 0.0f, EPS);
}

static void test_blocked_turns_away_runs_straight_then_flocks_again(void **state)
{
    (void)state;
    fx_t f = make();
    hal_fake_t fake;
    hal_fake_init(&fake);
    const uint32_t word = 0x80000000u; /* unit 0.5 → 0 of [−π/2, π/2): straight back */
    hal_fake_script_random(&fake, &word, 1u);
    f.s.position = (hal_position_t){ 1.0f, 2.0f };
    f.s.heading_rad = 0.0f;
    f.s.now_ms = 1000u;
    flocking_blocked(&f.st, bhv_test_rng(&fake.hal), &f.s);
    assert_true(f.st.turning);
    assert_float_equal(fabsf(f.st.turn_heading_rad), 3.14159265f, EPS);
    f.s.now_ms += 50u;
    body_twist_t t = flocking_step(&f.st, &f.cfg, &f.reach, &f.drive, &f.s, &f.nbrs, BHV_FLOCKING);
    assert_float_equal(t.v_mps, 0.0f, 0.0f); /* on the spot */
    assert_true(fabsf(t.omega_radps) > 0.5f);
    f.s.heading_rad = 3.14159265f; /* turned */
    f.s.now_ms += 50u;
    const uint32_t run_from = f.s.now_ms;
    /* a teammate far ahead along +x would draw it back at once */
    f.nbrs.n[0] = mate(7u, 3.0f, 2.0f, 0.0f, BHV_FLOCKING);
    f.nbrs.count = 1u;
    t = flocking_step(&f.st, &f.cfg, &f.reach, &f.drive, &f.s, &f.nbrs, BHV_FLOCKING);
    assert_true(f.st.running);
    assert_float_equal(t.v_mps, f.drive.v_max_mps, EPS); /* straight on, away */
    assert_float_equal(t.omega_radps, 0.0f, 0.0f);
    f.s.now_ms = run_from + f.cfg.run_ms - 50u;
    t = flocking_step(&f.st, &f.cfg, &f.reach, &f.drive, &f.s, &f.nbrs, BHV_FLOCKING);
    assert_float_equal(t.omega_radps, 0.0f, 0.0f);
    f.s.now_ms = run_from + f.cfg.run_ms;
    t = flocking_step(&f.st, &f.cfg, &f.reach, &f.drive, &f.s, &f.nbrs, BHV_FLOCKING);
    assert_false(f.st.running); /* the rules again: turning back to the teammate */
    assert_int_equal(f.st.teammates, 1);
    assert_true(fabsf(t.omega_radps) > 0.5f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_s_is_table_4_2),
        cmocka_unit_test(test_blocked_turns_away_runs_straight_then_flocks_again),
        cmocka_unit_test(test_alone_it_runs_straight_ahead),
        cmocka_unit_test(test_target_is_mean_position_plus_s_along_mean_orientation),
        cmocka_unit_test(test_circular_mean_handles_headings_across_pi),
        cmocka_unit_test(test_nearest_obstacle_pushes_the_target_away),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
