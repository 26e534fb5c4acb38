/* Tests for hal/fake/hal_fake.c: the fake records and replays what the
 * HAL contract (hal.h) promises. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "hal_fake.h"

static void test_sensors_read_back_what_was_scripted(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    f.ir[5] = 0.25f;
    f.gap[HAL_GAP_BACK] = true;
    f.dirt[HAL_DIRT_LEFT] = 0.75f;
    f.position = (hal_position_t){ 1.5f, -2.0f };
    f.heading_rad = 0.4f;
    f.now_ms = 1234u;
    f.robot_id = 7u;
    float ir[HAL_IR_COUNT];
    float dirt[HAL_DIRT_COUNT];
    hal_ir_read(&f.hal, ir);
    hal_dirt_read(&f.hal, dirt);
    assert_float_equal(ir[5], 0.25f, 0.0f);
    assert_float_equal(dirt[HAL_DIRT_LEFT], 0.75f, 0.0f);
    assert_true(hal_gap_read(&f.hal, HAL_GAP_BACK));
    assert_false(hal_gap_read(&f.hal, HAL_GAP_FRONT));
    assert_float_equal(hal_gps_read(&f.hal).x_m, 1.5f, 0.0f);
    assert_float_equal(hal_compass_read(&f.hal), 0.4f, 0.0f);
    assert_int_equal(hal_clock_ms(&f.hal), 1234u);
    assert_int_equal(hal_robot_id(&f.hal), 7u);
}

static void test_motor_commands_are_logged_with_time(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    assert_null(hal_fake_last_motor(&f));
    f.now_ms = 50u;
    hal_motor_set(&f.hal, 1.0f, -1.0f);
    f.now_ms = 100u;
    hal_motor_set(&f.hal, 2.0f, 2.5f);
    assert_int_equal(f.motor_count, 2);
    assert_int_equal(f.motor[0].time_ms, 50u);
    assert_float_equal(hal_fake_last_motor(&f)->right_radps, 2.5f, 0.0f);
}

static void test_sent_frames_are_recorded_and_bad_sends_refused(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const uint8_t frame[3] = { 1, 2, 3 };
    assert_int_equal(hal_radio_send(&f.hal, HAL_RADIO_CONTROL, frame, 3), HAL_OK);
    assert_int_equal(f.sent_count, 1);
    assert_int_equal(f.sent[0].channel, HAL_RADIO_CONTROL);
    assert_memory_equal(f.sent[0].bytes, frame, 3);
    uint8_t big[HAL_RADIO_FRAME_MAX + 1] = { 0 };
    assert_int_equal(hal_radio_send(&f.hal, HAL_RADIO_HH, big, sizeof big), HAL_ERR_INVALID);
    assert_int_equal(hal_radio_send(&f.hal, HAL_RADIO_HH, frame, 0), HAL_ERR_INVALID);
    f.radio_tx_capacity = 1u;
    assert_int_equal(hal_radio_send(&f.hal, HAL_RADIO_HH, frame, 3), HAL_ERR_FULL);
    assert_int_equal(f.sent_count, 1);
    assert_int_equal(f.sent_rejected, 3);
}

static void test_received_frames_pop_in_order_per_channel(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const uint8_t a[2] = { 0xA, 0xA }, b[3] = { 0xB, 0xB, 0xB }, c[1] = { 0xC };
    assert_true(hal_fake_push_rx(&f, HAL_RADIO_HH, a, 2));
    assert_true(hal_fake_push_rx(&f, HAL_RADIO_CONTROL, c, 1));
    assert_true(hal_fake_push_rx(&f, HAL_RADIO_HH, b, 3));
    uint8_t buf[HAL_RADIO_FRAME_MAX];
    assert_int_equal(hal_radio_receive(&f.hal, HAL_RADIO_HH, buf, sizeof buf), 2);
    assert_memory_equal(buf, a, 2);
    assert_int_equal(hal_radio_receive(&f.hal, HAL_RADIO_HH, buf, sizeof buf), 3);
    assert_memory_equal(buf, b, 3);
    assert_int_equal(hal_radio_receive(&f.hal, HAL_RADIO_HH, buf, sizeof buf), 0);
    assert_int_equal(hal_radio_receive(&f.hal, HAL_RADIO_CONTROL, buf, sizeof buf), 1);
}

static void test_frame_longer_than_buffer_is_dropped_not_truncated(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const uint8_t a[4] = { 1, 2, 3, 4 };
    assert_true(hal_fake_push_rx(&f, HAL_RADIO_HH, a, 4));
    uint8_t buf[3] = { 9, 9, 9 };
    assert_int_equal(hal_radio_receive(&f.hal, HAL_RADIO_HH, buf, sizeof buf), 0);
    assert_int_equal(buf[0], 9);
    assert_int_equal(f.rx_dropped[HAL_RADIO_HH], 1);
}

static void test_rx_queue_refuses_when_full(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const uint8_t a[1] = { 1 };
    for (unsigned i = 0; i < HAL_FAKE_RX_MAX; ++i) {
        assert_true(hal_fake_push_rx(&f, HAL_RADIO_HH, a, 1));
    }
    assert_false(hal_fake_push_rx(&f, HAL_RADIO_HH, a, 1));
}

static void test_gripper_connects_once_and_releases(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    f.connect_result = HAL_ERR_NOT_ALIGNED;
    assert_int_equal(hal_gripper_connect(&f.hal), HAL_ERR_NOT_ALIGNED);
    assert_int_equal(hal_gripper_state(&f.hal), HAL_GRIPPER_OPEN);
    f.connect_result = HAL_OK;
    assert_int_equal(hal_gripper_connect(&f.hal), HAL_OK);
    assert_int_equal(hal_gripper_state(&f.hal), HAL_GRIPPER_CONNECTED);
    assert_int_equal(hal_gripper_connect(&f.hal), HAL_ERR_BUSY);
    hal_gripper_disconnect(&f.hal);
    assert_int_equal(hal_gripper_state(&f.hal), HAL_GRIPPER_OPEN);
    assert_int_equal(f.connect_calls, 3);
    f.camera = HAL_LED_GREEN;
    assert_int_equal(hal_gripper_camera(&f.hal), HAL_LED_GREEN);
}

static void test_led_changes_are_recorded(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    hal_led_set(&f.hal, HAL_LED_GREEN);
    hal_led_set(&f.hal, HAL_LED_RED);
    assert_int_equal(f.led, HAL_LED_RED);
    assert_int_equal(f.led_count, 2);
    assert_int_equal(f.led_history[0], HAL_LED_GREEN);
}

static void test_random_replays_script_then_xorshift(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const uint32_t words[2] = { 11u, 22u };
    assert_true(hal_fake_script_random(&f, words, 2));
    assert_int_equal(hal_random_u32(&f.hal), 11u);
    assert_int_equal(hal_random_u32(&f.hal), 22u);
    /* xorshift32 from seed 1: 1 ^ 1<<13 = 8193; ^ >>17 = 8193; ^ <<5 = 270369 */
    assert_int_equal(hal_random_u32(&f.hal), 270369u);
    assert_int_equal(f.random_calls, 3);
    uint32_t many[HAL_FAKE_RANDOM_MAX + 1] = { 0 };
    assert_false(hal_fake_script_random(&f, many, HAL_FAKE_RANDOM_MAX + 1));
}

static void test_telemetry_is_recorded(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const uint8_t msg[4] = { 4, 3, 2, 1 };
    hal_telemetry(&f.hal, 5u, msg, sizeof msg);
    assert_int_equal(f.telemetry_count, 1);
    assert_int_equal(f.telemetry[0].type_id, 5u);
    assert_memory_equal(f.telemetry[0].bytes, msg, 4);
}

static void test_radio_key_is_none_until_a_test_sets_one(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    uint8_t key[HAL_RADIO_KEY_SIZE];
    memset(key, 0x5A, sizeof key);
    assert_false(hal_radio_key(&f.hal, key));
    for (unsigned i = 0; i < HAL_RADIO_KEY_SIZE; i++) {
        assert_int_equal(key[i], 0x5A); /* untouched */
    }
    f.radio_key_set = true;
    for (unsigned i = 0; i < HAL_RADIO_KEY_SIZE; i++) {
        f.radio_key[i] = (uint8_t)(0xF0u + i);
    }
    assert_true(hal_radio_key(&f.hal, key));
    assert_memory_equal(key, f.radio_key, sizeof key);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sensors_read_back_what_was_scripted),
        cmocka_unit_test(test_motor_commands_are_logged_with_time),
        cmocka_unit_test(test_sent_frames_are_recorded_and_bad_sends_refused),
        cmocka_unit_test(test_received_frames_pop_in_order_per_channel),
        cmocka_unit_test(test_frame_longer_than_buffer_is_dropped_not_truncated),
        cmocka_unit_test(test_rx_queue_refuses_when_full),
        cmocka_unit_test(test_gripper_connects_once_and_releases),
        cmocka_unit_test(test_led_changes_are_recorded),
        cmocka_unit_test(test_random_replays_script_then_xorshift),
        cmocka_unit_test(test_telemetry_is_recorded),
        cmocka_unit_test(test_radio_key_is_none_until_a_test_sets_one),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
