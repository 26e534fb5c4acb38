// SIL: gaps wider than the presets' 0.67 m (issue 11 item 8) cost no
// robot. On the gaps preset with 0.9 m gaps — more than a docked pair
// spans (0.745 m), less than a line of three (1.49 m) — every
// self-assembling heuristic and the MAB controller run without a fall,
// with the gaps across H0's lines (vertical strips) and across H8's
// (horizontal strips); on 2.5 m gaps, which only a line of five spans,
// shorter lines turn back. Before the span rule (bridging.h, "Gaps a line
// can span") these seeds lost robots in pairs: fixed:bridging_h seed 3 at
// 34 s, MAB seeds 1 and 3 (vertical) 4 each, fixed:bridging_v seed 2
// (horizontal) 2 at 114 s, MAB seeds 4 and 5 (horizontal) 4 each; on
// 2.5 m gaps fixed:bridging_h seeds 1–3 lost 4 each in 1000 s.
#include <cstdio>
#include <string>

#include "sil_support.hpp"

using namespace sil;

namespace {

struct Outcome {
    int falls = 0;
    int refused = 0;       // H0/H8 gap refusals counted at the end (robots still bridging)
    int far_surface = 0;   // the farthest surface any robot reached (0: the start's)
};

// `file` under tests/sil/scenarios, default sensor noise (the real case).
Outcome run(const std::string &file, const std::string &controller, double seconds, uint64_t seed)
{
    SimConfig c;
    c.scenario = scenario_from_file(std::string(SIL_SCENARIO_DIR) + "/" + file);
    c.physics = backend();
    c.robots = 5;
    c.seconds = seconds;
    c.seed = seed;
    c.controller = controller;
    Simulation s(c);
    Outcome o;
    const int start = s.layout().surface_index(s.robot(0).pose().p);
    while (s.ticks() < s.total_ticks()) {
        s.tick();
        if (s.ticks() % 20 != 0) continue;  // every second
        for (int i = 0; i < s.robot_count(); ++i) {
            if (!s.robot(i).alive()) continue;
            const int k = s.layout().surface_index(s.robot(i).pose().p);
            if (k >= 0) o.far_surface = std::max(o.far_surface, std::abs(k - start));
        }
    }
    o.falls = s.falls();
    for (int i = 0; i < s.robot_count(); ++i) {
        if (!s.robot(i).alive()) continue;
        const bhv_state_t &b = s.robot(i).firmware()->bhv;
        if (b.id == BHV_BRIDGING_H) o.refused += static_cast<int>(b.u.bridging_h.gaps_refused);
        if (b.id == BHV_BRIDGING_V) o.refused += static_cast<int>(b.u.bridging_v.gaps_refused);
    }
    std::printf("%s %s seed %llu, %.0f s: %d falls, %d gap refusals, farthest surface %d\n", file.c_str(),
                controller.c_str(), static_cast<unsigned long long>(seed), seconds, o.falls, o.refused, o.far_surface);
    return o;
}

const char *const kVertical = "wide_gaps_0_9.toml";              // strips along y: H0's lines meet them
const char *const kHorizontal = "wide_gaps_0_9_horizontal.toml";  // strips along x: H8's do

}  // namespace

// The heuristics that meet the gaps head on: lines of two probe a gap and
// turn back, longer lines cross it, and no robot falls.
static void test_bridging_lines_meeting_0_9_m_gaps_lose_no_robot(void **)
{
    if (rests_on_the_span_rule()) {
        skip();
        return;
    }
    int refused = 0, crossed = 0;
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        const Outcome h = run(kVertical, "fixed:bridging_h", 600.0, seed);
        const Outcome v = run(kHorizontal, "fixed:bridging_v", 600.0, seed);
        assert_int_equal(h.falls, 0);
        assert_int_equal(v.falls, 0);
        refused += h.refused + v.refused;
        crossed += (h.far_surface > 0 ? 1 : 0) + (v.far_surface > 0 ? 1 : 0);
    }
    // Measured: refusals on 2 of 6 runs (23 and 7: pairs probing a gap
    // and turning back), and on all 6 lines of three or more crossed, to
    // the far (fifth) surface.
    assert_true(refused > 0);  // the rule was what kept them up, not runs that never met a gap
    assert_true(crossed > 0);  // lines that span 0.9 m still cross it
}

// The same heuristics running beside the gaps, and Sweeping (whose line
// comes apart at a gap instead of crossing it): no falls either.
static void test_other_self_assembling_runs_on_0_9_m_gaps_lose_no_robot(void **)
{
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        assert_int_equal(run(kHorizontal, "fixed:bridging_h", 600.0, seed).falls, 0);
        assert_int_equal(run(kVertical, "fixed:bridging_v", 600.0, seed).falls, 0);
        assert_int_equal(run(kVertical, "fixed:sweeping", 600.0, seed).falls, 0);
        assert_int_equal(run(kHorizontal, "fixed:sweeping", 600.0, seed).falls, 0);
    }
}

// 2.5 m gaps, which only a line of five spans: shorter lines probe and turn
// back. Seed 2 lost a pair at 95 s when the depth was counted from the
// commanded speed alone: trapped between the gap and a robot ahead of its
// head, the pair reversed every 2 s, its ends disagreeing for a tick each
// time, and its count drifted under the truth (line.c, track_gaps).
static void test_lines_shorter_than_a_2_5_m_gap_turn_back_from_it(void **)
{
    if (rests_on_the_span_rule()) {
        skip();
        return;
    }
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        assert_int_equal(run("wide_gaps_2_5.toml", "fixed:bridging_h", 1000.0, seed).falls, 0);
    }
}

// The MAB controller over the whole repository, 2000 s: the seeds that
// lost 2–4 robots each before the rule.
static void test_mab_swarms_on_0_9_m_gaps_lose_no_robot(void **)
{
    if (rests_on_the_span_rule()) {
        skip();
        return;
    }
    assert_int_equal(run(kVertical, "mab", 2000.0, 1).falls, 0);
    assert_int_equal(run(kVertical, "mab", 2000.0, 3).falls, 0);
    assert_int_equal(run(kHorizontal, "mab", 2000.0, 4).falls, 0);
    assert_int_equal(run(kHorizontal, "mab", 2000.0, 5).falls, 0);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bridging_lines_meeting_0_9_m_gaps_lose_no_robot),
        cmocka_unit_test(test_other_self_assembling_runs_on_0_9_m_gaps_lose_no_robot),
        cmocka_unit_test(test_lines_shorter_than_a_2_5_m_gap_turn_back_from_it),
        cmocka_unit_test(test_mab_swarms_on_0_9_m_gaps_lose_no_robot),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
