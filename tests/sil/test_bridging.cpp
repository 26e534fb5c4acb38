// SIL: H0/H8 Bridging (§4.3.2, §5.4.2) through the real firmware — a line
// assembles, moves, crosses gaps without a fall, absorbs a late robot,
// survives a member taken out, and comes apart when the heuristic changes.
#include <cstdio>
#include <cstdlib>

#include "sil_support.hpp"

using namespace sil;

namespace {

SimConfig noisy_config(const std::string &preset, int robots, double seconds, uint64_t seed = 1)
{
    SimConfig c = quiet_config(preset, robots, seconds, seed);
    c.noise = SensorNoise{};  // the simulator's default noise: the real case
    return c;
}

// The size of the largest organism (robots joined by grippers).
int largest_organism(const Simulation &s)
{
    size_t best = 0;
    for (int i = 0; i < s.robot_count(); ++i) {
        if (s.robot(i).alive()) best = std::max(best, s.organism_of(i).size());
    }
    return static_cast<int>(best);
}

// Run until the largest organism has `n` robots or t_max; the time, or -1.
double run_until_organism(Simulation &s, int n, double t_max)
{
    while (s.time_s() < t_max) {
        s.tick();
        assert_int_equal(s.falls(), 0);
        if (largest_organism(s) >= n) return s.time_s();
    }
    return -1.0;
}

// H0 and H8 share one state type (bridging_state_t, the line machinery's).
const line_state_t &bridging(const Simulation &s, int i)
{
    const bhv_state_t &b = s.robot(i).firmware()->bhv;
    return b.id == BHV_BRIDGING_V ? b.u.bridging_v : b.u.bridging_h;
}

bool moving(const Simulation &s, int i)
{
    const int f = bridging(s, i).fsm;
    return f == LINE_MOVE_FWD || f == LINE_MOVE_BACK || f == LINE_CROSS_FWD || f == LINE_CROSS_BACK;
}

// The gaps layout with two gaps instead of four: the preset's 20 m and
// 0.67 m gaps, surfaces 6.2 m wide. A horizontal line of five is 3.6 m long
// (four spacings of ~0.745 m and a body); the preset's own surfaces are
// 3.46 m wide and hold a line of four (test below), and on the thesis's
// 8 m they would be 1.06 m wide and hold no more than one robot of such a
// line (measured: every docking attempt past the head met the gap and was
// given up).
SimConfig wide_gaps(double seconds, uint64_t seed)
{
    SimConfig c = noisy_config("gaps", 5, seconds, seed);
    c.scenario.gaps = 2;
    c.controller = "fixed:bridging_h";
    return c;
}

}  // namespace

// H8 on the gaps preset: the vertical line fits the 3.46 m-wide first
// surface (20 m long) and runs up and down it, reversing at the walls.
static void test_bridging_v_assembles_five_into_one_line_on_the_gaps_preset(void **)
{
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        SimConfig c = noisy_config("gaps", 5, 600.0, seed);
        c.controller = "fixed:bridging_v";
        Simulation s(c);
        // Measured (seeds 1–3): 27–60 s. The bound leaves room for one
        // docking attempt given up (60 s, docking.c) and a second.
        const double t = run_until_organism(s, 5, 180.0);
        std::printf("bridging_v seed %llu: one line of 5 at %.1f s\n", static_cast<unsigned long long>(seed), t);
        assert_true(t > 0.0);
        for (int i = 0; i < 5; ++i) assert_int_equal(s.robot(i).led(), HAL_LED_GREEN);  // rule 6
        // It moves as one: 100 s later still one line, which went somewhere.
        const Vec2 p0 = s.robot(0).pose().p;
        float farthest = 0.0f;
        int reversals = 0;
        while (s.time_s() < t + 200.0) {
            s.tick();
            assert_int_equal(s.falls(), 0);
            farthest = std::max(farthest, length(s.robot(0).pose().p - p0));
        }
        for (int i = 0; i < 5; ++i) reversals += static_cast<int>(bridging(s, i).reversals);
        assert_int_equal(largest_organism(s), 5);
        assert_true(farthest > 2.0f);   // 200 s at 0.25 m/s along a 20 m strip
        assert_true(reversals >= 2);    // conditions 10, 11 at both walls
        // On its surface all the while (the track does not drift into the gap).
        for (int i = 0; i < 5; ++i) assert_int_equal(s.layout().surface_index(s.robot(i).pose().p), 0);
    }
}

// H0 across gaps: assembled on the first surface, the line crosses to the
// next surfaces and back; members over a gap are held by the others.
static void test_bridging_h_line_crosses_gaps_and_none_falls(void **)
{
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        Simulation s(wide_gaps(600.0, seed));
        // Measured (seeds 1–3): 25–60 s.
        const double t = run_until_organism(s, 5, 180.0);
        std::printf("bridging_h seed %llu: one line of 5 at %.1f s\n", static_cast<unsigned long long>(seed), t);
        assert_true(t > 0.0);
        bool member_over_gap = false, all_across = false, locked_seen = false;
        double across_at = -1.0;
        while (s.ticks() < s.total_ticks()) {
            s.tick();
            assert_int_equal(s.falls(), 0);
            int on_second = 0;
            for (int i = 0; i < 5; ++i) {
                member_over_gap = member_over_gap || s.layout().over_gap(s.robot(i).pose().p);
                locked_seen = locked_seen || s.robot(i).mind().locked;
                on_second += s.layout().surface_index(s.robot(i).pose().p) == 1 ? 1 : 0;
            }
            if (on_second == 5 && !all_across) { all_across = true; across_at = s.time_s(); }
        }
        std::printf("bridging_h seed %llu: whole line on surface 2 at %.1f s\n", static_cast<unsigned long long>(seed), across_at);
        assert_true(member_over_gap);
        assert_true(all_across);         // every member crossed the first gap
        assert_true(locked_seen);        // condition 8 reached the telemetry
        assert_int_equal(largest_organism(s), 5);
    }
}

// H0 on the gaps preset itself (20 m, 4 gaps, 3.46 m surfaces): a line of
// five does not fit on one surface, so the robots form shorter lines —
// measured over seeds 1–3: longest 4, 4 and 2 (a line of 3 at 15 s and
// 18 s on seeds 1, 2) — and those lines cross every gap to the far surface
// (at 77, 78 and 90 s) and back. Asked: a line of at least two within
// 180 s, a robot on the fifth surface within 600 s, nobody falls.
static void test_bridging_h_on_the_gaps_preset_crosses_to_the_far_surface(void **)
{
    if (rests_on_the_span_rule()) {
        skip();
        return;
    }
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        SimConfig c = noisy_config("gaps", 5, 600.0, seed);
        c.controller = "fixed:bridging_h";
        Simulation s(c);
        size_t longest = 0;
        double line_s = -1.0, far_s = -1.0;
        while (s.ticks() < s.total_ticks()) {
            s.tick();
            assert_int_equal(s.falls(), 0);
            if (s.ticks() % 20 != 0) continue;  // every second
            for (int i = 0; i < 5; ++i) {
                longest = std::max(longest, s.organism_of(i).size());
                if (far_s < 0.0 && s.layout().surface_index(s.robot(i).pose().p) == 4) far_s = s.time_s();
            }
            if (line_s < 0.0 && longest >= 2) line_s = s.time_s();
        }
        std::printf("bridging_h on gaps, seed %llu: longest line %zu, a line at %.0f s, surface 5 at %.0f s\n",
                    static_cast<unsigned long long>(seed), longest, line_s, far_s);
        assert_true(line_s > 0.0 && line_s <= 180.0);
        assert_true(far_s > 0.0);
    }
}

// Switched away, every robot lets go and turns its LED off (bhv_exit); a
// member switched alone is let go by the robot behind it.
static void test_switched_away_they_all_disconnect(void **)
{
    Simulation s(wide_gaps(400.0, 1));
    assert_true(run_until_organism(s, 5, 180.0) > 0.0);
    // One member leaves: its partner behind lets go within a second (four
    // beacons) — the line splits, nobody is dragged along.
    int middle = -1;
    for (int i = 0; i < 5 && middle < 0; ++i) {
        if (s.robot(i).gripping() >= 0 && bridging(s, i).partner_id != 0) {
            const int held = s.robot(i).gripping();
            if (s.robot(held).gripping() >= 0) middle = held;  // holds and is held
        }
    }
    assert_true(middle >= 0);
    // Not while over a gap (a learning controller would not switch then).
    // Bounded: a line crosses a 0.67 m gap in seconds; 120 s means it is stuck.
    const double wait_until_s = s.time_s() + 120.0;
    while (s.robot(middle).mind().locked || [&] { for (int i = 0; i < 5; ++i) if (s.layout().over_gap(s.robot(i).pose().p)) return true; return false; }()) {
        assert_true(s.time_s() < wait_until_s);
        s.tick();
    }
    assert_true(s.select_heuristic(middle, BHV_EXPLORING));
    run_until(s, s.time_s() + 1.5);
    for (int i = 0; i < 5; ++i) assert_true(s.robot(i).gripping() != middle);
    assert_int_equal(s.robot(middle).gripping(), -1);
    assert_int_equal(s.robot(middle).led(), HAL_LED_OFF);
    // Everyone switched: all grippers open, all LEDs off, next tick.
    for (int i = 0; i < 5; ++i) s.select_heuristic(i, BHV_EXPLORING);
    s.tick();
    for (int i = 0; i < 5; ++i) {
        assert_int_equal(s.robot(i).gripping(), -1);
        assert_int_equal(s.robot(i).led(), HAL_LED_OFF);
    }
}

// §5.4.2's dynamic group: 3 of 5 bridge while 2 explore; the explorers are
// never joined; one switched to bridging later is absorbed into the line.
static void test_a_late_bridging_robot_is_absorbed(void **)
{
    SimConfig c = noisy_config("empty_small", 5, 600.0, 1);
    c.controller = "fixed:bridging_v";
    c.robot_controllers = {"", "", "", "fixed:exploring", "fixed:exploring"};
    Simulation s(c);
    const double t3 = run_until_organism(s, 3, 180.0);
    std::printf("dynamic: line of 3 at %.1f s\n", t3);
    assert_true(t3 > 0.0);
    // The three move off as one (condition 7 without the explorers).
    run_until(s, t3 + 5.0);
    assert_true(moving(s, 0) && moving(s, 1) && moving(s, 2));
    assert_int_equal(s.organism_of(3).size(), 1u);
    assert_int_equal(s.organism_of(4).size(), 1u);
    run_until(s, 120.0);
    // Robot 3 turns to bridging: the line stops for it and takes it in.
    assert_true(s.select_heuristic(3, BHV_BRIDGING_V));
    const double t4 = run_until_organism(s, 4, 400.0);
    std::printf("dynamic: absorbed the late robot %.1f s after it began bridging\n", t4 - 120.0);
    assert_true(t4 > 0.0);
    assert_int_equal(s.organism_of(3).size(), 4u);
    assert_int_equal(s.organism_of(4).size(), 1u);  // the explorer stays out
    run_until(s, t4 + 5.0);
    assert_true(moving(s, 3));                      // and the four move on
}

// A robot taken out mid-assembly stalls nobody: the others finish the line
// and move; a member taken out of a line splits it, and both parts go on.
static void test_removing_a_robot_mid_assembly_does_not_stall_the_others(void **)
{
    SimConfig c = noisy_config("empty_small", 5, 600.0, 2);
    c.controller = "fixed:bridging_v";
    Simulation s(c);
    assert_true(run_until_organism(s, 2, 180.0) > 0.0);
    int victim = -1;  // one still docking (or waiting for its turn)
    for (int i = 0; i < 5 && victim < 0; ++i) {
        if (s.organism_of(i).size() == 1) victim = i;
    }
    assert_true(victim >= 0);
    s.remove_robot(victim);
    const double t_removed = s.time_s();
    double started = -1.0;
    while (s.time_s() < t_removed + 180.0 && started < 0.0) {
        s.tick();
        for (int i = 0; i < 5; ++i) {
            if (i != victim && s.robot(i).alive() && moving(s, i)) started = s.time_s();
        }
    }
    std::printf("removal: the rest moved %.1f s after the removal, line of %d\n", started - t_removed, largest_organism(s));
    assert_true(started > 0.0);
    assert_int_equal(largest_organism(s), 4);
    assert_int_equal(s.falls(), 0);

    // Now a member of the moving line: its partner behind finds its gripper
    // open and heads what is behind; nobody waits for good — within 180 s
    // every robot left is moving again (a line, or searching).
    int member = -1;
    for (int i = 0; i < 5 && member < 0; ++i) {
        if (s.robot(i).alive() && s.robot(i).gripping() >= 0 && s.robot(s.robot(i).gripping()).gripping() >= 0) member = s.robot(i).gripping();
    }
    assert_true(member >= 0);
    s.remove_robot(member);
    const double t2 = s.time_s();
    std::vector<Vec2> at(5);
    for (int i = 0; i < 5; ++i) at[static_cast<size_t>(i)] = s.robot(i).pose().p;
    std::vector<float> farthest(5, 0.0f);
    while (s.time_s() < t2 + 180.0) {
        s.tick();
        for (int i = 0; i < 5; ++i) {
            const size_t k = static_cast<size_t>(i);
            if (s.robot(i).alive()) farthest[k] = std::max(farthest[k], length(s.robot(i).pose().p - at[k]));
        }
        if (std::getenv("SIL_TRACE") && s.ticks() % 100 == 0) {
            std::printf("%6.1f", s.time_s());
            for (int i = 0; i < 5; ++i) std::printf(" | %d: fsm %d ph %d grip %d (%.2f, %.2f)", i, bridging(s, i).fsm, bridging(s, i).dock.phase, s.robot(i).gripping(), s.robot(i).pose().p.x, s.robot(i).pose().p.y);
            std::printf("\n");
        }
    }
    std::printf("removal of member %d: the others moved at most", member);
    for (int i = 0; i < 5; ++i) if (s.robot(i).alive()) std::printf(" %.2f", farthest[static_cast<size_t>(i)]);
    std::printf(" m in 180 s\n");
    for (int i = 0; i < 5; ++i) {
        if (s.robot(i).alive()) assert_true(farthest[static_cast<size_t>(i)] > 0.3f);
    }
    assert_int_equal(s.falls(), 0);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bridging_v_assembles_five_into_one_line_on_the_gaps_preset),
        cmocka_unit_test(test_bridging_h_line_crosses_gaps_and_none_falls),
        cmocka_unit_test(test_bridging_h_on_the_gaps_preset_crosses_to_the_far_surface),
        cmocka_unit_test(test_switched_away_they_all_disconnect),
        cmocka_unit_test(test_a_late_bridging_robot_is_absorbed),
        cmocka_unit_test(test_removing_a_robot_mid_assembly_does_not_stall_the_others),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
