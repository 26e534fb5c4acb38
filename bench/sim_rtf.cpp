// Benchmark: real-time factor and robot-steps per second of the simulator
// on one core, for N robots running fixed:exploring on an obstacles
// scenario scaled to keep the density of the 5-robot preset (20 m × 20 m,
// 50 pillars per 5 robots). Default fidelity: physics 60 Hz, control 20 Hz,
// all 12 IR rays, dirt sensing and cleaning, sensor noise on. Each case on
// each physics backend asked for (default: box2d and ode, in the same run).
// For each case it also prints where the time went, stage by stage (the
// simulation's opt-in stage timers, sim/stage_timer.hpp, on one tick in
// --stages-every), and the resident memory split into the dirt field and
// everything else. Prints figures; never pass/fail.
#include <malloc.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#if defined(__x86_64__)
#include <x86intrin.h>
#endif

#include "physics/box2d_world.hpp"
#include "sim/simulation.hpp"

using namespace swarmhh::sim;

namespace {

constexpr size_t kStages = static_cast<size_t>(SimStage::kCount);

// The stage timers' clock: the time-stamp counter where there is one (a
// few ns a read; the shares need no unit), else the steady clock [ns].
uint64_t stage_clock()
{
#if defined(__x86_64__)
    return __rdtsc();
#else
    return static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

double cpu_seconds()
{
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The process's resident set [bytes] (Linux: VmRSS), 0 where unknown.
size_t resident_bytes()
{
    std::ifstream f("/proc/self/status");
    std::string key;
    while (f >> key) {
        if (key == "VmRSS:") {
            size_t kb = 0;
            f >> kb;
            return kb * 1024;
        }
        std::getline(f, key);
    }
    return 0;
}

struct Result {
    std::string backend;
    int robots;
    double sim_s, setup_s, wall_s, cpu_s;
    double share[kStages];  // of the timed ticks' time; all 0 when not timed
    size_t rss_bytes, dirt_bytes;
};

Result measure(const std::string &backend, int n, double sim_s, uint32_t stages_every)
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
    malloc_trim(0);  // the previous case's freed memory out of this one's resident set
    const auto t0 = std::chrono::steady_clock::now();
    Simulation s(c);
    if (stages_every > 0) s.set_stage_clock(stage_clock, stages_every);
    const auto t1 = std::chrono::steady_clock::now();
    const double cpu0 = cpu_seconds();
    while (s.ticks() < s.total_ticks()) s.tick();
    const double cpu1 = cpu_seconds();
    const auto t2 = std::chrono::steady_clock::now();
    Result r{backend, n, s.time_s(), std::chrono::duration<double>(t1 - t0).count(),
             std::chrono::duration<double>(t2 - t1).count(), cpu1 - cpu0, {}, resident_bytes(), s.dirt().memory_bytes()};
    uint64_t total = 0;
    for (uint64_t v : s.stage_timer().spent()) total += v;
    for (size_t k = 0; k < kStages; ++k)
        r.share[k] = total > 0 ? static_cast<double>(s.stage_timer().spent()[k]) / static_cast<double>(total) : 0.0;
    return r;
}

int usage()
{
    std::fprintf(stderr,
                 "usage: swarmhh-bench-rtf [--physics box2d|ode|both] [--stages-every K] [--box2d-timers on|off] [N:seconds ...]\n"
                 "  --stages-every K   time one tick in K stage by stage (default 8; 0: off)\n"
                 "  --box2d-timers on  let Box2D read its clock for b2Profile as it does unpatched (the old path)\n");
    return 2;
}

}  // namespace

int main(int argc, char **argv)
{
    // Default: both backends, 5:2000 50:400 500:60 1000:30.
    std::vector<std::pair<int, double>> cases = {{5, 2000.0}, {50, 400.0}, {500, 60.0}, {1000, 30.0}};
    std::vector<std::string> backends = {"box2d", "ode"};
    uint32_t stages_every = 8;
    bool box2d_timers = false;
    int i = 1;
    for (; i + 1 < argc; i += 2) {
        const std::string opt = argv[i], val = argv[i + 1];
        if (opt == "--physics") {
            if (val == "both") backends = {"box2d", "ode"};
            else if (is_physics_backend(val)) backends = {val};
            else {
                std::fprintf(stderr, "swarmhh-bench-rtf: unknown physics backend '%s' (have: box2d, ode, both)\n", val.c_str());
                return 2;
            }
        } else if (opt == "--stages-every") {
            char *end = nullptr;
            const long k = std::strtol(val.c_str(), &end, 10);
            if (end == val.c_str() || *end != '\0' || k < 0 || k > 1000000) return usage();
            stages_every = static_cast<uint32_t>(k);
        } else if (opt == "--box2d-timers") {
            if (val != "on" && val != "off") return usage();
            box2d_timers = val == "on";
        } else {
            break;
        }
    }
    if (i < argc) {
        cases.clear();
        for (; i < argc; ++i) {
            const std::string a = argv[i];
            const auto colon = a.find(':');
            if (a.rfind("--", 0) == 0) return usage();
            if (colon == std::string::npos) {
                std::fprintf(stderr, "swarmhh-bench-rtf: argument '%s' is not N:seconds\n", argv[i]);
                return 2;
            }
            cases.emplace_back(std::atoi(a.substr(0, colon).c_str()), std::atof(a.substr(colon + 1).c_str()));
        }
    }
    if (box2d_timers && !box2d_set_profiling_timers(true)) {
        std::fprintf(stderr, "swarmhh-bench-rtf: --box2d-timers on: Box2D's own b2Timer cannot be reached in this build\n");
        return 2;
    }
    std::printf("# swarmhh simulator, one core, fixed:exploring, obstacles preset scaled to keep density\n");
    std::printf("# physics 60 Hz (3 substeps of 1/60 s), control 20 Hz, 12 IR rays, dirt sensing, noise on\n");
    std::printf("# Box2D step timers: %s\n", box2d_timers              ? "Box2D's own (gettimeofday for b2Profile)"
                                             : box2d_timers_silenced() ? "no clock (b2Timer interposed)"
                                                                       : "Box2D's own (not interposed in this build)");
    std::printf("# cpu: this process's CPU time over the loop; x cpu and steps/s cpu count it, not the wall\n");
    std::printf("%8s %8s %8s %9s %8s %8s %11s %11s %14s %14s\n", "physics", "robots", "sim [s]", "setup [s]", "wall [s]",
                "cpu [s]", "real-time x", "x cpu", "robot-steps/s", "steps/s cpu");
    std::vector<Result> results;
    for (const auto &[n, secs] : cases) {
        for (const std::string &b : backends) {
            const Result r = measure(b, n, secs, stages_every);
            const double steps = static_cast<double>(n) * r.sim_s * 20.0;
            std::printf("%8s %8d %8.0f %9.2f %8.2f %8.2f %11.1f %11.1f %14.0f %14.0f\n", r.backend.c_str(), n, r.sim_s,
                        r.setup_s, r.wall_s, r.cpu_s, r.sim_s / r.wall_s, r.sim_s / r.cpu_s, steps / r.wall_s,
                        steps / r.cpu_s);
            std::fflush(stdout);
            results.push_back(r);
        }
    }
    if (stages_every > 0) {
        std::printf("\n# where the loop's CPU time went [s] (share of the timed ticks, one in %u, times cpu [s])\n",
                    stages_every);
        std::printf("%8s %8s", "physics", "robots");
        for (const char *name : kSimStageNames) std::printf(" %9s", name);
        std::printf("\n");
        for (const Result &r : results) {
            std::printf("%8s %8d", r.backend.c_str(), r.robots);
            for (size_t k = 0; k < kStages; ++k) std::printf(" %9.3f", r.share[k] * r.cpu_s);
            std::printf("\n");
        }
    }
    std::printf("\n# resident memory at the end of the run [MB] (VmRSS), the dirt field and the rest\n");
    std::printf("%8s %8s %10s %10s %10s %14s\n", "physics", "robots", "rss", "dirt", "rest", "rest/robot [KB]");
    for (const Result &r : results) {
        const double rest = static_cast<double>(r.rss_bytes) - static_cast<double>(r.dirt_bytes);
        std::printf("%8s %8d %10.1f %10.1f %10.1f %14.1f\n", r.backend.c_str(), r.robots,
                    static_cast<double>(r.rss_bytes) / 1e6, static_cast<double>(r.dirt_bytes) / 1e6, rest / 1e6,
                    rest / 1e3 / r.robots);
    }
    std::printf("\n# targets: >= 2000x for 5 robots, >= 10x for 1000 robots;\n");
    std::printf("# for scale, ARGoS ran 1000 foot-bots at 3.9x real time on one core.\n");
    return 0;
}
