/* Tests for firmware/robot/telemetry.c: messages decode to what was sent. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "hal_fake.h"
#include "robot/telemetry.h"
#include "swarmhh/proto/payload.h"

static void test_heuristic_message_round_trips(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    f.robot_id = 42u;
    telemetry_heuristic(&f.hal, 1234u, BHV_EXPLORING, false);
    assert_int_equal(f.telemetry_count, 1);
    assert_int_equal(f.telemetry[0].type_id, PROTO_TYPE_ROBOT_HEURISTIC);
    proto_msg_t m;
    assert_int_equal(proto_payload_decode(PROTO_TYPE_ROBOT_HEURISTIC, f.telemetry[0].bytes,
                                          f.telemetry[0].len, &m), PROTO_FRAME_OK);
    assert_int_equal(m.robot_heuristic.time_ms, 1234);
    assert_int_equal(m.robot_heuristic.robot_id, 42);
    assert_int_equal(m.robot_heuristic.heuristic, BHV_EXPLORING);
    assert_int_equal(m.robot_heuristic.locked, 0);
}

static void test_interval_reward_message_round_trips(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    f.robot_id = 3u;
    const reward_interval_t done = { .interval = 7, .end_ms = 320000u, .f_mps = 0.25f, .cleaned_m2 = 1.49f };
    telemetry_interval_reward(&f.hal, &done);
    proto_msg_t m;
    assert_int_equal(proto_payload_decode(PROTO_TYPE_INTERVAL_REWARD, f.telemetry[0].bytes,
                                          f.telemetry[0].len, &m), PROTO_FRAME_OK);
    assert_int_equal(m.interval_reward.interval, 7);
    assert_int_equal(m.interval_reward.time_ms, 320000);
    assert_float_equal(m.interval_reward.reward, 0.25f, 0.0f);
    assert_float_equal(m.interval_reward.cleaned_m2, 1.49f, 0.0f);
}

/* An iteration over heuristics names repository ids through the set; one
 * over actions names the actions as they are, and says so. */
static void test_q_iteration_names_heuristics_or_actions_and_says_which(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const bhv_set_t set = bhv_set_table_7_2();
    ctrl_iteration_t it = { .iteration = 5u, .state = 17u, .next_state = 18u, .heuristic = 2u, .chosen = 7u,
                            .r_u = 3.0f, .r = 3.0f, .stretch = 1u, .epsilon = 0.4f };
    telemetry_q_iteration(&f.hal, 5000u, &set, &it);
    it.actions = true;
    it.heuristic = ACTION_BACK_RIGHT; /* 11: beyond the set's 8 */
    it.chosen = ACTION_RELEASE;
    telemetry_q_iteration(&f.hal, 6000u, &set, &it);
    assert_int_equal(f.telemetry_count, 2);
    proto_msg_t m;
    assert_int_equal(proto_payload_decode(PROTO_TYPE_Q_ITERATION, f.telemetry[0].bytes, f.telemetry[0].len, &m),
                     PROTO_FRAME_OK);
    assert_int_equal(m.q_iteration.actions, 0);
    assert_int_equal(m.q_iteration.heuristic, set.ids[2]);
    assert_int_equal(m.q_iteration.chosen, set.ids[7]);
    assert_int_equal(proto_payload_decode(PROTO_TYPE_Q_ITERATION, f.telemetry[1].bytes, f.telemetry[1].len, &m),
                     PROTO_FRAME_OK);
    assert_int_equal(m.q_iteration.actions, 1);
    assert_int_equal(m.q_iteration.heuristic, ACTION_BACK_RIGHT);
    assert_int_equal(m.q_iteration.chosen, ACTION_RELEASE);
    assert_int_equal(m.q_iteration.state, 17);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_heuristic_message_round_trips),
        cmocka_unit_test(test_interval_reward_message_round_trips),
        cmocka_unit_test(test_q_iteration_names_heuristics_or_actions_and_says_which),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
