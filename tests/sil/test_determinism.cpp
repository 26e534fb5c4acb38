// SIL: a run is a pure function of scenario, controller configuration and
// seed (DESIGN.md invariant 4).
#include "sil_support.hpp"

#include <cstring>

using namespace sil;

namespace {

// Everything observable: poses every tick, cleaned area, telemetry bytes.
struct Trace : RunObserver {
    std::vector<float> poses;
    std::vector<uint8_t> telemetry;
    std::vector<double> team;
    void on_tick(const Simulation &s) override
    {
        for (int i = 0; i < s.robot_count(); ++i) {
            if (!s.robot(i).alive()) continue;
            const Pose p = s.robot(i).pose();
            poses.insert(poses.end(), {p.p.x, p.p.y, p.heading_rad});
        }
    }
    void on_telemetry(const Simulation &, int robot, uint8_t type, const uint8_t *b, size_t n) override
    {
        telemetry.push_back(static_cast<uint8_t>(robot + 1));
        telemetry.push_back(type);
        telemetry.insert(telemetry.end(), b, b + n);
    }
    void on_interval(const Simulation &, const IntervalRow &row) override { team.push_back(row.team_cleaned_m2); }
};

Trace run(const char *preset, uint64_t seed, double seconds)
{
    SimConfig c;
    c.scenario = scenario_preset(preset);
    c.physics = backend();
    c.robots = 5;
    c.seed = seed;
    c.seconds = seconds;  // noise on: it must be seeded too
    c.radio.loss_prob = 0.1f;
    Simulation s(c);
    Trace t;
    s.add_observer(&t);
    s.run();
    return t;
}

bool same(const Trace &a, const Trace &b)
{
    return a.poses.size() == b.poses.size() &&
           std::memcmp(a.poses.data(), b.poses.data(), a.poses.size() * sizeof(float)) == 0 &&
           a.telemetry == b.telemetry && a.team == b.team;
}

}  // namespace

static void test_same_inputs_give_bit_identical_runs(void **)
{
    for (const char *preset : {"gaps_obstacles", "dynamic_obstacles"}) {
        const Trace a = run(preset, 11, 320.0), b = run(preset, 11, 320.0);
        assert_true(a.poses.size() > 1000);
        assert_true(a.telemetry.size() > 100);
        assert_true(same(a, b));
    }
}

static void test_another_seed_gives_another_run(void **)
{
    const Trace a = run("obstacles", 1, 120.0), b = run("obstacles", 2, 120.0);
    assert_false(same(a, b));
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_same_inputs_give_bit_identical_runs),
        cmocka_unit_test(test_another_seed_gives_another_run),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
