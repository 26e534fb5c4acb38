// Benchmark: the simulator's real-time factor with authenticated radio
// (--radio-key: every frame a v2 frame with a SipHash-2-4 tag, every
// receiver checking it and its replay window) against the same run without,
// in the same process, alternating off/on `repeats` times and reporting the
// best of each, as a ratio. The MAB with voting (the most radio per robot:
// beacons plus the group decision's messages), the obstacles preset, sensor
// noise on, one core. With a key the runs' frames differ by 8 bytes each,
// which the radio's bandwidth model charges, so the two runs may differ in
// what the robots hear; the frame counts are printed beside the times.
// Prints figures; never pass/fail.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "sim/simulation.hpp"

using namespace swarmhh::sim;

namespace {

struct Result {
    double sim_s = 0.0, wall_s = 0.0;
    uint64_t sent = 0, delivered = 0;
};

Result measure(bool auth, int robots, double seconds, uint64_t seed)
{
    SimConfig c;
    c.scenario = scenario_preset("obstacles");
    if (auth) c.scenario.radio_key = "000102030405060708090a0b0c0d0e0f";
    c.robots = robots;
    c.seconds = seconds;
    c.seed = seed;
    c.controller = "mab";
    Simulation s(c);
    const auto t0 = std::chrono::steady_clock::now();
    while (s.ticks() < s.total_ticks()) s.tick();
    const auto t1 = std::chrono::steady_clock::now();
    return Result{s.time_s(), std::chrono::duration<double>(t1 - t0).count(), s.radio().stats().sent,
                  s.radio().stats().delivered};
}

}  // namespace

int main(int argc, char **argv)
{
    // Usage: swarmhh-bench-rtf-auth [robots [seconds [repeats]]]; default 10 robots, 600 s, 3 repeats.
    const int robots = argc > 1 ? std::atoi(argv[1]) : 10;
    const double seconds = argc > 2 ? std::atof(argv[2]) : 600.0;
    const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
    if (robots < 1 || !(seconds > 0.0) || repeats < 1) {
        std::fprintf(stderr, "swarmhh-bench-rtf-auth: robots, seconds and repeats must be positive\n");
        return 2;
    }
    std::printf("# swarmhh simulator, one core, %d robots, mab (voting), obstacles, %.0f s, seed 1, best of %d\n",
                robots, seconds, repeats);
    std::printf("%-6s %10s %10s %14s %12s %14s\n", "auth", "sim [s]", "wall [s]", "real-time x", "frames sent",
                "delivered");
    Result best[2];
    for (int k = 0; k < repeats; ++k) {
        for (int auth = 0; auth < 2; ++auth) {
            const Result r = measure(auth != 0, robots, seconds, 1);
            if (k == 0 || r.wall_s < best[auth].wall_s) best[auth] = r;
        }
    }
    for (int auth = 0; auth < 2; ++auth) {
        const Result &r = best[auth];
        std::printf("%-6s %10.0f %10.2f %14.1f %12llu %14llu\n", auth ? "on" : "off", r.sim_s, r.wall_s,
                    r.sim_s / r.wall_s, static_cast<unsigned long long>(r.sent),
                    static_cast<unsigned long long>(r.delivered));
    }
    const double ratio = (best[1].sim_s / best[1].wall_s) / (best[0].sim_s / best[0].wall_s);
    std::printf("# real-time factor with the MAC / without: %.3f\n", ratio);
    return 0;
}
