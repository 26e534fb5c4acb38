// SIL: the Q controller over heuristics (§5.2, §5.3) through the real
// firmware: on `gaps` its robots cross to other surfaces, without falls,
// when a bridging line is held from assembly to crossing and not without;
// teamed robots learn from the average of their teammates' local rewards,
// exactly; advising makes a robot meet fewer states alone.
#include "sil_support.hpp"

#include <set>

#include "perception/q_state.h"
#include "swarmhh/proto/payload.h"

using namespace sil;

namespace {

// Every robot's q_iteration telemetry.
struct QLog final : RunObserver {
    std::vector<std::vector<swarmhh_telemetry_q_iteration_t>> by_robot;
    void on_telemetry(const Simulation &s, int robot, uint8_t type_id, const uint8_t *payload, size_t len) override
    {
        if (robot < 0 || type_id != PROTO_TYPE_Q_ITERATION) return;
        proto_msg_t m;
        assert_int_equal(proto_payload_decode(PROTO_TYPE_Q_ITERATION, payload, len, &m), PROTO_FRAME_OK);
        if (by_robot.empty()) by_robot.resize(static_cast<size_t>(s.robot_count()));
        by_robot[static_cast<size_t>(robot)].push_back(m.q_iteration);
    }
};

SimConfig q_config(const std::string &preset, const std::string &controller, double seconds, uint64_t seed)
{
    SimConfig c = quiet_config(preset, 5, seconds, seed);
    c.noise = SensorNoise{};
    c.controller = controller;
    return c;
}

}  // namespace

// §5.5.1: "the learning process is for learning when and where to cross
// gaps". With the hold (controller/q.h: a bridging line is kept from its
// assembly to its crossing and learnt as one step), the Q robots on `gaps`
// cross to other surfaces within 3000 s, without falls; with hold=0 (only
// the lock over a gap holds, every member re-decides every second) no line
// gets across in the same run. The test prints the surfaces reached, the
// held stretches and how many ended at the cap; and, with the hold, that the
// learnt tables prefer bridging where a gap bit is set (31 % of the states
// met 5 times or more, against 8 % of those without one).
static void test_on_gaps_q_lines_cross_only_when_held(void **state)
{
    if (rests_on_the_span_rule()) {
        skip();
        return;
    }
    (void)state;
    int reached[2] = {0, 0};
    for (int v = 0; v < 2; ++v) {
        Simulation s(q_config("gaps", v == 0 ? "q" : "q:hold=0", 3000.0, 3));
        std::set<int> surfaces;
        while (s.time_s() < 3000.0 - 1e-9) {
            s.tick();
            for (int i = 0; i < s.robot_count(); ++i) {
                const int k = s.layout().surface_index(s.robot(i).pose().p);
                if (k >= 0) surfaces.insert(k);  // not over a gap
            }
        }
        uint32_t episodes = 0, capped = 0, kept = 0;
        for (int i = 0; i < s.robot_count(); ++i) {
            const ctrl_q_counters_t c = ctrl_q_counts(&s.robot(i).firmware()->ctrl.state.q);
            episodes += c.episodes;
            capped += c.hold_capped;
            kept += c.locked_kept;
        }
        if (v == 0) {
            // §5.5.1 "learning when and where to cross gaps": over the states
            // a robot met at least 5 times, its greedy heuristic is bridging
            // more often where a gap bit is set than where none is.
            int with[2] = {0, 0}, bridging[2] = {0, 0};  // [0] no gap bit, [1] a gap bit
            for (int i = 0; i < s.robot_count(); ++i) {
                const hh_qtable_t *t = &s.robot(i).firmware()->ctrl.state.q.table;
                const int b = bhv_set_index_of(&s.robot(i).firmware()->cfg.set, BHV_BRIDGING_H);
                assert_true(b >= 0);
                for (uint16_t st = 0; st < Q_STATE_COUNT; ++st) {
                    if (hh_qtable_visits(t, st) < 5u) continue;
                    const int g = q_state_has(st, Q_STATE_GAP_FRONT) || q_state_has(st, Q_STATE_GAP_BACK) ? 1 : 0;
                    with[g]++;
                    bool best = true;  // bridging's Q is the row's maximum
                    for (uint8_t h = 0; h < hh_qtable_count(t); ++h)
                        best = best && hh_qtable_q(t, st, h) <= hh_qtable_q(t, st, static_cast<uint8_t>(b));
                    bridging[g] += best ? 1 : 0;
                }
            }
            print_message("greedy bridging: %d of %d states with a gap bit, %d of %d without\n", bridging[1], with[1],
                          bridging[0], with[0]);
            assert_true(with[1] >= 10 && with[0] >= 10);
            assert_true(bridging[1] * with[0] > 2 * bridging[0] * with[1]);  // more than twice as often
        }
        reached[v] = static_cast<int>(surfaces.size());
        print_message("%s: surfaces reached %d; held stretches %u (%u at the cap), held iterations %u; falls %d\n",
                      v == 0 ? "q" : "q:hold=0", reached[v], episodes, capped, kept, s.falls());
        assert_int_equal(s.falls(), 0);
        if (v == 0) assert_true(episodes > 0u);
        else assert_int_equal(episodes, 0);  // no line got to a lock: nothing held
    }
    assert_true(reached[0] >= 3);
    assert_int_equal(reached[1], 1);
}

// Alg. 11 line 13: a robot that learnt from a team average of n teammates
// used (r_u + Σ r_i) / (n + 1) where the r_i are the local rewards of n
// other robots that ran the same heuristic in the same iteration (the
// robots' iterations end at the same tick here). Checked exactly, against
// every subset of those robots.
static void test_team_updates_use_the_average_of_teammates_rewards(void **state)
{
    (void)state;
    Simulation s(q_config("gaps", "q", 1500.0, 5));
    QLog log;
    s.add_observer(&log);
    run_until(s, 1500.0);
    int checked = 0, matched = 0;
    const size_t n_robots = log.by_robot.size();
    int stretches = 0;
    for (size_t i = 0; i < n_robots; ++i) {
        bool after_hold = false;
        for (const auto &it : log.by_robot[i]) {
            if (after_hold) {  // the end of a held stretch learns its mean (checked in test_q.c)
                after_hold = it.locked != 0;
                stretches++;
                continue;
            }
            after_hold = it.locked != 0;
            if (it.team <= 0) {
                assert_true(it.reward == it.reward_local);
                continue;
            }
            // The other robots' iterations ending within 1 ms of this one's
            // window start (the iteration's end is 150 ms before its update).
            std::vector<float> same;
            for (size_t j = 0; j < n_robots; ++j) {
                if (j == i) continue;
                for (const auto &o : log.by_robot[j]) {
                    if (o.heuristic == it.heuristic && std::llabs(o.time_ms - it.time_ms) <= 150 && o.team > 0) {
                        same.push_back(o.reward_local);
                        break;
                    }
                }
            }
            checked++;
            bool found = false;
            const unsigned k = static_cast<unsigned>(same.size());
            for (unsigned mask = 0; mask < (1u << k) && !found; ++mask) {
                if (__builtin_popcount(mask) != it.team) continue;
                float sum = it.reward_local;
                for (unsigned b = 0; b < k; ++b)
                    if (mask & (1u << b)) sum += same[b];
                found = std::fabs(sum / static_cast<float>(it.team + 1) - it.reward) <= 1e-4f * (1.0f + sum);
            }
            matched += found ? 1 : 0;
        }
    }
    print_message("team updates %d, matching an average of teammates' local rewards %d (%d iterations in or ending "
                  "held stretches not checked)\n",
                  checked, matched, stretches);
    assert_true(checked >= 50);
    assert_int_equal(matched, checked);
}

// §5.3: with advising, a robot meeting a state new to it asks its
// neighbours and, if one knows the state, follows the advice: fewer of the
// states it meets are first met alone than without advising.
static void test_advising_lowers_the_states_a_robot_meets_alone(void **state)
{
    (void)state;
    int alone_plain = 0, alone_advised = 0, met_plain = 0, met_advised = 0;
    uint64_t advised = 0;
    for (const char *c : {"q", "q:advise"}) {
        Simulation s(q_config("obstacles", c, 1200.0, 2));
        run_until(s, 1200.0);
        for (int i = 0; i < s.robot_count(); ++i) {
            const QMind &q = s.robot(i).mind().q;
            if (std::string(c) == "q") {
                alone_plain += static_cast<int>(q.states_alone);
                met_plain += static_cast<int>(q.states);
            } else {
                alone_advised += static_cast<int>(q.states_alone);
                met_advised += static_cast<int>(q.states);
                advised += q.advised;
            }
        }
    }
    print_message("states met alone: %d of %d without advising, %d of %d with (%llu advised choices)\n",
                  alone_plain, met_plain, alone_advised, met_advised, static_cast<unsigned long long>(advised));
    assert_int_equal(alone_plain, met_plain);  // without advising every state is met alone
    assert_true(advised > 0u);
    assert_true(alone_advised < met_advised);
    // The share met alone, not the count: the two runs meet different
    // numbers of states (on ODE, 636 with advising against 609 without).
    assert_true(static_cast<double>(alone_advised) / met_advised < static_cast<double>(alone_plain) / met_plain);
}

// §7.2.2: robots joining a learned swarm. Five robots learn for 1200 s;
// their policies go (through the firmware's own save and load) into five of
// ten robots of a new run with advising, whose five new robots ask and are
// answered by the experienced ones; the run completes without falls.
static void test_new_robots_join_experienced_ones_without_falls(void **state)
{
    (void)state;
    std::vector<std::vector<uint8_t>> blobs;
    std::vector<uint32_t> learnt;
    {
        Simulation learn(q_config("empty", "q:advise", 1200.0, 7));
        run_until(learn, 1200.0);
        for (int i = 0; i < learn.robot_count(); ++i) {
            blobs.push_back(learn.policy(i));
            const ctrl_q_t &q = learn.robot(i).firmware()->ctrl.state.q;
            learnt.push_back(hh_qtable_iterations(&q.table));
            // one Eq. 5.6 step per iteration, a held stretch's when it ends (controller/q.h)
            assert_int_equal(learnt.back() + q.held_n, ctrl_q_counts(&q).iterations);
            assert_true(learnt.back() >= 1000u);
        }
    }
    SimConfig c = q_config("empty", "q:advise", 600.0, 8);
    c.robots = 10;
    Simulation join(c);
    for (int i = 0; i < 5; ++i) {
        assert_false(blobs[static_cast<size_t>(i)].empty());
        assert_int_equal(join.load_policy(i, blobs[static_cast<size_t>(i)]), HH_POLICY_OK);
        const hh_qtable_t &t = join.robot(i).firmware()->ctrl.state.q.table;
        assert_int_equal(hh_qtable_iterations(&t), learnt[static_cast<size_t>(i)]);  // its progress came along
        assert_true(hh_qtable_epsilon(&t) < 0.5f);
    }
    assert_int_equal(hh_qtable_iterations(&join.robot(7).firmware()->ctrl.state.q.table), 0u);
    // A policy of another set is refused and changes nothing.
    SimConfig other = q_config("empty", "q:exploring,circling", 1.0, 9);
    Simulation wrong(other);
    assert_int_equal(wrong.load_policy(0, blobs[0]), HH_POLICY_ERR_HEURISTIC_SET);
    run_until(join, 600.0);
    uint64_t new_asked = 0, new_answers = 0, old_given = 0;
    for (int i = 0; i < join.robot_count(); ++i) {
        const QMind &q = join.robot(i).mind().q;
        if (i < 5) old_given += q.given;
        else {
            new_asked += q.asked;
            new_answers += q.answers;
        }
    }
    print_message("new robots asked %llu times and got %llu answers; the experienced gave %llu; falls %d\n",
                  static_cast<unsigned long long>(new_asked), static_cast<unsigned long long>(new_answers),
                  static_cast<unsigned long long>(old_given), join.falls());
    assert_true(new_asked > 0u);
    assert_true(new_answers > 0u);
    assert_true(old_given > 0u);
    assert_int_equal(join.falls(), 0);
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_on_gaps_q_lines_cross_only_when_held),
        cmocka_unit_test(test_team_updates_use_the_average_of_teammates_rewards),
        cmocka_unit_test(test_advising_lowers_the_states_a_robot_meets_alone),
        cmocka_unit_test(test_new_robots_join_experienced_ones_without_falls),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
