/* Tests for firmware/behaviours/stall_watch.c: the stall watch's window,
 * back-off and "choose anew", and the edge escape, on their own (the
 * registry's use of them: test_heuristic.c). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/stall_watch.h"

#define EPS 1e-6f

static void test_progress_restarts_the_window(void **state)
{
    (void)state;
    const stall_watch_config_t cfg = stall_watch_default_config();
    sense_t s = { 0 };
    stall_watch_t w;
    stall_watch_reset(&w, &s);
    body_twist_t cmd = { 0.0f, 0.0f };
    bool blocked = true;
    s.now_ms = cfg.window_ms - 1u;
    s.position.x_m = 2.0f * cfg.min_progress_m; /* moved: a new window from here */
    assert_false(stall_watch_step(&w, &cfg, &s, &cmd, &blocked));
    assert_false(blocked);
    s.now_ms += cfg.window_ms - 1u;
    assert_false(stall_watch_step(&w, &cfg, &s, &cmd, &blocked));
    assert_int_equal(w.stalls, 0);
}

static void test_a_stall_backs_off_for_backoff_ms_then_asks_for_a_new_choice(void **state)
{
    (void)state;
    const stall_watch_config_t cfg = stall_watch_default_config();
    sense_t s = { 0 };
    stall_watch_t w;
    stall_watch_reset(&w, &s);
    body_twist_t cmd = { 0.0f, 0.0f };
    bool blocked = false;
    s.now_ms = cfg.window_ms; /* stood still a whole window */
    assert_true(stall_watch_step(&w, &cfg, &s, &cmd, &blocked));
    assert_false(blocked);
    assert_int_equal(w.stalls, 1);
    assert_float_equal(cmd.v_mps, -cfg.backoff_v_mps, EPS);
    assert_float_equal(cmd.omega_radps, 0.0f, EPS);
    s.now_ms += cfg.backoff_ms - 1u;
    assert_true(stall_watch_step(&w, &cfg, &s, &cmd, &blocked));
    s.now_ms += 1u; /* backed off long enough */
    assert_false(stall_watch_step(&w, &cfg, &s, &cmd, &blocked));
    assert_true(blocked);
    assert_false(w.backing);
}

static void test_near_a_gap_a_stall_does_not_reverse(void **state)
{
    (void)state;
    const stall_watch_config_t cfg = stall_watch_default_config();
    sense_t s = { 0 };
    stall_watch_t w;
    stall_watch_reset(&w, &s);
    body_twist_t cmd = { 0.5f, 0.0f };
    bool blocked = false;
    s.gap[HAL_GAP_FRONT] = true; /* a gap seen in the window */
    assert_false(stall_watch_step(&w, &cfg, &s, &cmd, &blocked));
    s.gap[HAL_GAP_FRONT] = false;
    s.now_ms = cfg.window_ms;
    assert_false(stall_watch_step(&w, &cfg, &s, &cmd, &blocked));
    assert_true(blocked); /* the heuristic chooses anew, no back-off */
    assert_int_equal(w.stalls, 1);
    assert_float_equal(cmd.v_mps, 0.5f, EPS);
}

static void test_something_straight_behind_ends_the_back_off(void **state)
{
    (void)state;
    const stall_watch_config_t cfg = stall_watch_default_config();
    sense_t s = { 0 };
    stall_watch_t w;
    stall_watch_reset(&w, &s);
    body_twist_t cmd = { 0.0f, 0.0f };
    bool blocked = false;
    s.now_ms = cfg.window_ms;
    assert_true(stall_watch_step(&w, &cfg, &s, &cmd, &blocked));
    s.ir[HAL_IR_COUNT / 2u] = 1.0f; /* touching, straight behind */
    s.now_ms += 50u;
    assert_false(stall_watch_step(&w, &cfg, &s, &cmd, &blocked));
    assert_true(blocked);
}

static void test_edge_escape_drives_forward_off_an_edge_behind_unless_blocked_ahead(void **state)
{
    (void)state;
    const stall_watch_config_t cfg = stall_watch_default_config();
    sense_t s = { 0 };
    body_twist_t cmd = { 0.0f, 0.6f }; /* turning on the spot */
    stall_watch_edge_escape(&cfg, &s, &cmd);
    assert_float_equal(cmd.v_mps, 0.0f, EPS); /* no gap behind: untouched */
    s.gap[HAL_GAP_BACK] = true;
    stall_watch_edge_escape(&cfg, &s, &cmd);
    assert_float_equal(cmd.v_mps, cfg.edge_escape_v_mps, EPS);
    assert_float_equal(cmd.omega_radps, 0.6f, EPS);
    cmd.v_mps = 0.0f;
    s.ir[0] = 1.0f; /* something touching ahead */
    stall_watch_edge_escape(&cfg, &s, &cmd);
    assert_float_equal(cmd.v_mps, 0.0f, EPS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_progress_restarts_the_window),
        cmocka_unit_test(test_a_stall_backs_off_for_backoff_ms_then_asks_for_a_new_choice),
        cmocka_unit_test(test_near_a_gap_a_stall_does_not_reverse),
        cmocka_unit_test(test_something_straight_behind_ends_the_back_off),
        cmocka_unit_test(test_edge_escape_drives_forward_off_an_edge_behind_unless_blocked_ahead),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
