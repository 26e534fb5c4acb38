// SIL: gaps, falling, and crossing a gap as a connected pair.
#include "sil_support.hpp"

using namespace sil;

// First gap of the gaps preset: x in [1.064, 1.734].
constexpr float kGapLo = 1.064f, kGapHi = 1.734f;

static void test_lone_robot_with_gap_avoidance_off_falls_into_the_gap(void **)
{
    SimConfig c = narrow_gaps_config(1, 30.0);
    c.gap_avoidance = false;  // firmware Alg. 5 off; Exploring runs straight over dirt
    c.start_poses = {{{0.5f, 4.0f}, 0.0f}};
    Simulation s(c);
    run_until(s, 30.0);
    assert_int_equal(s.falls(), 1);
    assert_true(s.robot(0).fallen());
    assert_false(s.robot(0).alive());
    // It fell as its centre passed the gap's edge, about 1.1 s after starting.
    assert_true(s.robot(0).fell_at_s() > 1.0 && s.robot(0).fell_at_s() < 2.0);
}

static void test_lone_explorer_with_gap_avoidance_never_falls_in_an_hour(void **)
{
    SimConfig c = narrow_gaps_config(1, 3600.0, 7);
    c.noise = SensorNoise{};  // default noise on: the real case
    Simulation s(c);
    float max_x = 0.0f;
    while (s.ticks() < s.total_ticks()) {
        s.tick();
        assert_int_equal(s.falls(), 0);
        max_x = std::max(max_x, s.robot(0).pose().p.x);
    }
    assert_true(max_x < kGapLo);             // stayed on the first surface
    assert_true(s.team_cleaned_m2() > 1.0);  // and was moving and cleaning
}

static void test_a_lone_robot_never_crosses_a_gap(void **)
{
    // Pushed at full speed across, it falls: it can never reach surface 2.
    SimConfig c = narrow_gaps_config(1, 10.0);
    c.controller = "none";
    c.start_poses = {{{0.7f, 4.0f}, 0.0f}};
    Simulation s(c);
    s.set_script(0, constant_wheels(kVmaxWheel, kVmaxWheel));
    run_until(s, 10.0);
    assert_int_equal(s.falls(), 1);
}

static void test_two_connected_robots_cross_a_gap_and_neither_falls(void **)
{
    SimConfig c = narrow_gaps_config(2, 20.0);
    c.controller = "none";
    // A train facing the gap: robot 0 behind, robot 1 0.72 m ahead (bodies
    // 12 cm apart, inside the gripper's reach).
    c.start_poses = {{{0.33f, 4.0f}, 0.0f}, {{1.05f - 0.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    hal_status_t connected = HAL_ERR_INVALID;
    // Drive at 0.3 m/s until the rear robot's GPS says it is 0.1 m past
    // the gap; the front robot is driven the same (its partner's word).
    bool go = true;
    const float w = 0.3f / 0.167f;
    s.set_script(0, [&](const hal_t *hal, uint64_t tick) {
        if (tick == 0) connected = hal_gripper_connect(hal);
        go = hal_gps_read(hal).x_m < kGapHi + 0.1f;
        hal_motor_set(hal, go ? w : 0.0f, go ? w : 0.0f);
    });
    s.set_script(1, [&](const hal_t *hal, uint64_t) { hal_motor_set(hal, go ? w : 0.0f, go ? w : 0.0f); });
    bool both_over_gap_once = false;
    bool one_over_gap_held = false;
    while (s.time_s() < 12.0) {
        s.tick();
        assert_int_equal(s.falls(), 0);
        const bool g0 = s.layout().over_gap(s.robot(0).pose().p), g1 = s.layout().over_gap(s.robot(1).pose().p);
        both_over_gap_once = both_over_gap_once || (g0 && g1);
        one_over_gap_held = one_over_gap_held || g0 || g1;
    }
    assert_int_equal(connected, HAL_OK);
    assert_int_equal(s.robot(0).gripping(), 1);
    assert_true(one_over_gap_held);
    assert_false(both_over_gap_once);
    // Both are now on the second surface.
    assert_int_equal(s.layout().surface_index(s.robot(0).pose().p), 1);
    assert_int_equal(s.layout().surface_index(s.robot(1).pose().p), 1);
    assert_true(s.robot(0).pose().p.x > kGapHi);
}

static void test_released_robot_over_the_gap_falls(void **)
{
    SimConfig c = narrow_gaps_config(2, 20.0);
    c.controller = "none";
    c.start_poses = {{{0.33f, 4.0f}, 0.0f}, {{1.05f, 4.0f}, 0.0f}};
    Simulation s(c);
    bool let_go = false;
    s.set_script(0, [&](const hal_t *hal, uint64_t tick) {
        if (tick == 0) hal_gripper_connect(hal);
        if (!let_go && s.layout().over_gap(s.robot(1).pose().p)) {  // let go mid-gap, and stop
            hal_gripper_disconnect(hal);
            let_go = true;
        }
        const float w = let_go ? 0.0f : 0.3f / 0.167f;
        hal_motor_set(hal, w, w);
    });
    s.set_script(1, constant_wheels(0.3f / 0.167f, 0.3f / 0.167f));
    run_until(s, 6.0);
    assert_true(let_go);
    assert_true(s.robot(1).fallen());
    assert_false(s.robot(0).fallen());
    assert_int_equal(s.falls(), 1);
}

static void test_connect_fails_without_an_aligned_neighbour(void **)
{
    SimConfig c = quiet_config("empty_small", 2, 1.0);
    c.controller = "none";
    c.start_poses = {{{2.0f, 4.0f}, 0.0f}, {{2.0f, 5.0f}, 0.0f}};  // beside, not in front
    Simulation s(c);
    hal_status_t r = HAL_OK;
    s.set_script(0, [&](const hal_t *hal, uint64_t tick) {
        if (tick == 0) r = hal_gripper_connect(hal);
    });
    s.tick();
    assert_int_equal(r, HAL_ERR_NOT_ALIGNED);
    assert_int_equal(s.robot(0).gripping(), -1);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lone_robot_with_gap_avoidance_off_falls_into_the_gap),
        cmocka_unit_test(test_lone_explorer_with_gap_avoidance_never_falls_in_an_hour),
        cmocka_unit_test(test_a_lone_robot_never_crosses_a_gap),
        cmocka_unit_test(test_two_connected_robots_cross_a_gap_and_neither_falls),
        cmocka_unit_test(test_released_robot_over_the_gap_falls),
        cmocka_unit_test(test_connect_fails_without_an_aligned_neighbour),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
