// SIL: H3 Flocking through the real firmware: beacons on the radio, the
// neighbour table, and the §4.3.5 rules keeping the group together.
#include "sil_support.hpp"

using namespace sil;

namespace {

Vec2 centroid(const Simulation &s)
{
    Vec2 c{0.0f, 0.0f};
    int n = 0;
    for (int i = 0; i < s.robot_count(); ++i) {
        if (!s.robot(i).alive()) continue;
        c = c + s.robot(i).pose().p;
        n++;
    }
    return (1.0f / static_cast<float>(n)) * c;
}

}  // namespace

static void test_flock_stays_cohesive_and_travels_for_ten_minutes(void **)
{
    for (const char *preset : {"empty", "obstacles"}) {
        SimConfig c = quiet_config(preset, 5, 600.0, 2);
        c.noise = SensorNoise{};
        c.controller = "fixed:flocking";
        Simulation s(c);
        float worst = 0.0f, path = 0.0f;
        Vec2 last = centroid(s);
        while (s.ticks() < s.total_ticks()) {
            s.tick();
            if (s.ticks() % 20 != 0) continue;  // every second
            const Vec2 m = centroid(s);
            path += length(m - last);
            last = m;
            float mean = 0.0f;
            for (int i = 0; i < 5; ++i) mean += length(s.robot(i).pose().p - m) / 5.0f;
            worst = std::max(worst, mean);
        }
        // Five discs of 0.3 m packed round their centroid sit ~0.5 m from
        // it; 2 m (seen: at most 1.1 m) means the group never broke up.
        assert_true(worst < 2.0f);
        assert_true(path > 10.0f);  // and it went somewhere as a group
        assert_int_equal(s.falls(), 0);
        // 4 Hz beacons from each robot reached the four others.
        assert_true(s.radio().stats().sent >= 5u * 4u * 599u);
        assert_true(s.radio().stats().delivered >= 4u * (s.radio().stats().sent - 5u));
    }
}

static void test_lone_flocker_runs_straight_and_sends_beacons(void **)
{
    SimConfig c = quiet_config("empty_small", 1, 4.0);
    c.controller = "fixed:flocking";
    c.start_poses = {{{2.0f, 4.0f}, 0.0f}};
    Simulation s(c);
    run_until(s, 4.0);
    const Pose p = s.robot(0).pose();
    assert_true(p.p.x > 3.5f);                       // ~0.5 m/s ahead
    assert_float_equal(p.p.y, 4.0f, 0.05f);
    assert_true(s.radio().stats().sent >= 15u);      // 4 Hz
}

static void test_without_beacons_the_flock_falls_apart(void **)
{
    // The same group with a radio that reaches no one: no teammate is ever
    // heard, so each runs straight alone and the group spreads.
    SimConfig c = quiet_config("empty_small", 5, 120.0, 2);
    c.controller = "fixed:flocking";
    c.radio.range_m = 0.0f;
    Simulation s(c);
    run_until(s, 120.0);
    const Vec2 m = centroid(s);
    float mean = 0.0f;
    for (int i = 0; i < 5; ++i) mean += length(s.robot(i).pose().p - m) / 5.0f;
    assert_true(mean > 1.5f);
    assert_int_equal(s.radio().stats().delivered, 0u);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_flock_stays_cohesive_and_travels_for_ten_minutes),
        cmocka_unit_test(test_lone_flocker_runs_straight_and_sends_beacons),
        cmocka_unit_test(test_without_beacons_the_flock_falls_apart),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
