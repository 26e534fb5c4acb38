/* Tests for firmware/behaviours/heuristic.c: names, ids, dispatch, exit. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "behaviours/heuristic.h"
#include "bhv_test.h"
#include "hal_fake.h"

static void test_names_follow_table_7_1_numbering(void **state)
{
    (void)state;
    assert_string_equal(bhv_name(BHV_BRIDGING_H), "bridging_h"); /* H0 */
    assert_string_equal(bhv_name(BHV_EXPLORING), "exploring");   /* H2 */
    assert_string_equal(bhv_name(BHV_NEIGHBOURHOOD), "neighbourhood"); /* H7 */
    assert_string_equal(bhv_name(BHV_BRIDGING_V), "bridging_v"); /* H8 */
    assert_int_equal(BHV_EXPLORING, 2);
    assert_int_equal(BHV_ACTION, 9);  /* the action primitive after the nine (action.h) */
    assert_int_equal(BHV_COUNT, 10);
    assert_null(bhv_name(BHV_COUNT));
    for (unsigned i = 0; i < BHV_COUNT; ++i) {
        assert_int_equal(bhv_from_name(bhv_name((bhv_id_t)i)), i);
    }
    assert_int_equal(bhv_from_name("teleporting"), BHV_COUNT);
}

static void test_enter_refuses_unimplemented_and_keeps_state(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const bhv_config_t cfg = bhv_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    sense_t s = { 0 };
    const neighbours_t none = { .count = 0u, .replaced = 0u };
    const target_reaching_config_t reach = target_reaching_default_config();
    const bhv_test_ctx_t ctx = { &f.hal, &s, &none, &drive, &cfg, &reach, NULL };
    bhv_state_t st;
    assert_true(bhv_test_enter(&st, BHV_EXPLORING, &ctx));
    assert_false(bhv_test_enter(&st, BHV_COUNT, &ctx));
    assert_int_equal(st.id, BHV_EXPLORING);
    assert_false(bhv_implemented(BHV_COUNT));
    for (unsigned i = 0; i < BHV_COUNT; ++i) {
        assert_true(bhv_implemented((bhv_id_t)i)); /* Table 7.1's nine and the action primitive */
        assert_int_equal(bhv_heuristic((bhv_id_t)i), i != BHV_ACTION);
    }
    assert_false(bhv_heuristic(BHV_COUNT));
    assert_true(bhv_implemented(BHV_FLOCKING));
    assert_true(bhv_test_enter(&st, BHV_FLOCKING, &ctx));
    bhv_output_t out;
    bhv_test_step(&st, &ctx, &out);
    assert_true(out.beacon); /* teammates need our position */
}

static void test_step_routes_to_exploring_with_avoidance_on(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const bhv_config_t cfg = bhv_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    sense_t s = { 0 };
    for (unsigned i = 0; i < HAL_DIRT_COUNT; ++i) s.dirt[i] = 1.0f;
    const neighbours_t none = { .count = 0u, .replaced = 0u };
    const target_reaching_config_t reach = target_reaching_default_config();
    const bhv_test_ctx_t ctx = { &f.hal, &s, &none, &drive, &cfg, &reach, NULL };
    bhv_state_t st;
    assert_true(bhv_test_enter(&st, BHV_EXPLORING, &ctx));
    bhv_output_t out;
    bhv_test_step(&st, &ctx, &out);
    assert_float_equal(out.cmd.v_mps, cfg.exploring.v_exp_mps, 0.0f);
    assert_true(out.avoid_collisions);
    assert_true(out.avoid_gaps);
    assert_false(bhv_locked(&st));
}

static void test_exit_releases_the_gripper(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    f.gripper = HAL_GRIPPER_CONNECTED;
    const bhv_config_t cfg = bhv_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    sense_t s = { 0 };
    s.gripper = HAL_GRIPPER_CONNECTED;
    const neighbours_t none = { .count = 0u, .replaced = 0u };
    const target_reaching_config_t reach = target_reaching_default_config();
    const bhv_test_ctx_t ctx = { &f.hal, &s, &none, &drive, &cfg, &reach, NULL };
    bhv_state_t st;
    assert_true(bhv_test_enter(&st, BHV_EXPLORING, &ctx));
    bhv_test_exit(&st, &ctx);
    assert_int_equal(f.disconnect_calls, 1);
    assert_int_equal(f.gripper, HAL_GRIPPER_OPEN);
}

/* ---- the stall watch and edge escape around H2 and H3 ---- */

#define TICK_MS 50u
#define EPS 1e-5f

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
    bhv_inbox_t inbox;
} dispatch_t;

static void dispatch_setup(dispatch_t *d, bhv_id_t id)
{
    hal_fake_init(&d->fake);
    d->cfg = bhv_default_config();
    d->drive = diff_drive_default_config();
    d->s = (sense_t){ 0 };
    d->s.position = (hal_position_t){ 2.0f, 3.0f };
    for (unsigned i = 0; i < HAL_DIRT_COUNT; ++i) d->s.dirt[i] = 1.0f; /* Exploring runs straight */
    neighbours_init(&d->nbrs);
    d->reach = target_reaching_default_config();
    d->inbox = (bhv_inbox_t){ .count = 0u, .dropped = 0u };
    d->ctx = (bhv_test_ctx_t){ &d->fake.hal, &d->s, &d->nbrs, &d->drive, &d->cfg, &d->reach, &d->inbox };
    assert_true(bhv_test_enter(&d->st, id, &d->ctx));
}

static void dispatch_step(dispatch_t *d)
{
    d->s.now_ms += TICK_MS;
    bhv_test_step(&d->st, &d->ctx, &d->out);
}

/* The robot never moves (wedged): after the window it backs off, then the
 * heuristic turns on the spot, without Alg. 4. */
static void stall_and_back_off(dispatch_t *d)
{
    const unsigned window = d->cfg.stall.window_ms / TICK_MS;
    for (unsigned k = 1; k < window; ++k) {
        dispatch_step(d);
        assert_true(d->out.cmd.v_mps > 0.0f);
    }
    dispatch_step(d);
    assert_int_equal(d->st.stall.stalls, 1);
    assert_float_equal(d->out.cmd.v_mps, -d->cfg.stall.backoff_v_mps, EPS);
    assert_false(d->out.avoid_collisions);
    const unsigned backoff = d->cfg.stall.backoff_ms / TICK_MS;
    for (unsigned k = 0; k < backoff; ++k) {
        dispatch_step(d);
    }
    assert_float_equal(d->out.cmd.v_mps, 0.0f, 0.0f); /* the turn away */
    assert_true(d->out.cmd.omega_radps != 0.0f);
    assert_false(d->out.avoid_collisions);
}

static void test_stall_watch_backs_exploring_off_and_turns_it_away(void **state)
{
    (void)state;
    dispatch_t d;
    dispatch_setup(&d, BHV_EXPLORING);
    stall_and_back_off(&d);
    assert_true(d.st.u.exploring.turning);
    d.s.heading_rad = d.st.u.exploring.target_heading_rad; /* turned */
    dispatch_step(&d);
    assert_float_equal(d.out.cmd.v_mps, d.cfg.exploring.v_exp_mps, EPS); /* Alg. 6 walks on */
    assert_float_equal(d.out.cmd.omega_radps, 0.0f, 0.0f);
    assert_true(d.out.avoid_collisions);
}

static void test_stall_watch_turns_flocking_away_then_runs_it_straight(void **state)
{
    (void)state;
    dispatch_t d;
    dispatch_setup(&d, BHV_FLOCKING); /* alone: it would run straight, but it is wedged */
    stall_and_back_off(&d);
    assert_true(d.st.u.flocking.turning);
    d.s.heading_rad = d.st.u.flocking.turn_heading_rad; /* turned */
    const unsigned run = d.cfg.flocking.run_ms / TICK_MS;
    for (unsigned k = 0; k < run; ++k) {
        dispatch_step(&d);
        d.s.position.x_m += 0.025f; /* moving: no new stall */
        assert_float_equal(d.out.cmd.v_mps, d.drive.v_max_mps, EPS);
        assert_float_equal(d.out.cmd.omega_radps, 0.0f, 0.0f);
        assert_true(d.out.avoid_collisions);
    }
    assert_true(d.st.u.flocking.running);
    dispatch_step(&d); /* run over: flocking again (alone: straight ahead) */
    assert_false(d.st.u.flocking.running);
    assert_int_equal(d.st.stall.stalls, 1);
}

static void test_edge_escape_drives_exploring_off_an_edge_behind_while_it_turns(void **state)
{
    (void)state;
    dispatch_t d;
    dispatch_setup(&d, BHV_EXPLORING);
    exploring_blocked(&d.st.u.exploring, &d.cfg.exploring, bhv_test_rng(&d.fake.hal), &d.s);
    d.s.gap[HAL_GAP_BACK] = true;
    dispatch_step(&d);
    assert_float_equal(d.out.cmd.v_mps, d.cfg.stall.edge_escape_v_mps, EPS);
    assert_true(d.out.cmd.omega_radps != 0.0f);
    assert_true(d.out.avoid_collisions);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names_follow_table_7_1_numbering),
        cmocka_unit_test(test_enter_refuses_unimplemented_and_keeps_state),
        cmocka_unit_test(test_step_routes_to_exploring_with_avoidance_on),
        cmocka_unit_test(test_exit_releases_the_gripper),
        cmocka_unit_test(test_stall_watch_backs_exploring_off_and_turns_it_away),
        cmocka_unit_test(test_stall_watch_turns_flocking_away_then_runs_it_straight),
        cmocka_unit_test(test_edge_escape_drives_exploring_off_an_edge_behind_while_it_turns),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
