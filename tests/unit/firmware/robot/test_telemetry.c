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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_heuristic_message_round_trips),
        cmocka_unit_test(test_interval_reward_message_round_trips),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
