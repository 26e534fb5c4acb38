// Benchmark: real-time factor and robot-steps per second of the simulator
// on one core, for N robots running fixed:exploring on an obstacles
// scenario scaled to keep the density of the 5-robot preset (20 m × 20 m,
// 50 pillars per 5 robots). Default fidelity: physics 60 Hz, control 20 Hz,
// all 12 IR rays, dirt sensing and cleaning, sensor noise on. Each case on
// each physics backend asked for (default: box2d and ode, in the same run).
// Prints figures; never pass/fail.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/simulation.hpp"

using namespace swarmhh::sim;

namespace {

struct Result {
    std::string backend;
    int robots;
    double sim_s, setup_s, wall_s;
};

Result measure(const std::string &backend, int n, double sim_s)
{
    SimConfig c;
    c.physics = backend;
    c.scenario = scenario_preset("obstacles");
    const float scale = std::sqrt(static_cast<float>(n) / 5.0f);
    c.scenario.width_m = c.scenario.height_m = 20.0f * scale;
    c.scenario.obstacles = 50 * n / 5;
    c.robots = n;
    c.seconds = sim_s;
    c.seed = 1;
    const auto t0 = std::chrono::steady_clock::now();
    Simulation s(c);
    const auto t1 = std::chrono::steady_clock::now();
    while (s.ticks() < s.total_ticks()) s.tick();
    const auto t2 = std::chrono::steady_clock::now();
    return {backend, n, s.time_s(), std::chrono::duration<double>(t1 - t0).count(),
            std::chrono::duration<double>(t2 - t1).count()};
}

}  // namespace

int main(int argc, char **argv)
{
    // Usage: swarmhh-bench-rtf [--physics box2d|ode|both] [N:seconds ...];
    // default both backends, 5:2000 50:400 500:60 1000:30.
    std::vector<std::pair<int, double>> cases = {{5, 2000.0}, {50, 400.0}, {500, 60.0}, {1000, 30.0}};
    std::vector<std::string> backends = {"box2d", "ode"};
    int first = 1;
    if (argc > 2 && std::string(argv[1]) == "--physics") {
        const std::string b = argv[2];
        if (b == "both") backends = {"box2d", "ode"};
        else if (is_physics_backend(b)) backends = {b};
        else {
            std::fprintf(stderr, "swarmhh-bench-rtf: unknown physics backend '%s' (have: box2d, ode, both)\n", argv[2]);
            return 2;
        }
        first = 3;
    }
    if (argc > first) {
        cases.clear();
        for (int i = first; i < argc; ++i) {
            const std::string a = argv[i];
            const auto colon = a.find(':');
            if (colon == std::string::npos) {
                std::fprintf(stderr, "swarmhh-bench-rtf: argument '%s' is not N:seconds\n", argv[i]);
                return 2;
            }
            cases.emplace_back(std::atoi(a.substr(0, colon).c_str()), std::atof(a.substr(colon + 1).c_str()));
        }
    }
    std::printf("# swarmhh simulator, one core, fixed:exploring, obstacles preset scaled to keep density\n");
    std::printf("# physics 60 Hz (3 substeps of 1/60 s), control 20 Hz, 12 IR rays, dirt sensing, noise on\n");
    std::printf("%8s %8s %10s %10s %10s %14s %16s\n", "physics", "robots", "sim [s]", "setup [s]", "wall [s]",
                "real-time x", "robot-steps/s");
    for (const auto &[n, secs] : cases) {
        for (const std::string &b : backends) {
            const Result r = measure(b, n, secs);
            const double rtf = r.sim_s / r.wall_s;
            const double steps = static_cast<double>(n) * r.sim_s * 20.0 / r.wall_s;
            std::printf("%8s %8d %10.0f %10.2f %10.2f %14.1f %16.0f\n", r.backend.c_str(), n, r.sim_s, r.setup_s,
                        r.wall_s, rtf, steps);
            std::fflush(stdout);
        }
    }
    std::printf("# targets: >= 2000x for 5 robots, >= 10x for 1000 robots;\n");
    std::printf("# for scale, ARGoS ran 1000 foot-bots at 3.9x real time on one core.\n");
    return 0;
}
