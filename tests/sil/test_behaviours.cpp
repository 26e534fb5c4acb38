// SIL: the heuristics of §4.3 — H4 Circling, H5/H6 Raster Scan, H7
// Neighbourhood Search, and (in the every-preset watchdog) H0/H8 Bridging —
// through the real firmware on the simulator, with
// sensor noise on: the patterns they draw, what they clean, and that on
// every preset they keep moving and never fall.
#include <cstdio>

#include "sil_support.hpp"

using namespace sil;

namespace {

constexpr double kTickS = 0.05;   // 20 Hz control (SimConfig default)

SimConfig noisy_config(const std::string &preset, int robots, double seconds, uint64_t seed = 1)
{
    SimConfig c = quiet_config(preset, robots, seconds, seed);
    c.noise = SensorNoise{};  // the simulator's default noise: the real case
    return c;
}

const robot_t &fw(const Simulation &s, int i) { return *s.robot(i).firmware(); }

}  // namespace

// ---- H4 Circling -----------------------------------------------------------

// One robot in a 30 m × 30 m room, far from every wall, so Alg. 4 never acts
// and the commanded twist is the heuristic's own.
static void test_circling_spiral_widens_then_gives_way_to_a_straight_run(void **)
{
    SimConfig c = noisy_config("empty_small", 1, 80.0);
    c.controller = "fixed:circling";
    c.scenario.width_m = c.scenario.height_m = 30.0f;
    c.start_poses = {{{15.0f, 15.0f}, 0.0f}};
    Simulation s(c);

    // Radius of curvature v/ω of the command at time t.
    auto cmd_radius = [&](double t) {
        run_until(s, t);
        const body_twist_t cmd = fw(s, 0).last_cmd;
        return static_cast<double>(cmd.v_mps / cmd.omega_radps);
    };
    const double r1 = cmd_radius(1.0);
    const double r10 = cmd_radius(10.0);
    const double r19 = cmd_radius(19.0);
    const Pose before = s.robot(0).pose();
    const double r20 = cmd_radius(20.0);
    const Pose after = s.robot(0).pose();
    const double r25 = cmd_radius(25.0);

    // Alg. 7 with the defaults: r(t) = (0.2 + 0.01 t) / (0.66 − 0.022 t).
    assert_true(r1 > 0.28 && r1 < 0.38);    // 0.33 m
    assert_true(r10 > 0.6 && r10 < 0.76);   // 0.68 m
    assert_true(r20 > 1.6 && r20 < 2.1);    // 1.82 m
    assert_true(r1 < r10 && r10 < r19 && r19 < r20 && r20 < r25);  // it only widens
    assert_true(r25 > 3.5);                 // 4.1 m: nearly straight
    // The body follows the command: the path's radius over 19–20 s (chord
    // over turn; for a 0.2 rad arc the chord is its length to 0.2 %) is the
    // commanded one, 1.61–1.82 m, within 10 %.
    const double turned = std::fabs(wrap_angle(after.heading_rad - before.heading_rad));
    const double r_path = static_cast<double>(length(after.p - before.p)) / turned;
    assert_true(std::fabs(r_path - 1.71) / 1.71 < 0.10);

    // ω reaches 0 at 30 s; a turn on the spot (v = 0) to a random heading;
    // then a straight run, ω = 0 exactly, for 10 s; then the next spiral.
    double straight_from = -1.0, straight_to = -1.0, next_spiral = -1.0;
    Pose run_start{}, run_end{};
    bool turned_on_spot = false;
    while (s.time_s() < 80.0 - 1e-9) {
        s.tick();
        const body_twist_t cmd = fw(s, 0).last_cmd;
        const double t = s.time_s();
        if (t > 30.0 && straight_from < 0.0 && cmd.v_mps == 0.0f && cmd.omega_radps != 0.0f) {
            turned_on_spot = true;
        }
        const bool straight = cmd.omega_radps == 0.0f && std::fabs(cmd.v_mps - 0.5f) < 1e-6f;
        if (t > 30.0 && straight && straight_from < 0.0) {
            straight_from = t;
            run_start = s.robot(0).pose();
        }
        if (straight_from > 0.0 && straight_to < 0.0 && !straight) {
            straight_to = t;
            run_end = s.robot(0).pose();
        }
        if (straight_to > 0.0 && next_spiral < 0.0 && cmd.omega_radps > 0.6f && cmd.v_mps < 0.25f) {
            next_spiral = t;
        }
    }
    assert_true(turned_on_spot);
    assert_true(straight_from > 30.0 && straight_from < 36.0);  // a π turn at Ω_max is 4.8 s
    assert_float_equal(straight_to - straight_from, 10.0, 2 * kTickS);
    const double run_m = length(run_end.p - run_start.p);
    assert_true(std::fabs(run_m - 5.0) < 0.3);  // 10 s at V_max, in a line
    assert_true(std::fabs(wrap_angle(run_end.heading_rad - run_start.heading_rad)) < 0.05);
    assert_true(next_spiral > 0.0 && next_spiral - straight_to < 2 * kTickS);
    assert_int_equal(fw(s, 0).bhv.u.circling.spirals, 2);
}

// ---- H5 / H6 Raster Scan ---------------------------------------------------

namespace {

// What one robot's sweep of the empty room looks like: the lanes of its
// first minutes, and how much of the surface its cleaning head has passed
// over by the end.
struct Sweep {
    double along_axis = 0.0;     // share of the lane minutes' travel within 15° of the lane axis
    int long_runs = 0;           // straight runs ≥ 2 m along the lane axis in those minutes
    int alternations = 0;        // of consecutive long runs, those in opposite directions
    int adjacent_lanes = 0;      // of those, the ones one cell (0.5 ± 0.15 m) apart
    double swept = 0.0;          // share of the dirt cells passed at least once, at the end
};

// The share of the surface's dirt cells the cleaning head has passed over
// (uniform dirt starts at 1.0; every pass takes some off).
double swept_share(const Simulation &s)
{
    const DirtField &d = s.dirt();
    long cells = 0, swept = 0;
    for (int y = 0; y < d.ny(); ++y) {
        for (int x = 0; x < d.nx(); ++x) {
            cells++;
            if (d.density(x, y) < 0.999f) swept++;
        }
    }
    return static_cast<double>(swept) / static_cast<double>(cells);
}

Sweep sweep(const std::string &heuristic, double lane_s, double total_s)
{
    SimConfig c = noisy_config("empty_small", 1, total_s);
    c.controller = "fixed:" + heuristic;
    c.start_poses = {{{4.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    const bool vertical = heuristic == "raster_v";
    struct Run {
        float start_along, end_along, across;
    };
    std::vector<Run> runs;
    Run cur{};
    bool in_run = false;
    double travel = 0.0, travel_axis = 0.0;
    Pose prev = s.robot(0).pose();
    while (s.time_s() < lane_s - 1e-9) {
        s.tick();
        if (s.ticks() % 10 != 0) continue;  // the path every 0.5 s
        const Pose p = s.robot(0).pose();
        const float dx = p.p.x - prev.p.x, dy = p.p.y - prev.p.y;
        const float step = std::hypot(dx, dy);
        const float d_along = vertical ? dy : dx, d_across = vertical ? dx : dy;
        const bool on_axis = step > 0.05f && std::fabs(d_across) < std::tan(0.26f) * std::fabs(d_along);
        travel += step;
        if (on_axis) travel_axis += step;
        const float along = vertical ? p.p.y : p.p.x, across = vertical ? p.p.x : p.p.y;
        const bool same_way = in_run && (d_along > 0.0f) == (cur.end_along > cur.start_along);
        if (on_axis && (!in_run || same_way)) {
            if (!in_run) cur = {vertical ? prev.p.y : prev.p.x, along, across};
            cur.end_along = along;
            in_run = true;
        } else if (in_run) {
            if (std::fabs(cur.end_along - cur.start_along) >= 2.0f) runs.push_back(cur);
            in_run = false;
        }
        prev = p;
    }
    if (in_run && std::fabs(cur.end_along - cur.start_along) >= 2.0f) runs.push_back(cur);
    run_until(s, total_s);
    Sweep out;
    out.along_axis = travel_axis / travel;
    out.long_runs = static_cast<int>(runs.size());
    for (size_t k = 1; k < runs.size(); ++k) {
        const bool up0 = runs[k - 1].end_along > runs[k - 1].start_along;
        const bool up1 = runs[k].end_along > runs[k].start_along;
        if (up0 != up1) {
            out.alternations++;
            if (std::fabs(std::fabs(runs[k].across - runs[k - 1].across) - 0.5f) < 0.15f) out.adjacent_lanes++;
        }
    }
    out.swept = swept_share(s);
    std::printf("# %s: in %.0f s %.0f %% of the travel along the lanes, %d long runs, %d alternating, "
                "%d of them in the next lane; swept %.0f %% of the surface in %.0f s\n",
                heuristic.c_str(), lane_s, 100.0 * out.along_axis, out.long_runs, out.alternations,
                out.adjacent_lanes, 100.0 * out.swept, total_s);
    return out;
}

void check_sweep(const Sweep &w)
{
    // In its first 4 min the robot's path is a boustrophedon of the 8 m
    // room in 0.5 m lanes of ~7 m, each ending in two quarter turns:
    // measured over seeds 1–8 of either scan, 7–8 long runs of which 6
    // alternate, all 6 in the next lane.
    assert_true(w.along_axis > 0.75);                            // axis-aligned
    assert_true(w.long_runs >= 6);                               // long lanes ...
    assert_true(w.alternations >= (w.long_runs - 1) * 8 / 10);   // ... up, down, up ...
    assert_true(w.adjacent_lanes >= w.alternations * 8 / 10);    // ... side by side
    // In 15 min the head has passed over 87–93 % of the surface (seeds
    // 1–8 of either scan; the rest is mostly along the walls and in the
    // corners, where a round robot's head does not reach); Exploring, for
    // comparison, stays at 54 % from the 5th minute on (seed 1).
    assert_true(w.swept > 0.80);
}

}  // namespace

static void test_raster_v_sweeps_an_empty_room_in_alternating_north_south_lanes(void **)
{
    check_sweep(sweep("raster_v", 240.0, 900.0));
}

static void test_raster_h_sweeps_an_empty_room_in_alternating_east_west_lanes(void **)
{
    check_sweep(sweep("raster_h", 240.0, 900.0));
}

// ---- H7 Neighbourhood Search -----------------------------------------------

static void test_neighbourhood_search_cleans_more_than_exploring_on_patchy_dirt(void **)
{
    // 5 robots, 10 min, patchy dirt (12 discs of 0.8 m on clean surface),
    // three seeds. Measured: Neighbourhood Search 18.7, 18.9, 20.4 m²;
    // Exploring 14.7, 16.9, 14.9 m² (+24 % on the mean; seeds 1–6 give
    // +24 % too, and Neighbourhood Search wins on every one).
    double ns_sum = 0.0, ex_sum = 0.0;
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        double got[2];
        const char *names[2] = {"fixed:neighbourhood", "fixed:exploring"};
        for (int k = 0; k < 2; ++k) {
            SimConfig c = noisy_config("empty_small", 5, 600.0, seed);
            c.scenario.dirt = DirtPattern::kPatchy;
            c.controller = names[k];
            Simulation s(c);
            while (s.ticks() < s.total_ticks()) s.tick();
            got[k] = s.team_cleaned_m2();
        }
        std::printf("# patchy seed %d: neighbourhood %.2f m², exploring %.2f m²\n", static_cast<int>(seed), got[0], got[1]);
        assert_true(got[0] > got[1]);
        ns_sum += got[0];
        ex_sum += got[1];
    }
    assert_true(ns_sum > 1.1 * ex_sum);
}

// ---- Every heuristic on every preset -----------------------------------------

static void test_every_heuristic_on_every_preset_keeps_moving_and_never_falls(void **)
{
    // Exploring and Flocking joined the list when the stall watch and edge
    // escape (heuristic.c) were extended to them. Before that, over seeds
    // 1–6 (60 runs), Exploring failed 4 of 6 on gaps by falls (seeds 1, 2,
    // 3, 6: 6 falls, robots at the strip's edge pushed in by a neighbour
    // creeping into them) and 5 of 6 by stalls (seeds 1, 3, 4, 5, 6: knots
    // of 4–5 robots standing at the strip's top end for 6 to 24 minutes),
    // and passed everywhere else; Flocking failed 26 of 30: stalls on every
    // preset (empty seeds 1–3, obstacles 1–6, gaps 1–2, gaps_obstacles 1–6,
    // dynamic_obstacles 1–3 and 5–6: the flock standing pressed against a
    // wall or between pillars) and falls on gaps (seeds 2–6, 7 falls) and
    // gaps_obstacles (seed 2, 1). After it: none over seeds 1–6; over seeds
    // 7–12, Flocking none, Exploring 1 fall on gaps in each of seeds 9 and
    // 11 (a robot boxed in at the strip's top end by two neighbours, the
    // wall and the gap, pushed over the edge while it turned on the spot).
    // Those runs were on the gaps preset's earlier 8 m layout (1.06 m
    // surfaces); it is 20 m now (docs/simulator.md).
    const char *heuristics[] = {"exploring", "flocking", "circling", "raster_h", "raster_v", "neighbourhood",
                                "bridging_h", "bridging_v", "sweeping"};
    const char *presets[] = {"empty", "obstacles", "gaps", "gaps_obstacles", "dynamic_obstacles"};
    constexpr double kRun_s = 1800.0;
    constexpr float kProgress_m = 0.3f;
    // Seed 2. Over seeds 1–6 (120 runs of 30 min) three runs failed this
    // test before pillars kept a robot-wide passage from the walls too:
    // Neighbourhood Search on obstacles, seed 1 (a robot turning for
    // minutes beside a pillar-wall slot narrower than a robot, where Box2D
    // held robots for good); Neighbourhood Search on gaps, seed 5
    // (a robot pushed over the edge by a neighbour while it turned at the
    // edge, 1 fall); Raster Scan (vertical) on dynamic obstacles, seed 6
    // (0.30 m in one window, on the limit).
    // The line heuristics (H0, H8 Bridging, H1 Sweeping) over seeds 1, 3, 5
    // on gaps, gaps_obstacles and obstacles (27 runs of 30 min): no falls.
    // On the gaps preset a horizontal line never fits a 1.06 m surface:
    // every H0 docking attempt past the head meets the gap and is given up
    // (test_bridging.cpp), and the robots roam at half speed between
    // attempts. Line robots stand while docking (20 s without getting
    // nearer, 60 s in all), as heads (90 s in all) and as members of a line
    // waiting for the rest; each bound is under the 2 min window below.
    constexpr uint64_t kSeed = 2;
    for (const char *h : heuristics) {
        for (const char *preset : presets) {
            SimConfig c = noisy_config(preset, 5, kRun_s, kSeed);
            c.controller = std::string("fixed:") + h;
            Simulation s(c);
            // Five robots on the gaps layout's first surface, 1.06 m wide
            // (§3.3: 8 m, 4 gaps of 0.67 m), share a corridor one robot
            // wide: two cannot pass, and at its ends they pin each other
            // against the walls for minutes (longest measured over seeds
            // 1–8: 335 s; Exploring, before its stall watch, 1712 s and 9 falls).
            // There the window is 6 min; everywhere else 2 min.
            const bool corridor = std::string(preset) == "gaps";
            const uint64_t window = static_cast<uint64_t>((corridor ? 360.0 : 120.0) / kTickS);
            const int n = s.robot_count();
            std::vector<Vec2> anchor(static_cast<size_t>(n));
            std::vector<float> farthest(static_cast<size_t>(n), 0.0f);
            for (int i = 0; i < n; ++i) anchor[static_cast<size_t>(i)] = s.robot(i).pose().p;
            while (s.ticks() < s.total_ticks()) {
                s.tick();
                for (int i = 0; i < n; ++i) {
                    const size_t k = static_cast<size_t>(i);
                    farthest[k] = std::max(farthest[k], length(s.robot(i).pose().p - anchor[k]));
                }
                if (s.ticks() % window != 0) continue;
                for (int i = 0; i < n; ++i) {
                    const size_t k = static_cast<size_t>(i);
                    if (farthest[k] <= kProgress_m && s.robot(i).alive()) {  // a fall is counted below
                        const Vec2 p = s.robot(i).pose().p;
                        std::printf("FAIL %s on %s: robot %d moved %.2f m in the window ending %.0f s, at (%.2f, %.2f)\n",
                                    h, preset, i, farthest[k], s.time_s(), p.x, p.y);
                        fail();
                    }
                    anchor[k] = s.robot(i).pose().p;
                    farthest[k] = 0.0f;
                }
            }
            if (s.falls() != 0) std::printf("FAIL %s on %s: %d falls\n", h, preset, s.falls());
            assert_int_equal(s.falls(), 0);
        }
    }
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_circling_spiral_widens_then_gives_way_to_a_straight_run),
        cmocka_unit_test(test_raster_v_sweeps_an_empty_room_in_alternating_north_south_lanes),
        cmocka_unit_test(test_raster_h_sweeps_an_empty_room_in_alternating_east_west_lanes),
        cmocka_unit_test(test_neighbourhood_search_cleans_more_than_exploring_on_patchy_dirt),
        cmocka_unit_test(test_every_heuristic_on_every_preset_keeps_moving_and_never_falls),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
