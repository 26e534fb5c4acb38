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
    // It fell as its centre passed the gap's edge, about 1.1 s after
    // starting. On ODE the fall is counted later: the body first tips over
    // the edge, then drops PhysicsParams::ode.fall_depth_m (0.3 m) into the
    // gap (measured: 2.05 s), so its bound is 1 s longer.
    const double latest_s = on_ode() ? 3.0 : 2.0;
    assert_true(s.robot(0).fell_at_s() > 1.0 && s.robot(0).fell_at_s() < latest_s);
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

// A docked pair driven over the first gap (0.67 m). Box2D's rule lets it
// cross: one centre is always over a surface. On ODE the pair is one rigid
// body standing on the gap's near edge: once its centre of mass (0.36 m
// ahead of the rear robot's centre) is past that edge, and before the front
// robot's base reaches the far surface, nothing holds it up and it tips; the
// front robot drops into the gap by gravity (docs/physics.md: statics of a
// line over a gap — a pair cannot span 0.67 m, a line of three can). Same
// run, each backend's physics: the assertions differ for that reason.
static void test_two_connected_robots_cross_a_gap_by_rule_and_tip_into_it_by_gravity(void **)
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
    bool gripping_when_fell = false;
    while (s.time_s() < 12.0) {
        s.tick();
        if (!on_ode()) assert_int_equal(s.falls(), 0);
        if (s.falls() > 0) break;
        gripping_when_fell = s.robot(0).gripping() == 1;
        const bool g0 = s.layout().over_gap(s.robot(0).pose().p), g1 = s.layout().over_gap(s.robot(1).pose().p);
        both_over_gap_once = both_over_gap_once || (g0 && g1);
        one_over_gap_held = one_over_gap_held || g0 || g1;
    }
    assert_int_equal(connected, HAL_OK);
    assert_true(one_over_gap_held);
    assert_false(both_over_gap_once);
    if (on_ode()) {
        // The front robot fell by gravity, still gripped, its partner on the near surface.
        assert_int_equal(s.falls(), 1);
        assert_true(s.robot(1).fallen());
        assert_true(gripping_when_fell);
        assert_false(s.robot(0).fallen());
        assert_int_equal(s.layout().surface_index(s.robot(0).pose().p), 0);
        return;
    }
    assert_int_equal(s.robot(0).gripping(), 1);
    // Both are now on the second surface.
    assert_int_equal(s.layout().surface_index(s.robot(0).pose().p), 1);
    assert_int_equal(s.layout().surface_index(s.robot(1).pose().p), 1);
    assert_true(s.robot(0).pose().p.x > kGapHi);
}

// A docked pair driven at a 1.0 m gap, wider than the pair's 0.72 m
// spacing: it cannot span it, and falls, on Box2D by the rule (both
// centres over the gap, no member on a surface), on ODE by gravity (it
// tips off the near edge before both centres are over the gap).
static void test_a_docked_pair_driven_at_a_gap_it_cannot_span_falls(void **)
{
    SimConfig c = narrow_gaps_config(2, 15.0);
    c.scenario.gaps = 1;
    c.scenario.gap_width_m = 1.0f;
    c.controller = "none";
    Simulation probe(c);  // where the gap is
    const float lo = probe.layout().gaps.at(0).lo;
    c.start_poses = {{{lo - 1.5f, 4.0f}, 0.0f}, {{lo - 0.78f, 4.0f}, 0.0f}};
    Simulation s(c);
    hal_status_t connected = HAL_ERR_INVALID;
    const float w = 0.3f / 0.167f;
    s.set_script(0, [&](const hal_t *hal, uint64_t tick) {
        if (tick == 0) connected = hal_gripper_connect(hal);
        hal_motor_set(hal, w, w);
    });
    s.set_script(1, constant_wheels(w, w));
    run_until(s, 15.0);
    assert_int_equal(connected, HAL_OK);
    assert_true(s.falls() >= 1);
    assert_true(s.robot(1).fallen());  // the front one at least
    // Neither reached the far surface.
    for (int i = 0; i < 2; ++i) {
        if (!s.robot(i).fallen()) assert_int_equal(s.layout().surface_index(s.robot(i).pose().p), 0);
    }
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
        cmocka_unit_test(test_two_connected_robots_cross_a_gap_by_rule_and_tip_into_it_by_gravity),
        cmocka_unit_test(test_a_docked_pair_driven_at_a_gap_it_cannot_span_falls),
        cmocka_unit_test(test_released_robot_over_the_gap_falls),
        cmocka_unit_test(test_connect_fails_without_an_aligned_neighbour),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
