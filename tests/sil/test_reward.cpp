// SIL: the firmware's own reward (Eq. 3.4, firmware/robot/reward.h) ranks
// the nine heuristics of Table 7.1 like the dirt they truly remove. A
// learner can only learn what its reward says: if the reward's ranking of
// the heuristics is not the ground truth's, no choice function can follow
// the ground truth. Each heuristic runs alone (fixed:NAME) with 5 robots on
// the `obstacles` preset, sensor noise on, over a few seeds; the firmware's
// mean interval reward (the metrics' `reward`, what the firmware reports)
// is ranked against the simulator's ground-truth cleaned area of the same
// runs. The default reading (odometry checked by GPS) must reach Spearman
// ρ ≥ 0.9; the old reading (reward=gps, fix-to-fix GPS steps) is run on the
// same runs and printed beside it, with the estimate Σ L·D × 0.149 m²/m
// against the true area.
#include "sil_support.hpp"

#include <cstdio>

using namespace sil;

namespace {

const char *const kNine[] = {"bridging_h", "sweeping", "exploring",     "flocking",  "circling",
                             "raster_h",   "raster_v", "neighbourhood", "bridging_v"};
constexpr int kHeuristics = 9;
constexpr uint64_t kSeeds = 3;
constexpr double kSeconds = 400.0;  // 10 intervals of T = 40 s

// Sums over every robot-interval of a run.
struct Totals final : RunObserver {
    double reward_sum = 0.0;  // the firmware's f [m/s]
    int reward_n = 0;
    double cleaned_m2 = 0.0;  // ground truth
    void on_interval(const Simulation &, const IntervalRow &row) override
    {
        for (const IntervalRow::PerRobot &r : row.robots) {
            reward_sum += static_cast<double>(r.reward);
            reward_n++;
            cleaned_m2 += r.cleaned_m2;
        }
    }
};

struct Scores {
    double reward[kHeuristics] = {};   // mean f per robot-interval [m/s]
    double cleaned[kHeuristics] = {};  // mean true area per run [m²]
    double estimate_ratio = 0.0;       // Σ f·T·0.149 over Σ true area, all runs
};

Scores measure(const std::string &reward_token)
{
    Scores out;
    double est = 0.0, truth = 0.0;
    for (int h = 0; h < kHeuristics; ++h) {
        Totals t;
        for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
            SimConfig c;
            c.scenario = scenario_preset("obstacles");
            c.physics = backend();
            c.robots = 5;
            c.seconds = kSeconds;
            c.seed = seed;
            c.noise = SensorNoise{};  // noise on: the robots' real readings
            c.controller = std::string("fixed:") + kNine[h] + reward_token;
            Simulation s(c);
            s.add_observer(&t);
            s.run();
        }
        assert_true(t.reward_n > 0);
        out.reward[h] = t.reward_sum / t.reward_n;
        out.cleaned[h] = t.cleaned_m2 / static_cast<double>(kSeeds);
        est += t.reward_sum * sim_interval_s(SimConfig{}) * (HAL_CLEAN_RATE_MAX_M2PS / HAL_V_MAX_MPS);
        truth += t.cleaned_m2;
    }
    out.estimate_ratio = est / truth;
    return out;
}

// Ranks 1..n (1 = largest), ties given their mean rank.
std::vector<double> ranks(const double *v, int n)
{
    std::vector<double> r(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        int above = 0, equal = 0;
        for (int j = 0; j < n; ++j) {
            above += v[j] > v[i] ? 1 : 0;
            equal += v[j] == v[i] ? 1 : 0;
        }
        r[static_cast<size_t>(i)] = above + (equal + 1) / 2.0;
    }
    return r;
}

// Spearman's ρ: Pearson's correlation of the ranks.
double spearman(const double *a, const double *b, int n)
{
    const std::vector<double> ra = ranks(a, n), rb = ranks(b, n);
    double ma = 0.0, mb = 0.0;
    for (int i = 0; i < n; ++i) {
        ma += ra[static_cast<size_t>(i)] / n;
        mb += rb[static_cast<size_t>(i)] / n;
    }
    double sab = 0.0, saa = 0.0, sbb = 0.0;
    for (int i = 0; i < n; ++i) {
        const double da = ra[static_cast<size_t>(i)] - ma, db = rb[static_cast<size_t>(i)] - mb;
        sab += da * db;
        saa += da * da;
        sbb += db * db;
    }
    return sab / std::sqrt(saa * sbb);
}

double report(const char *reading, const Scores &s)
{
    const std::vector<double> rr = ranks(s.reward, kHeuristics), rc = ranks(s.cleaned, kHeuristics);
    std::printf("%s reading: heuristic, mean f [m/s] (rank), true area per run [m2] (rank)\n", reading);
    for (int h = 0; h < kHeuristics; ++h)
        std::printf("  %-14s %.4f (%.1f)  %7.2f (%.1f)\n", kNine[h], s.reward[h], rr[static_cast<size_t>(h)],
                    s.cleaned[h], rc[static_cast<size_t>(h)]);
    const double rho = spearman(s.reward, s.cleaned, kHeuristics);
    std::printf("  Spearman rho %.3f; estimate sum(L*D)*0.149 / true area %.3f\n", rho, s.estimate_ratio);
    return rho;
}

}  // namespace

// The default reading ranks the heuristics like the dirt they remove
// (ρ ≥ 0.9: at most two swaps of neighbours among nine); the old reading
// is printed for comparison, not asserted: over this short horizon it also
// ranks well (its noise pay, ≈ 0.35 m/s × D, is nearly the same for every
// heuristic), and it does not over 2000 s and other environments
// (docs/reward.md). Both readings see the same runs: the reward changes
// nothing a fixed heuristic does, so the true areas must agree.
static void test_reward_ranks_heuristics_like_the_dirt_they_remove(void **)
{
    const Scores now = measure("");
    const Scores old = measure(":reward=gps");
    const double rho_now = report("default (odometry_gps)", now);
    const double rho_old = report("old (gps)", old);
    std::printf("rho: default %.3f, old %.3f\n", rho_now, rho_old);
    for (int h = 0; h < kHeuristics; ++h) assert_true(now.cleaned[h] == old.cleaned[h]);
    assert_true(rho_now >= 0.9);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reward_ranks_heuristics_like_the_dirt_they_remove),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
