// SIL: the §3.2.1 cleaning model as the simulator applies it.
#include "sil_support.hpp"

using namespace sil;

static void test_straight_run_at_v_max_cleans_the_expected_area(void **)
{
    // 10 s at V_max over fresh dirt: 5 m × 1.0 m head × 14.9 % = 0.745 m²,
    // i.e. the thesis's maximum cleaning speed of 0.0745 m²/s.
    SimConfig c = quiet_config("empty_small", 1, 10.0);
    c.controller = "none";
    c.start_poses = {{{1.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    s.set_script(0, constant_wheels(kVmaxWheel, kVmaxWheel));
    run_until(s, 10.0);
    const double expected = 0.5 * 10.0 * 0.0745 / 0.5;
    const double got = s.robot(0).cleaned_m2();
    assert_true(std::fabs(got - expected) / expected < 0.05);
    assert_float_equal(c.cleaning.head_width_m(), 1.0f, 1e-6f);
}

static void test_a_second_pass_collects_less_than_the_first(void **)
{
    SimConfig c = quiet_config("empty_small", 1, 20.0);
    c.controller = "none";
    c.start_poses = {{{1.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    s.set_script(0, [](const hal_t *hal, uint64_t tick) {
        const float w = tick < 160 ? kVmaxWheel : -kVmaxWheel;  // 8 s out, 8 s back
        hal_motor_set(hal, w, w);
    });
    run_until(s, 8.0);
    const double first = s.robot(0).cleaned_m2();
    run_until(s, 16.0);
    const double second = s.robot(0).cleaned_m2() - first;
    // Same strip again: 14.9 % of the 85.1 % left.
    assert_true(second < first);
    assert_float_equal(second / first, 0.851, 0.05);
}

static void test_slow_pass_removes_more_per_pass_but_cleans_slower(void **)
{
    auto run = [](float v_mps, double seconds) {
        SimConfig c = quiet_config("empty_small", 1, seconds);
        c.controller = "none";
        c.start_poses = {{{1.0f, 4.0f}, 0.0f}};
        Simulation s(c);
        s.set_script(0, constant_wheels(v_mps / 0.167f, v_mps / 0.167f));
        run_until(s, seconds);
        return s.robot(0).cleaned_m2();
    };
    const double fast = run(0.5f, 8.0);   // 4 m at 14.9 %
    const double slow = run(0.25f, 16.0); // same 4 m, 27.6 % per pass
    assert_true(slow > fast);             // more per metre
    assert_true(slow / 16.0 < fast / 8.0);  // less per second: V_max is the best rate
}

static void test_nothing_is_cleaned_over_a_gap_and_dirt_only_lies_on_surfaces(void **)
{
    SimConfig c = narrow_gaps_config(1, 1.0);
    Simulation s(c);
    const DirtField &d = s.dirt();
    assert_float_equal(d.density_at({1.4f, 4.0f}), 0.0f, 0.0f);  // inside the first gap
    assert_float_equal(d.density_at({0.5f, 4.0f}), 1.0f, 0.0f);
    // Initial dirt = the surfaces' area: 8 × (8 − 4 × 0.67) m² within a cell row.
    assert_float_equal(d.initial_m2(), 8.0 * (8.0 - 4 * 0.67), 0.5);
}

static void test_patchy_dirt_has_clean_and_dirty_surface(void **)
{
    SimConfig c = quiet_config("empty_small", 1, 1.0);
    c.scenario.dirt = DirtPattern::kPatchy;
    Simulation s(c);
    const double share = s.dirt().initial_m2() / 64.0;
    assert_true(share > 0.1 && share < 0.9);
}

// Item 6 of issue 11: the obstacles surface started with 400 m² of dirt of
// which 70.5 m² lay under its 50 pillars. Dirt at start is now the
// reachable surface only, and no cell under a pillar holds dirt.
static void test_no_dirt_lies_under_pillars_and_dirt_at_start_is_reachable_surface(void **)
{
    Simulation s(quiet_config("obstacles", 5, 1.0, 3));
    const DirtField &d = s.dirt();
    const Layout &l = s.layout();
    assert_int_equal(static_cast<int>(l.obstacles.size()), 50);
    const double pillars_m2 = 50.0 * 3.14159265 * 0.67 * 0.67;  // 70.5 m²
    // 400 m² less the pillars, to within the cells on their rims (a 0.05 m
    // cell grid resolves a 0.67 m disc to about 0.5 %).
    assert_float_equal(d.initial_m2(), 400.0 - pillars_m2, 0.01 * pillars_m2);
    assert_true(d.initial_m2() < 400.0 - 0.98 * pillars_m2);
    int checked = 0;
    for (const Vec2 &o : l.obstacles) {
        assert_float_equal(d.density_at(o), 0.0f, 0.0f);                              // centre
        assert_float_equal(d.density_at(o + Vec2{0.6f, 0.0f}), 0.0f, 0.0f);           // inside the rim
        assert_float_equal(d.density_at(o + Vec2{0.0f, 0.75f}), 1.0f, 0.0f);          // just outside
        ++checked;
    }
    assert_int_equal(checked, 50);
    // The empty surface of the same size holds all 400 m².
    Simulation e(quiet_config("empty", 1, 1.0, 3));
    assert_float_equal(e.dirt().initial_m2(), 400.0, 1e-6);
}

// Moving pillars hide the dirt under their new places and give it back when
// they move off; the cells the first pillars stood on come out clean.
static void test_moved_pillars_hide_dirt_and_give_it_back(void **)
{
    Layout l = make_layout(scenario_preset("empty_small"), EnvType::kObstacles);
    l.obstacles = {{2.0f, 2.0f}};
    Rng rng(1, 0);
    DirtField d(l, 0.05f, DirtPattern::kUniform, 0, 1.0f, rng);
    const double disc = d.covered_cells() * 0.05 * 0.05;
    // 556 cells of 0.05 m: 1.39 m² for the 1.41 m² disc centred on a cell corner.
    assert_float_equal(disc, 3.14159265 * 0.67 * 0.67, 0.03);
    assert_float_equal(d.initial_m2(), 64.0 - disc, 1e-6);
    assert_float_equal(d.hidden_m2(), 0.0, 0.0);
    l.obstacles = {{5.0f, 5.0f}};
    d.cover(l);
    assert_float_equal(d.density_at({5.0f, 5.0f}), 0.0f, 0.0f);  // hidden under the pillar
    assert_float_equal(d.density_at({2.0f, 2.0f}), 0.0f, 0.0f);  // the first place comes out clean
    assert_float_equal(d.hidden_m2(), disc, 1e-6);
    assert_float_equal(d.remaining_m2(), 64.0 - 2.0 * disc, 1e-6);
    // The dirt on the surface, seen or hidden, never exceeds the start.
    assert_true(d.remaining_m2() + d.hidden_m2() <= d.initial_m2() + 1e-9);
    l.obstacles = {{6.0f, 2.0f}};
    d.cover(l);
    assert_float_equal(d.density_at({5.0f, 5.0f}), 1.0f, 0.0f);  // given back as it was
    assert_float_equal(d.remaining_m2() + d.hidden_m2(), 64.0 - disc, 1e-6);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_straight_run_at_v_max_cleans_the_expected_area),
        cmocka_unit_test(test_a_second_pass_collects_less_than_the_first),
        cmocka_unit_test(test_slow_pass_removes_more_per_pass_but_cleans_slower),
        cmocka_unit_test(test_nothing_is_cleaned_over_a_gap_and_dirt_only_lies_on_surfaces),
        cmocka_unit_test(test_patchy_dirt_has_clean_and_dirty_surface),
        cmocka_unit_test(test_no_dirt_lies_under_pillars_and_dirt_at_start_is_reachable_surface),
        cmocka_unit_test(test_moved_pillars_hide_dirt_and_give_it_back),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
