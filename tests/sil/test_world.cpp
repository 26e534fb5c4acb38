// SIL: environments (chapter 3, §4.5, §5.5, §6.2.3) and contact physics.
#include "sil_support.hpp"

using namespace sil;

static void test_four_gaps_make_five_surfaces(void **)
{
    Simulation s(quiet_config("gaps", 5, 1.0));
    assert_int_equal(s.layout().gaps.size(), 4);
    assert_int_equal(s.layout().surface_count(), 5);
    for (const GapStrip &g : s.layout().gaps) assert_float_equal(g.hi - g.lo, 0.67f, 1e-5f);
    // Every robot starts on the first surface.
    for (int i = 0; i < 5; ++i) assert_int_equal(s.layout().surface_index(s.robot(i).pose().p), 0);
}

// Item 6 of issue 11: the four environment types share one surface size,
// so comparisons between them are not comparisons between sizes; the 8 m
// surface of §4.5.1 is a preset of its own.
static void test_every_environment_type_has_the_same_surface_size(void **)
{
    for (const char *preset : {"empty", "obstacles", "gaps", "gaps_obstacles", "dynamic_obstacles", "random"}) {
        const Scenario s = scenario_preset(preset);
        assert_float_equal(s.width_m, 20.0f, 0.0f);
        assert_float_equal(s.height_m, 20.0f, 0.0f);
    }
    const Scenario small = scenario_preset("empty_small");
    assert_float_equal(small.width_m, 8.0f, 0.0f);
    assert_float_equal(small.height_m, 8.0f, 0.0f);
    assert_int_equal(small.obstacles + small.gaps, 0);
}

static void test_obstacles_keep_off_gaps_the_start_area_and_each_other(void **)
{
    for (const char *preset : {"obstacles", "gaps_obstacles"}) {
        for (uint64_t seed = 1; seed <= 5; ++seed) {
            Simulation s(quiet_config(preset, 5, 1.0, seed));
            const Layout &l = s.layout();
            assert_int_equal(static_cast<int>(l.obstacles.size()), s.config().scenario.obstacles);
            for (size_t i = 0; i < l.obstacles.size(); ++i) {
                const Vec2 o = l.obstacles[i];
                assert_true(length(o - l.start_centre) >= l.start_radius_m + l.obstacle_radius_m);
                assert_false(l.over_gap(o + Vec2{l.obstacle_radius_m, 0.0f}));
                assert_false(l.over_gap(o - Vec2{l.obstacle_radius_m, 0.0f}));
                for (size_t j = i + 1; j < l.obstacles.size(); ++j)
                    assert_true(length(o - l.obstacles[j]) >= 2 * l.obstacle_radius_m + 0.6f);
                // A robot-wide passage to the walls too: no slot to wedge into.
                const float wall = std::min(std::min(o.x, o.y), std::min(l.width_m - o.x, l.height_m - o.y));
                assert_true(wall >= l.obstacle_radius_m + 0.6f);
            }
        }
    }
}

static void test_dynamic_obstacles_move_every_period(void **)
{
    SimConfig c = quiet_config("dynamic_obstacles", 5, 700.0);
    c.scenario.obstacle_period_s = 300.0f;
    Simulation s(c);
    const std::vector<Vec2> before = s.layout().obstacles;
    run_until(s, 299.0);
    assert_true(s.layout().obstacles[0].x == before[0].x);
    run_until(s, 300.0);
    const std::vector<Vec2> after = s.layout().obstacles;
    assert_int_equal(after.size(), before.size());
    int moved = 0;
    for (size_t i = 0; i < after.size(); ++i) moved += (after[i].x != before[i].x);
    assert_true(moved > static_cast<int>(after.size()) / 2);
    // The dirt under the pillars' new places is hidden (DirtField::cover):
    // no pillar's centre reads dirt, and hidden dirt is counted.
    for (const Vec2 &o : after) assert_true(s.dirt().density_at(o) == 0.0f);
    assert_true(s.dirt().covered_cells() > 0u);
    assert_true(s.dirt().hidden_m2() > 0.0);
}

static void test_random_sequence_draws_a_new_environment_each_episode(void **)
{
    SimConfig c = quiet_config("random", 3, 6000.0);
    c.scenario.episode_s = 100.0f;
    c.controller = "none";
    Simulation s(c);
    std::vector<EnvType> seen{s.layout().type};
    for (int e = 1; e <= 12; ++e) {
        run_until(s, 100.0 * e);
        assert_int_equal(s.episode(), e);
        seen.push_back(s.layout().type);
        for (int i = 0; i < 3; ++i) assert_true(s.robot(i).alive());
    }
    // §6.2.3: drawn from empty, obstacles and gaps; 13 draws show at least two.
    std::sort(seen.begin(), seen.end());
    assert_true(std::unique(seen.begin(), seen.end()) - seen.begin() >= 2);
    for (EnvType t : seen) assert_true(t != EnvType::kGapsObstacles);
}

static void test_nothing_passes_through_anything(void **)
{
    // Ten minutes of five explorers among 50 pillars: bodies never overlap
    // (a little solver slop allowed) and stay inside the walls.
    Simulation s(quiet_config("obstacles", 5, 600.0, 3));
    const float r = 0.3f, tol = 0.03f;
    while (s.ticks() < s.total_ticks()) {
        s.tick();
        for (int i = 0; i < 5; ++i) {
            const Vec2 p = s.robot(i).pose().p;
            assert_true(p.x >= r - tol && p.y >= r - tol && p.x <= 20.0f - r + tol && p.y <= 20.0f - r + tol);
            for (const Vec2 &o : s.layout().obstacles) assert_true(length(p - o) >= r + 0.67f - tol);
            for (int j = i + 1; j < 5; ++j) assert_true(length(p - s.robot(j).pose().p) >= 2 * r - tol);
        }
    }
}

static void test_a_driving_robot_pushes_an_idle_one_and_is_slowed(void **)
{
    SimConfig c = quiet_config("empty_small", 2, 6.0);
    c.controller = "none";
    c.start_poses = {{{2.0f, 4.0f}, 0.0f}, {{2.7f, 4.0f}, 0.0f}};
    Simulation s(c);
    s.set_script(0, constant_wheels(kVmaxWheel, kVmaxWheel));
    s.set_script(1, constant_wheels(0.0f, 0.0f));  // braking
    run_until(s, 6.0);
    const float d0 = s.robot(0).pose().p.x - 2.0f;
    const float d1 = s.robot(1).pose().p.x - 2.7f;
    // Equal traction: the braking robot holds; the pusher covers only the
    // 10 cm between them, not the 3 m of a free run, and never overlaps it.
    assert_true(d0 < 0.5f);
    assert_true(s.robot(1).pose().p.x - s.robot(0).pose().p.x >= 0.58f);
    assert_true(d1 >= -0.01f);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_four_gaps_make_five_surfaces),
        cmocka_unit_test(test_every_environment_type_has_the_same_surface_size),
        cmocka_unit_test(test_obstacles_keep_off_gaps_the_start_area_and_each_other),
        cmocka_unit_test(test_dynamic_obstacles_move_every_period),
        cmocka_unit_test(test_random_sequence_draws_a_new_environment_each_episode),
        cmocka_unit_test(test_nothing_passes_through_anything),
        cmocka_unit_test(test_a_driving_robot_pushes_an_idle_one_and_is_slowed),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
