// SIL: H1 Sweeping (§4.3.1, §5.4.1) through the real firmware — the line
// forms, runs to a wall, comes apart and re-forms the other way one lane
// over, and does the same at a pillar; its motion uses no radio.
#include <cstdio>

#include "sil_support.hpp"

using namespace sil;

namespace {

SimConfig noisy_config(const std::string &preset, int robots, double seconds, uint64_t seed = 1)
{
    SimConfig c = quiet_config(preset, robots, seconds, seed);
    c.noise = SensorNoise{};  // the simulator's default noise: the real case
    c.controller = "fixed:sweeping";
    return c;
}

int largest_organism(const Simulation &s, int *member = nullptr)
{
    size_t best = 0;
    for (int i = 0; i < s.robot_count(); ++i) {
        if (s.robot(i).alive() && s.organism_of(i).size() > best) {
            best = s.organism_of(i).size();
            if (member) *member = i;
        }
    }
    return static_cast<int>(best);
}

// Mean x of the organism robot i belongs to (a vertical line's lane).
float lane_x(const Simulation &s, int i)
{
    float sum = 0.0f;
    const std::vector<int> o = s.organism_of(i);
    for (int k : o) sum += s.robot(k).pose().p.x;
    return sum / static_cast<float>(o.size());
}

const line_state_t &line(const Simulation &s, int i) { return s.robot(i).firmware()->bhv.u.sweeping.line; }

uint32_t splits(const Simulation &s)
{
    uint32_t n = 0;
    for (int i = 0; i < s.robot_count(); ++i) n += s.robot(i).firmware()->bhv.u.sweeping.splits;
    return n;
}

}  // namespace

static void test_the_line_forms_comes_apart_at_a_wall_and_reforms_the_other_way_a_lane_over(void **)
{
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        Simulation s(noisy_config("empty_small", 5, 600.0, seed));
        // Measured (seeds 1–3): 35–60 s for all five.
        double formed = -1.0;
        while (s.time_s() < 180.0 && formed < 0.0) {
            s.tick();
            if (largest_organism(s) == 5) formed = s.time_s();
        }
        std::printf("sweeping seed %llu: line of 5 at %.1f s\n", static_cast<unsigned long long>(seed), formed);
        assert_true(formed > 0.0);
        int m = 0;
        largest_organism(s, &m);
        const float heading0 = s.robot(m).pose().heading_rad;
        const float x0 = lane_x(s, m);
        for (int i = 0; i < 5; ++i) assert_int_equal(s.robot(i).led(), HAL_LED_GREEN);  // docked, standing
        // The head sets off (blue) and each member copies the robot ahead:
        // the colour is down the line of five in four ticks.
        run_until(s, formed + 0.5);
        for (int i = 0; i < 5; ++i) assert_int_equal(s.robot(i).led(), HAL_LED_BLUE);
        // At 0.25 m/s the line meets a wall within 8 m / 0.25 = 32 s.
        double split_at = -1.0;
        while (s.time_s() < formed + 60.0 && split_at < 0.0) {
            s.tick();
            if (splits(s) > 0) split_at = s.time_s();
        }
        assert_true(split_at > 0.0);
        // Re-formed: a line of at least four travelling the other way, a
        // lane (0.6 m) over. Measured: 20–45 s after coming apart.
        double reformed = -1.0;
        while (s.time_s() < split_at + 120.0 && reformed < 0.0) {
            s.tick();
            assert_int_equal(s.falls(), 0);
            int k = 0;
            if (largest_organism(s, &k) >= 4 && line(s, k).fsm == LINE_MOVE_FWD) reformed = s.time_s();
        }
        std::printf("sweeping seed %llu: came apart at %.1f s, moving again the other way at %.1f s\n",
                    static_cast<unsigned long long>(seed), split_at, reformed);
        assert_true(reformed > 0.0);
        largest_organism(s, &m);
        const float heading1 = s.robot(m).pose().heading_rad;
        assert_true(std::sin(heading0) * std::sin(heading1) < 0.0f);  // up, then down (or the reverse)
        const float shifted = std::fabs(lane_x(s, m) - x0);
        std::printf("sweeping seed %llu: the lane moved %.2f m\n", static_cast<unsigned long long>(seed), shifted);
        assert_true(shifted > 0.2f && shifted < 1.2f);
        run_until(s, 600.0);
        assert_int_equal(s.falls(), 0);
        for (int i = 0; i < 5; ++i) {
            assert_int_equal(line(s, i).moves_sent, 0u);  // no control messages: the LEDs carry the motion
            assert_int_equal(s.robot(i).firmware()->bhv.id, BHV_SWEEPING);
        }
        assert_true(splits(s) >= 10u);  // back and forth: ~each 40 s per robot over 10 min
    }
}

// Among 50 pillars (the obstacles preset, 20 m): the line comes apart at a
// pillar, not only at walls, and forms again.
static void test_the_line_comes_apart_at_a_pillar_and_reforms(void **)
{
    Simulation s(noisy_config("obstacles", 5, 1800.0, 1));
    uint32_t last = 0;
    int at_pillar = 0, reformed_after_pillar = 0;
    bool waiting = false;
    while (s.ticks() < s.total_ticks()) {
        s.tick();
        assert_int_equal(s.falls(), 0);
        const uint32_t n = splits(s);
        if (n > last) {
            // Where the first robot to come apart stands: away from the walls
            // (2 m), it met a pillar.
            for (int i = 0; i < 5; ++i) {
                if (line(s, i).fsm != LINE_SPLIT) continue;
                const Vec2 p = s.robot(i).pose().p;
                const float w = s.layout().width_m;
                if (p.x > 2.0f && p.y > 2.0f && p.x < w - 2.0f && p.y < w - 2.0f && !waiting) {
                    at_pillar++;
                    waiting = true;
                }
                break;
            }
            last = n;
        }
        if (waiting && largest_organism(s) >= 3) {
            reformed_after_pillar++;
            waiting = false;
        }
    }
    std::printf("sweeping among pillars: %u splits, %d at pillars, re-formed after %d\n", last, at_pillar, reformed_after_pillar);
    assert_true(at_pillar >= 1);
    assert_true(reformed_after_pillar >= 1);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_line_forms_comes_apart_at_a_wall_and_reforms_the_other_way_a_lane_over),
        cmocka_unit_test(test_the_line_comes_apart_at_a_pillar_and_reforms),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
