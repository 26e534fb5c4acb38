/* Tests for firmware/behaviours/circling.c: Alg. 7's v and ω ramps, the
 * turn to a scripted random heading, the straight run and the next spiral;
 * and the dispatch's stall watch and edge escape (heuristic.c) around it. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/circling.h"
#include "bhv_test.h"
#include "behaviours/heuristic.h"
#include "hal_fake.h"
#include "util/fw_math.h"

#define EPS 1e-5f
#define TICK_MS 50u

typedef struct fixture {
    hal_fake_t fake;
    circling_config_t cfg;
    target_reaching_config_t reach;
    diff_drive_config_t drive;
    circling_state_t st;
    sense_t s;
} fixture_t;

static void setup(fixture_t *f)
{
    hal_fake_init(&f->fake);
    f->cfg = circling_default_config();
    f->reach = target_reaching_default_config();
    f->drive = diff_drive_default_config();
    f->s = (sense_t){ 0 };
}

static body_twist_t step_at(fixture_t *f, uint32_t now_ms)
{
    f->s.now_ms = now_ms;
    return circling_step(&f->st, &f->cfg, &f->reach, &f->drive, bhv_test_rng(&f->fake.hal), &f->s);
}

static void test_default_first_loop_has_the_body_radius_and_both_ramps_end_at_30_s(void **state)
{
    (void)state;
    const circling_config_t cfg = circling_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    assert_float_equal(cfg.v0_mps / cfg.omega0_radps, 0.303f, 1e-3f); /* r_0 ≈ 0.3 m */
    assert_float_equal(cfg.omega0_radps, drive.omega_max_radps, EPS);  /* ω_0 = Ω_max */
    assert_float_equal((drive.v_max_mps - cfg.v0_mps) / cfg.alpha_vt_mps2, 30.0f, 1e-3f);
    assert_float_equal(cfg.omega0_radps / cfg.beta_vt_radps2, 30.0f, 1e-3f);
}

static void test_each_step_adds_alpha_to_v_and_takes_beta_off_omega(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f);
    circling_enter(&f.st, &f.cfg, &f.s);
    /* Δt = 50 ms: α·Δt = 0.0005 m/s, β·Δt = 0.0011 rad/s (lines 3, 5) */
    const float v[3] = { 0.2005f, 0.2010f, 0.2015f };
    const float w[3] = { 0.6589f, 0.6578f, 0.6567f };
    for (unsigned k = 0; k < 3; ++k) {
        const body_twist_t t = step_at(&f, (k + 1u) * TICK_MS);
        assert_float_equal(t.v_mps, v[k], EPS);
        assert_float_equal(t.omega_radps, w[k], EPS);
    }
    assert_int_equal(f.st.phase, CIRCLING_SPIRAL);
    assert_int_equal(f.fake.random_calls, 0);
}

static void test_the_ramps_follow_elapsed_time_not_the_step_count(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f);
    circling_enter(&f.st, &f.cfg, &f.s);
    const body_twist_t t = step_at(&f, 200u); /* one step of 200 ms */
    assert_float_equal(t.v_mps, 0.202f, EPS);
    assert_float_equal(t.omega_radps, 0.6556f, EPS);
}

static void test_v_is_held_at_v_max(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f);
    f.cfg.alpha_vt_mps2 = 4.0f; /* +0.2 m/s a step */
    circling_enter(&f.st, &f.cfg, &f.s);
    assert_float_equal(step_at(&f, 50u).v_mps, 0.4f, EPS);
    assert_float_equal(step_at(&f, 100u).v_mps, 0.5f, EPS); /* line 4: min(0.6, V_max) */
    assert_float_equal(step_at(&f, 150u).v_mps, 0.5f, EPS);
}

/* α 0.2 m/s and β 0.4 rad/s a step: the spiral ends at the second step. */
static void short_spiral(fixture_t *f)
{
    f->cfg.alpha_vt_mps2 = 4.0f;
    f->cfg.beta_vt_radps2 = 8.0f;
    const uint32_t word = 0xC0000000u; /* unit 0.75 → heading −π + 0.75·2π = π/2 */
    hal_fake_script_random(&f->fake, &word, 1u);
    circling_enter(&f->st, &f->cfg, &f->s);
}

static void test_when_omega_reaches_zero_it_turns_on_the_spot_to_a_random_heading(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f);
    short_spiral(&f);
    const body_twist_t t1 = step_at(&f, 50u);
    assert_float_equal(t1.v_mps, 0.4f, EPS);
    assert_float_equal(t1.omega_radps, 0.26f, EPS);
    const body_twist_t t2 = step_at(&f, 100u); /* ω_vt 0.26 − 0.4, held at 0 */
    assert_int_equal(f.st.phase, CIRCLING_TURN);
    assert_int_equal(f.fake.random_calls, 1);
    assert_float_equal(f.st.target_heading_rad, FW_HALF_PI, EPS);
    /* Eq. 3.3 with zero distance error: v = 0, ω = min(6·π/2, Ω_max) */
    assert_float_equal(t2.v_mps, 0.0f, EPS);
    assert_float_equal(t2.omega_radps, 0.66f, EPS);
}

static void test_after_the_turn_it_runs_straight_at_v_max_then_spirals_again(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f);
    short_spiral(&f);
    step_at(&f, 50u);
    step_at(&f, 100u);
    f.s.heading_rad = FW_HALF_PI; /* the turn is done */
    const body_twist_t run = step_at(&f, 150u);
    assert_int_equal(f.st.phase, CIRCLING_STRAIGHT);
    assert_float_equal(run.v_mps, 0.5f, EPS);
    assert_float_equal(run.omega_radps, 0.0f, 0.0f);
    const body_twist_t still = step_at(&f, 150u + f.cfg.straight_ms - TICK_MS);
    assert_float_equal(still.omega_radps, 0.0f, 0.0f);
    assert_int_equal(f.st.spirals, 1);
    const body_twist_t again = step_at(&f, 150u + f.cfg.straight_ms);
    assert_int_equal(f.st.phase, CIRCLING_SPIRAL);
    assert_int_equal(f.st.spirals, 2);
    assert_float_equal(again.v_mps, 0.2f, EPS);        /* line 2: v_0 */
    assert_float_equal(again.omega_radps, 0.66f, EPS); /* line 2: ω_0 */
    assert_int_equal(f.fake.random_calls, 1);
}

static void test_a_turn_that_cannot_finish_ends_at_its_timeout(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f);
    short_spiral(&f);
    step_at(&f, 50u);
    step_at(&f, 100u); /* turn starts at 100 ms; the heading never changes */
    assert_float_equal(step_at(&f, 100u + f.cfg.turn_timeout_ms - TICK_MS).omega_radps, 0.66f, EPS);
    const body_twist_t t = step_at(&f, 100u + f.cfg.turn_timeout_ms);
    assert_int_equal(f.st.phase, CIRCLING_STRAIGHT);
    assert_float_equal(t.v_mps, 0.5f, EPS);
    assert_float_equal(t.omega_radps, 0.0f, 0.0f);
}

static void test_a_gap_ahead_ends_the_spiral_in_a_straight_run(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f);
    circling_enter(&f.st, &f.cfg, &f.s);
    step_at(&f, 50u);
    f.s.gap[HAL_GAP_FRONT] = true; /* Alg. 5 is turning the robot */
    const body_twist_t t = step_at(&f, 100u);
    assert_int_equal(f.st.phase, CIRCLING_STRAIGHT);
    assert_int_equal(f.st.phase_start_ms, 100u);
    assert_float_equal(t.v_mps, 0.5f, EPS);
    assert_float_equal(t.omega_radps, 0.0f, 0.0f);
    f.s.gap[HAL_GAP_FRONT] = false; /* Alg. 5 done: the run goes on from here */
    assert_float_equal(step_at(&f, 150u).omega_radps, 0.0f, 0.0f);
    assert_int_equal(f.fake.random_calls, 0);
}

static void test_blocked_gives_the_spiral_up_for_a_turn_away_and_a_straight_run(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f);
    circling_enter(&f.st, &f.cfg, &f.s);
    step_at(&f, 50u);
    const uint32_t word = 0x80000000u; /* unit 0.5 → 0 of [−π/2, π/2): straight back */
    hal_fake_script_random(&f.fake, &word, 1u);
    f.s.heading_rad = 0.5f;
    circling_blocked(&f.st, &f.drive, bhv_test_rng(&f.fake.hal), &f.s);
    assert_int_equal(f.st.phase, CIRCLING_TURN);
    assert_float_equal(f.st.target_heading_rad, 0.5f + FW_PI - FW_TWO_PI, EPS);
    f.s.heading_rad = f.st.target_heading_rad;
    const body_twist_t t = step_at(&f, 100u);
    assert_int_equal(f.st.phase, CIRCLING_STRAIGHT);
    assert_float_equal(t.v_mps, 0.5f, EPS);
    assert_float_equal(t.omega_radps, 0.0f, 0.0f);
}

/* ---- the dispatch (heuristic.c) around H4 ---- */

typedef struct dispatch {
    hal_fake_t fake;
    bhv_config_t cfg;
    diff_drive_config_t drive;
    sense_t s;
    neighbours_t nbrs;
    target_reaching_config_t reach;
    bhv_test_ctx_t ctx;
    bhv_state_t st;
    bhv_output_t out;
} dispatch_t;

static void dispatch_setup(dispatch_t *d)
{
    hal_fake_init(&d->fake);
    d->cfg = bhv_default_config();
    d->drive = diff_drive_default_config();
    d->s = (sense_t){ 0 };
    d->s.position = (hal_position_t){ 2.0f, 3.0f };
    neighbours_init(&d->nbrs);
    d->reach = target_reaching_default_config();
    d->ctx = (bhv_test_ctx_t){ &d->fake.hal, &d->s, &d->nbrs, &d->drive, &d->cfg, &d->reach, NULL };
    assert_true(bhv_test_enter(&d->st, BHV_CIRCLING, &d->ctx));
}

static void dispatch_step(dispatch_t *d)
{
    d->s.now_ms += TICK_MS;
    bhv_test_step(&d->st, &d->ctx, &d->out);
}

static void test_dispatch_turns_on_the_spot_without_collision_avoidance(void **state)
{
    (void)state;
    dispatch_t d;
    dispatch_setup(&d);
    dispatch_step(&d);
    assert_true(d.out.avoid_collisions); /* the spiral drives: Alg. 4 on */
    circling_blocked(&d.st.u.circling, &d.drive, bhv_test_rng(&d.fake.hal), &d.s);
    dispatch_step(&d);
    assert_float_equal(d.out.cmd.v_mps, 0.0f, 0.0f);
    assert_true(d.out.cmd.omega_radps != 0.0f);
    assert_false(d.out.avoid_collisions); /* turning in place sweeps no new ground */
    assert_true(d.out.avoid_gaps);
}

static void test_dispatch_stall_watch_backs_off_then_the_spiral_turns_away(void **state)
{
    (void)state;
    dispatch_t d;
    dispatch_setup(&d); /* the robot never moves: wedged */
    const unsigned window = d.cfg.stall.window_ms / TICK_MS;
    for (unsigned k = 1; k < window; ++k) {
        dispatch_step(&d);
        assert_true(d.out.cmd.v_mps > 0.0f);
    }
    dispatch_step(&d); /* 8 s without 0.1 m of progress */
    assert_int_equal(d.st.stall.stalls, 1);
    assert_float_equal(d.out.cmd.v_mps, -0.25f, EPS);
    assert_float_equal(d.out.cmd.omega_radps, 0.0f, 0.0f);
    assert_false(d.out.avoid_collisions); /* Alg. 4 would hold it in the wedge */
    const unsigned backoff = d.cfg.stall.backoff_ms / TICK_MS;
    for (unsigned k = 1; k < backoff; ++k) {
        dispatch_step(&d);
        assert_float_equal(d.out.cmd.v_mps, -0.25f, EPS);
    }
    dispatch_step(&d); /* backed off: Circling chooses anew */
    assert_int_equal(d.st.u.circling.phase, CIRCLING_TURN);
    assert_float_equal(d.out.cmd.v_mps, 0.0f, 0.0f);
    assert_int_equal(d.st.stall.stalls, 1);
}

static void test_dispatch_stall_watch_resets_on_progress(void **state)
{
    (void)state;
    dispatch_t d;
    dispatch_setup(&d);
    const unsigned window = d.cfg.stall.window_ms / TICK_MS;
    for (unsigned k = 1; k < window; ++k) {
        dispatch_step(&d);
    }
    d.s.position.x_m += 0.11f; /* just over min_progress */
    for (unsigned k = 0; k < window - 1u; ++k) {
        dispatch_step(&d);
        assert_true(d.out.cmd.v_mps > 0.0f);
    }
    assert_int_equal(d.st.stall.stalls, 0);
}

static void test_dispatch_stall_watch_does_not_reverse_near_a_gap_or_into_something(void **state)
{
    (void)state;
    dispatch_t d;
    dispatch_setup(&d);
    d.s.gap[HAL_GAP_FRONT] = true; /* once, in the window */
    dispatch_step(&d);
    d.s.gap[HAL_GAP_FRONT] = false;
    const unsigned window = d.cfg.stall.window_ms / TICK_MS;
    for (unsigned k = 1; k < window; ++k) {
        dispatch_step(&d);
    }
    assert_int_equal(d.st.stall.stalls, 1);
    assert_false(d.st.stall.backing);
    assert_true(d.out.cmd.v_mps >= 0.0f);
    assert_int_equal(d.st.u.circling.phase, CIRCLING_TURN); /* chose anew at once */

    dispatch_setup(&d);
    d.s.ir[6] = 0.9f; /* 5 cm straight behind */
    for (unsigned k = 0; k < window; ++k) {
        dispatch_step(&d);
    }
    assert_int_equal(d.st.stall.stalls, 1);
    assert_false(d.st.stall.backing);
    assert_true(d.out.cmd.v_mps >= 0.0f);
}

static void test_dispatch_drives_off_an_edge_behind_instead_of_turning_on_it(void **state)
{
    (void)state;
    dispatch_t d;
    dispatch_setup(&d);
    circling_blocked(&d.st.u.circling, &d.drive, bhv_test_rng(&d.fake.hal), &d.s); /* a turn on the spot */
    d.s.gap[HAL_GAP_BACK] = true;
    dispatch_step(&d);
    assert_float_equal(d.out.cmd.v_mps, d.cfg.stall.edge_escape_v_mps, EPS);
    assert_true(d.out.cmd.omega_radps != 0.0f);
    assert_true(d.out.avoid_collisions);
    d.s.ir[0] = 0.6f; /* something 0.21 m ahead: no pushing into it */
    dispatch_step(&d);
    assert_float_equal(d.out.cmd.v_mps, 0.0f, 0.0f);
}

static void test_dispatch_runs_circling_with_avoidance_on(void **state)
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
    assert_true(bhv_implemented(BHV_CIRCLING));
    assert_true(bhv_test_enter(&st, BHV_CIRCLING, &ctx));
    s.now_ms = TICK_MS;
    bhv_output_t out;
    bhv_test_step(&st, &ctx, &out);
    assert_float_equal(out.cmd.v_mps, 0.2005f, EPS);
    assert_float_equal(out.cmd.omega_radps, 0.6589f, EPS);
    assert_true(out.avoid_collisions);
    assert_true(out.avoid_gaps);
    assert_false(bhv_locked(&st));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_first_loop_has_the_body_radius_and_both_ramps_end_at_30_s),
        cmocka_unit_test(test_each_step_adds_alpha_to_v_and_takes_beta_off_omega),
        cmocka_unit_test(test_the_ramps_follow_elapsed_time_not_the_step_count),
        cmocka_unit_test(test_v_is_held_at_v_max),
        cmocka_unit_test(test_when_omega_reaches_zero_it_turns_on_the_spot_to_a_random_heading),
        cmocka_unit_test(test_after_the_turn_it_runs_straight_at_v_max_then_spirals_again),
        cmocka_unit_test(test_a_turn_that_cannot_finish_ends_at_its_timeout),
        cmocka_unit_test(test_a_gap_ahead_ends_the_spiral_in_a_straight_run),
        cmocka_unit_test(test_blocked_gives_the_spiral_up_for_a_turn_away_and_a_straight_run),
        cmocka_unit_test(test_dispatch_runs_circling_with_avoidance_on),
        cmocka_unit_test(test_dispatch_turns_on_the_spot_without_collision_avoidance),
        cmocka_unit_test(test_dispatch_stall_watch_backs_off_then_the_spiral_turns_away),
        cmocka_unit_test(test_dispatch_stall_watch_resets_on_progress),
        cmocka_unit_test(test_dispatch_stall_watch_does_not_reverse_near_a_gap_or_into_something),
        cmocka_unit_test(test_dispatch_drives_off_an_edge_behind_instead_of_turning_on_it),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
