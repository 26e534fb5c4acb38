// SIL: the sensor models seen through the HAL, as the firmware sees them.
#include "sil_support.hpp"

using namespace sil;

static void test_ir_readings_rise_as_a_robot_approaches_a_wall(void **)
{
    SimConfig c = quiet_config("empty_small", 1, 20.0);
    c.controller = "none";
    c.start_poses = {{{5.0f, 4.0f}, 0.0f}};  // facing the wall at x = 8
    Simulation s(c);
    const float slow = 0.2f / 0.167f;        // 0.2 m/s
    std::vector<float> front;
    s.set_script(0, [&](const hal_t *hal, uint64_t) {
        float ir[HAL_IR_COUNT];
        hal_ir_read(hal, ir);
        front.push_back(ir[0]);
        hal_motor_set(hal, slow, slow);
    });
    run_until(s, 15.0);
    assert_true(front.size() > 200);
    assert_float_equal(front.front(), 0.0f, 0.0f);  // 2.7 m from the wall: out of range
    for (size_t i = 1; i < front.size(); ++i) assert_true(front[i] >= front[i - 1] - 1e-5f);
    assert_true(front.back() > 0.95f);              // touching the wall
    // The robot stops at the wall: it never passes through it.
    assert_true(s.robot(0).pose().p.x <= 8.0f - 0.3f + 0.01f);
}

static void test_gap_sensors_see_the_gap_before_the_centre_reaches_it(void **)
{
    SimConfig c = narrow_gaps_config(1, 10.0);
    c.controller = "none";
    // First gap spans x in [1.064, 1.734]; front sensor 0.25 m ahead.
    c.start_poses = {{{0.5f, 4.0f}, 0.0f}};
    Simulation s(c);
    bool saw_front = false;
    float x_at_detection = -1.0f;
    s.set_script(0, [&](const hal_t *hal, uint64_t) {
        const bool g = hal_gap_read(hal, HAL_GAP_FRONT);
        if (g && !saw_front) {
            saw_front = true;
            x_at_detection = hal_gps_read(hal).x_m;
        }
        const float w = saw_front ? 0.0f : 0.1f / 0.167f;
        hal_motor_set(hal, w, w);
        assert_false(hal_gap_read(hal, HAL_GAP_BACK));
    });
    run_until(s, 8.0);
    assert_true(saw_front);
    assert_float_equal(x_at_detection, 1.064f - 0.25f, 0.01f);
    assert_int_equal(s.falls(), 0);
}

static void test_dirt_cameras_see_cleaned_surface_behind(void **)
{
    SimConfig c = quiet_config("empty_small", 1, 10.0);
    c.controller = "none";
    c.start_poses = {{{2.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    float dirt[HAL_DIRT_COUNT] = {0};
    s.set_script(0, [&](const hal_t *hal, uint64_t) {
        hal_dirt_read(hal, dirt);
        hal_motor_set(hal, kVmaxWheel, kVmaxWheel);
    });
    run_until(s, 4.0);
    assert_float_equal(dirt[HAL_DIRT_FRONT], 1.0f, 1e-6f);  // ahead: untouched
    assert_true(dirt[HAL_DIRT_BACK] < 0.95f);               // behind: one pass taken
    assert_true(dirt[HAL_DIRT_BACK] > 0.80f);               // a pass takes only 14.9 %
}

static void test_gripper_camera_sees_the_led_of_an_aligned_neighbour(void **)
{
    SimConfig c = quiet_config("empty_small", 2, 2.0);
    c.controller = "none";
    c.start_poses = {{{3.0f, 4.0f}, 0.0f}, {{3.7f, 4.0f}, 1.0f}};
    Simulation s(c);
    hal_led_t seen = HAL_LED_COUNT;
    s.set_script(1, [](const hal_t *hal, uint64_t) { hal_led_set(hal, HAL_LED_GREEN); });
    s.set_script(0, [&](const hal_t *hal, uint64_t) { seen = hal_gripper_camera(hal); });
    run_until(s, 0.2);
    assert_int_equal(seen, HAL_LED_GREEN);
    assert_int_equal(s.robot(1).led(), HAL_LED_GREEN);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ir_readings_rise_as_a_robot_approaches_a_wall),
        cmocka_unit_test(test_gap_sensors_see_the_gap_before_the_centre_reaches_it),
        cmocka_unit_test(test_dirt_cameras_see_cleaned_surface_behind),
        cmocka_unit_test(test_gripper_camera_sees_the_led_of_an_aligned_neighbour),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
