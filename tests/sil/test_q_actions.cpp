// SIL: the baseline learner over actions (q:actions, §5.1, Alg. 10) through
// the real firmware: five robots on `empty` for 600 s run the action
// primitive, clean, and their q_iteration telemetry (over actions) shows one
// iteration per 1 s interval, every one of the 14 action bins tried, no
// teams and no advice; on `gaps` over 3000 s the falls are measured and
// printed (the safety layers, Alg. 4 and 5, are on; nothing is asserted of
// the count).
#include "sil_support.hpp"

#include <array>
#include <cstdio>

#include "swarmhh/proto/payload.h"

using namespace sil;

namespace {

// Collects the firmware's q_iteration_t telemetry.
struct IterationLog final : RunObserver {
    std::array<int, ACTION_COUNT> ran{};     // iterations each action ran in, all robots
    std::vector<int> per_robot;              // iterations per robot
    int not_actions = 0;                     // iterations that named heuristics
    int teamed_or_advised = 0;
    double reward_sum = 0.0;                 // of r_u, percent units
    float last_epsilon = 1.0f;
    explicit IterationLog(int robots) : per_robot(static_cast<size_t>(robots), 0) {}
    void on_telemetry(const Simulation &, int robot, uint8_t type_id, const uint8_t *payload, size_t len) override
    {
        if (robot < 0 || type_id != PROTO_TYPE_Q_ITERATION) return;
        proto_msg_t m;
        assert_int_equal(proto_payload_decode(PROTO_TYPE_Q_ITERATION, payload, len, &m), PROTO_FRAME_OK);
        const swarmhh_telemetry_q_iteration_t &it = m.q_iteration;
        if (it.actions != 1) {
            not_actions++;
            return;
        }
        assert_true(it.heuristic >= 0 && it.heuristic < static_cast<int>(ACTION_COUNT));
        assert_true(it.chosen >= 0 && it.chosen < static_cast<int>(ACTION_COUNT));
        ran[static_cast<size_t>(it.heuristic)]++;
        per_robot.at(static_cast<size_t>(robot))++;
        if (it.team != 0 || it.asked != 0 || it.advised != 0) teamed_or_advised++;
        reward_sum += static_cast<double>(it.reward_local);
        last_epsilon = it.epsilon;
    }
};

}  // namespace

// 600 iterations per robot (1 s each): ε starts at 0.5 and decays ×0.8
// after every 200th (0.256 after the 600th), so each robot explores ~250
// times; with 14 bins every one is tried many times over. The team cleans:
// nine of the bins move the robot over dirt. Measured (host build, seed 1):
// 105.8 m², every bin run 87-572 times.
static void test_five_robots_learn_over_actions_on_empty(void **)
{
    SimConfig c = quiet_config("empty", 5, 600.0, 1);
    c.noise = SensorNoise{};
    c.controller = "q:actions";
    Simulation s(c);
    IterationLog log(5);
    s.add_observer(&log);
    s.run();
    std::printf("q:actions, empty, 5 robots, 600 s: cleaned %.2f m^2, mean r_u %.2f %%/s, falls %d\n",
                s.team_cleaned_m2(), log.reward_sum / std::max(1, s.robot_count() * 600), s.falls());
    std::printf("  iterations per action:");
    for (size_t a = 0; a < ACTION_COUNT; ++a) std::printf(" %s %d", action_name(static_cast<uint8_t>(a)), log.ran[a]);
    std::printf("\n");
    assert_int_equal(log.not_actions, 0);
    assert_int_equal(log.teamed_or_advised, 0);
    for (int i = 0; i < s.robot_count(); ++i) {
        assert_true(log.per_robot[static_cast<size_t>(i)] >= 598 && log.per_robot[static_cast<size_t>(i)] <= 600);
        assert_int_equal(s.robot(i).mind().heuristic, BHV_ACTION);  // the primitive, all along
    }
    for (size_t a = 0; a < ACTION_COUNT; ++a) assert_true(log.ran[a] > 0);
    std::printf("  epsilon at the end %.4f\n", static_cast<double>(log.last_epsilon));
    assert_true(log.last_epsilon > 0.25f && log.last_epsilon < 0.33f);  // 0.5 · 0.8^3 after the 600th, ^2 before
    assert_true(s.team_cleaned_m2() > 1.0);
    assert_int_equal(s.falls(), 0);  // one surface, walls around it
}

// Measured, not asserted: falls into the gaps preset's gaps over 3000 s
// with Alg. 5 on (the thesis: the action learner "fails to learn to cross
// onto other surfaces"; it does not say it falls in).
static void test_falls_on_gaps_are_measured(void **)
{
    SimConfig c = quiet_config("gaps", 5, 3000.0, 1);
    c.noise = SensorNoise{};
    c.controller = "q:actions";
    Simulation s(c);
    IterationLog log(5);
    s.add_observer(&log);
    s.run();
    int fallen = 0;
    for (int i = 0; i < s.robot_count(); ++i) fallen += s.robot(i).fallen() ? 1 : 0;
    std::printf("q:actions, gaps, 5 robots, 3000 s: falls %d (robots fallen %d), cleaned %.2f m^2\n", s.falls(), fallen,
                s.team_cleaned_m2());
    assert_int_equal(log.not_actions, 0);
    assert_true(log.per_robot[0] > 0);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_five_robots_learn_over_actions_on_empty),
        cmocka_unit_test(test_falls_on_gaps_are_measured),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
