// SIL: a run is a pure function of scenario, controller configuration and
// seed (DESIGN.md invariant 4).
#include "sil_support.hpp"

#include <box2d/box2d.h>

#include <cstring>

#include "physics/box2d_world.hpp"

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

// A stand-in clock for the stage timers: counts its reads.
uint64_t g_clock_reads = 0;
uint64_t counting_clock() { return ++g_clock_reads; }

Trace run(const char *preset, uint64_t seed, double seconds, StageClock clock = nullptr)
{
    SimConfig c;
    c.scenario = scenario_preset(preset);
    c.physics = backend();
    c.robots = 5;
    c.seed = seed;
    c.seconds = seconds;  // noise on: it must be seeded too
    c.radio.loss_prob = 0.1f;
    Simulation s(c);
    if (clock != nullptr) s.set_stage_clock(clock, 1);
    Trace t;
    s.add_observer(&t);
    s.run();
    return t;
}

// One step of a Box2D world of 200 moving discs; its b2Profile's step time [ms].
float box2d_profiled_step_ms()
{
    b2World w(b2Vec2(0.0f, 0.0f));
    for (int i = 0; i < 200; ++i) {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(static_cast<float>(i % 20), static_cast<float>(i / 20));
        def.linearVelocity.Set(1.0f, 0.5f);
        b2CircleShape disc;
        disc.m_radius = 0.6f;  // overlapping neighbours: contacts to solve
        w.CreateBody(&def)->CreateFixture(&disc, 1.0f);
    }
    for (int k = 0; k < 3; ++k) w.Step(1.0f / 60.0f, 8, 3);
    return w.GetProfile().step;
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

static void test_stage_timers_change_nothing_in_a_run(void **)
{
    g_clock_reads = 0;
    const Trace timed = run("gaps_obstacles", 11, 120.0, counting_clock);
    assert_true(g_clock_reads > 2400u * 10u);  // 2400 ticks, every HAL sensor read switching stage
    assert_true(same(timed, run("gaps_obstacles", 11, 120.0)));
}

static void test_box2d_steps_read_no_clock_and_its_timers_change_nothing(void **)
{
    // Linked against the shared Box2D, libbox2d's b2Timer calls land in the
    // simulator's clock-free one (physics/box2d_timer.cpp): b2Profile reads 0.
    assert_true(box2d_timers_silenced());
    assert_float_equal(box2d_profiled_step_ms(), 0.0f, 0.0f);
    // Box2D's own timers again: its profile measures, and runs are the same.
    assert_true(box2d_set_profiling_timers(true));
    assert_false(box2d_timers_silenced());
    const float ms = box2d_profiled_step_ms();
    const Trace with_clock = run("gaps_obstacles", 11, 120.0);
    assert_true(box2d_set_profiling_timers(false));
    assert_true(ms > 0.0f);
    assert_true(same(with_clock, run("gaps_obstacles", 11, 120.0)));
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_same_inputs_give_bit_identical_runs),
        cmocka_unit_test(test_another_seed_gives_another_run),
        cmocka_unit_test(test_stage_timers_change_nothing_in_a_run),
        cmocka_unit_test(test_box2d_steps_read_no_clock_and_its_timers_change_nothing),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
