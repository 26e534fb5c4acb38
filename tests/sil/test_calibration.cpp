// SIL: calibration of each physics backend against the robot's facts
// (Table 3.1): the straight-line speed at V_max, the turn rate at Ω_max,
// and a docked line of three's time across a 0.67 m gap. The figures are
// printed (docs/physics.md); the assertions hold on both backends.
//
// Both backends apply rolling resistance after the drive (Box2D's damping
// of 2 /s, and ODE's copy of it), so a body held at a commanded speed runs
// at speed / (1 + 2 /s · 1/60 s) = 96.8 % of it: 0.4839 m/s for V_max,
// 0.6387 rad/s for Ω_max (measured, both backends). That is what is asked.
#include <cmath>
#include <cstdio>

#include "sil_support.hpp"

using namespace sil;

namespace {

constexpr float kSteadyShare = 1.0f / (1.0f + 2.0f / 60.0f);  // rolling resistance 2 /s, 60 Hz step

// Wheel speeds [rad/s] for a body twist (Eq. 3.1, 3.2).
float wheel_left(float v, float w) { return (2.0f * v - w * HAL_WHEEL_BASE_M) / (2.0f * HAL_WHEEL_RADIUS_M); }
float wheel_right(float v, float w) { return (2.0f * v + w * HAL_WHEEL_BASE_M) / (2.0f * HAL_WHEEL_RADIUS_M); }

}  // namespace

// After a 2 s run-up, 10 s at V_max: the mean speed is V_max less the
// rolling resistance's share, to 0.5 %.
static void test_a_robot_driven_at_v_max_goes_v_max(void **)
{
    SimConfig c = quiet_config("empty_small", 1, 12.0);
    c.controller = "none";
    c.collision_avoidance = false;
    c.start_poses = {{{1.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    s.set_script(0, constant_wheels(kVmaxWheel, kVmaxWheel));
    run_until(s, 2.0);
    const Vec2 p0 = s.robot(0).pose().p;
    run_until(s, 12.0);
    const float v = length(s.robot(0).pose().p - p0) / 10.0f;
    std::printf("%s: straight-line speed at V_max %.4f m/s (Table 3.1: %.2f)\n", backend().c_str(), static_cast<double>(v),
                static_cast<double>(HAL_V_MAX_MPS));
    assert_true(std::fabs(v - kSteadyShare * HAL_V_MAX_MPS) < 0.005f * HAL_V_MAX_MPS);
}

// Turning on the spot at Ω_max for 5 s after a 1 s run-up: the mean yaw
// rate is Ω_max less the rolling resistance's share to 0.5 %, and the
// centre stays within 1 cm.
static void test_a_robot_turned_at_omega_max_turns_at_omega_max(void **)
{
    SimConfig c = quiet_config("empty_small", 1, 6.0);
    c.controller = "none";
    c.start_poses = {{{4.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    s.set_script(0, constant_wheels(wheel_left(0.0f, HAL_OMEGA_MAX_RADPS), wheel_right(0.0f, HAL_OMEGA_MAX_RADPS)));
    run_until(s, 1.0);
    float turned = 0.0f, last = s.robot(0).pose().heading_rad;
    const Vec2 p0 = s.robot(0).pose().p;
    while (s.time_s() < 6.0 - 1e-9) {
        s.tick();
        turned += wrap_angle(s.robot(0).pose().heading_rad - last);
        last = s.robot(0).pose().heading_rad;
    }
    const float w = turned / 5.0f;
    std::printf("%s: turn rate at Omega_max %.4f rad/s (Table 3.1: %.2f), centre moved %.4f m\n", backend().c_str(),
                static_cast<double>(w), static_cast<double>(HAL_OMEGA_MAX_RADPS),
                static_cast<double>(length(s.robot(0).pose().p - p0)));
    assert_true(std::fabs(w - kSteadyShare * HAL_OMEGA_MAX_RADPS) < 0.005f * HAL_OMEGA_MAX_RADPS);
    assert_true(length(s.robot(0).pose().p - p0) < 0.01f);
}

// A docked line of three (0.745 m apart) at 0.25 m/s across the first
// 0.67 m gap: from the head's centre reaching the near edge to the tail's
// leaving the far one it travels 0.67 + 2 · 0.745 = 2.16 m, 8.93 s at
// 96.8 % of 0.25 m/s; measured within 3 %, nobody falling.
static void test_a_docked_line_of_three_crosses_a_gap_in_the_time_its_length_takes(void **)
{
    constexpr float kSpacing_m = 0.745f, kSpeed_mps = 0.25f;
    SimConfig c = quiet_config("gaps", 3, 30.0);
    c.scenario.width_m = 14.0f;
    c.scenario.height_m = 6.0f;
    c.scenario.gaps = 1;
    c.controller = "none";
    Simulation probe(c);
    const GapStrip g = probe.layout().gaps.at(0);
    for (int i = 0; i < 3; ++i) c.start_poses.push_back({{g.lo - 0.5f - static_cast<float>(2 - i) * kSpacing_m, 3.0f}, 0.0f});
    Simulation s(c);
    const float w = kSpeed_mps / HAL_WHEEL_RADIUS_M;
    for (int i = 0; i < 3; ++i) {
        const bool grips = i < 2;
        s.set_script(i, [grips, w](const hal_t *hal, uint64_t tick) {
            if (tick == 0 && grips) assert_int_equal(hal_gripper_connect(hal), HAL_OK);
            hal_motor_set(hal, w, w);
        });
    }
    double head_in = -1.0, tail_out = -1.0;
    while (s.time_s() < 30.0 && tail_out < 0.0) {
        s.tick();
        assert_int_equal(s.falls(), 0);
        if (head_in < 0.0 && s.robot(2).pose().p.x >= g.lo) head_in = s.time_s();
        if (tail_out < 0.0 && s.robot(0).pose().p.x >= g.hi) tail_out = s.time_s();
    }
    const double t = tail_out - head_in, want = (g.hi - g.lo + 2.0 * kSpacing_m) / (kSteadyShare * kSpeed_mps);
    std::printf("%s: a docked line of three crossed a %.2f m gap in %.2f s (its length at 96.8 %% of 0.25 m/s: %.2f s)\n",
                backend().c_str(), static_cast<double>(g.hi - g.lo), t, want);
    assert_true(head_in > 0.0 && tail_out > 0.0);
    assert_true(std::fabs(t - want) < 0.03 * want);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_robot_driven_at_v_max_goes_v_max),
        cmocka_unit_test(test_a_robot_turned_at_omega_max_turns_at_omega_max),
        cmocka_unit_test(test_a_docked_line_of_three_crosses_a_gap_in_the_time_its_length_takes),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
