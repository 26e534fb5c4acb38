// SIL: the §3.2.1 cleaning model as the simulator applies it.
#include "sil_support.hpp"

using namespace sil;

static void test_straight_run_at_v_max_cleans_the_expected_area(void **)
{
    // 10 s at V_max over fresh dirt: 5 m × 1.0 m head × 14.9 % = 0.745 m²,
    // i.e. the thesis's maximum cleaning speed of 0.0745 m²/s.
    SimConfig c = quiet_config("empty", 1, 10.0);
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
    SimConfig c = quiet_config("empty", 1, 20.0);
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
        SimConfig c = quiet_config("empty", 1, seconds);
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
    SimConfig c = quiet_config("empty", 1, 1.0);
    c.scenario.dirt = DirtPattern::kPatchy;
    Simulation s(c);
    const double share = s.dirt().initial_m2() / 64.0;
    assert_true(share > 0.1 && share < 0.9);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_straight_run_at_v_max_cleans_the_expected_area),
        cmocka_unit_test(test_a_second_pass_collects_less_than_the_first),
        cmocka_unit_test(test_slow_pass_removes_more_per_pass_but_cleans_slower),
        cmocka_unit_test(test_nothing_is_cleaned_over_a_gap_and_dirt_only_lies_on_surfaces),
        cmocka_unit_test(test_patchy_dirt_has_clean_and_dirty_surface),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
