// Benchmark: the simulator's real-time factor for 5 robots running the DQN
// controller over heuristics (chapter 6) with each robot's in-process DDQN
// trainer on (sim/dqn_host.hpp: one gradient step per transition, a blob
// every 100 steps, quantised over all 8192 states) against the same run
// with training off (the robots then never get a model and choose at
// random), in the same process, as a ratio. The gaps preset at 40 m × 40 m
// (the SIL test's, tests/sil/test_dqn.cpp), sensor noise on, one core.
// Prints figures; never pass/fail.
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "sim/dqn_host.hpp"
#include "sim/simulation.hpp"

using namespace swarmhh::sim;

namespace {

struct Result {
    double sim_s, wall_s;
    uint64_t steps, blobs, transitions;
};

Result measure(bool train, double seconds, uint64_t seed)
{
    SimConfig c;
    c.scenario = scenario_preset("gaps");
    c.scenario.width_m = c.scenario.height_m = 40.0f;
    c.robots = 5;
    c.seconds = seconds;
    c.seed = seed;
    c.controller = "dqn";
    c.dqn.enabled = train;
    Simulation s(c);
    const auto t0 = std::chrono::steady_clock::now();
    while (s.ticks() < s.total_ticks()) s.tick();
    const auto t1 = std::chrono::steady_clock::now();
    Result r{s.time_s(), std::chrono::duration<double>(t1 - t0).count(), 0, 0, 0};
    for (int i = 0; i < s.robot_count(); ++i) {
        if (const DqnHost *h = s.robot(i).trainer()) {
            r.steps += h->counters().steps;
            r.blobs += h->counters().blobs;
            r.transitions += h->counters().transitions;
        }
    }
    return r;
}

}  // namespace

int main(int argc, char **argv)
{
    // Usage: swarmhh-bench-rtf-dqn [seconds [seed]]; default 3000 s, seed 1.
    const double seconds = argc > 1 ? std::atof(argv[1]) : 3000.0;
    const uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
    if (!(seconds > 0.0)) {
        std::fprintf(stderr, "swarmhh-bench-rtf-dqn: seconds must be > 0\n");
        return 2;
    }
    std::printf("# swarmhh simulator, one core, 5 robots, dqn, gaps 40 m x 40 m, %.0f s, seed %llu\n", seconds,
                static_cast<unsigned long long>(seed));
    std::printf("# training on: one DDQN gradient step per transition (batch 32, 13-64-64-64-64-8), a blob every 100 steps\n");
    std::printf("%-14s %10s %10s %14s %12s %8s\n", "training", "sim [s]", "wall [s]", "real-time x", "grad steps", "blobs");
    const Result off = measure(false, seconds, seed);
    std::printf("%-14s %10.0f %10.2f %14.1f %12llu %8llu\n", "off", off.sim_s, off.wall_s, off.sim_s / off.wall_s,
                static_cast<unsigned long long>(off.steps), static_cast<unsigned long long>(off.blobs));
    std::fflush(stdout);
    const Result on = measure(true, seconds, seed);
    std::printf("%-14s %10.0f %10.2f %14.1f %12llu %8llu\n", "on", on.sim_s, on.wall_s, on.sim_s / on.wall_s,
                static_cast<unsigned long long>(on.steps), static_cast<unsigned long long>(on.blobs));
    std::printf("# real-time factor with training / without: %.2f (training costs %.2f ms of wall time per gradient step)\n",
                (on.sim_s / on.wall_s) / (off.sim_s / off.wall_s),
                on.steps > 0 ? 1e3 * (on.wall_s - off.wall_s) / static_cast<double>(on.steps) : 0.0);
    std::printf("# the two runs differ in what the robots do (a trained swarm acts on its networks), so the ratio\n");
    std::printf("# includes the simulation's own cost of the different behaviour, not the trainer's alone\n");
    return 0;
}
