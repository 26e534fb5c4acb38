// SIL: the MAB hyper-heuristic (§4.2, §4.4) through the real firmware: the
// robots' group decisions over the simulated radio bring the swarm to one
// heuristic after every interval, with voting, MAX-SUM and MAX-MIN, with and
// without frame loss; decision times come from the firmware's own telemetry.
#include "sil_support.hpp"

#include "swarmhh/proto/payload.h"

using namespace sil;

namespace {

// Collects the firmware's group_decision_t telemetry.
struct DecisionLog final : RunObserver {
    std::vector<swarmhh_telemetry_group_decision_t> led;  // ROLE_LED only
    int adopted = 0, alone = 0, forced = 0;
    void on_telemetry(const Simulation &, int robot, uint8_t type_id, const uint8_t *payload, size_t len) override
    {
        if (robot < 0 || type_id != PROTO_TYPE_GROUP_DECISION) return;
        proto_msg_t m;
        assert_int_equal(proto_payload_decode(PROTO_TYPE_GROUP_DECISION, payload, len, &m), PROTO_FRAME_OK);
        if (m.group_decision.role == SWARMHH_TELEMETRY_GROUP_DECISION_T_ROLE_LED) led.push_back(m.group_decision);
        if (m.group_decision.role == SWARMHH_TELEMETRY_GROUP_DECISION_T_ROLE_ADOPTED) adopted++;
        if (m.group_decision.role == SWARMHH_TELEMETRY_GROUP_DECISION_T_ROLE_ALONE) alone++;
        if (m.group_decision.role == SWARMHH_TELEMETRY_GROUP_DECISION_T_ROLE_FORCED) forced++;
    }
};

// The six heuristics every preset runs without self-assembly.
const char *kSet = "exploring,flocking,circling,raster_h,raster_v,neighbourhood";

struct Agreement {
    int checked = 0;  // decision points looked at
    int agreed = 0;   // of them, all robots ran one heuristic `settle_s` later
    int longest_split = 0;  // most consecutive decision points split
    std::vector<swarmhh_telemetry_group_decision_t> led;
    int forced = 0;  // decisions the vote's round cap made (hh_decision.h: HH_RESULT_FORCED)
};

// Run `intervals` intervals of T = 40 s and look, `settle_s` after each
// decision point, whether every robot runs the same heuristic.
Agreement run(const std::string &decide, float loss, int robots, int intervals, double settle_s, uint64_t seed)
{
    SimConfig c = quiet_config("empty_small", robots, 40.0 * intervals, seed);
    c.noise = SensorNoise{};
    c.scenario.width_m = c.scenario.height_m = 12.0f;
    c.controller = "mab:rw:" + decide + ":" + kSet;
    c.radio.loss_prob = loss;
    Simulation s(c);
    DecisionLog log;
    s.add_observer(&log);
    Agreement a;
    int split_run = 0;
    for (int k = 1; k < intervals; ++k) {
        run_until(s, 40.0 * k + settle_s);
        const int h0 = s.robot(0).mind().heuristic;
        bool same = true;
        for (int i = 1; i < s.robot_count(); ++i) same = same && s.robot(i).mind().heuristic == h0;
        a.checked++;
        a.agreed += same ? 1 : 0;
        split_run = same ? 0 : split_run + 1;
        a.longest_split = std::max(a.longest_split, split_run);
        if (!same) std::printf("  %s, loss %.1f, seed %llu: split %.0f s after decision %d\n", decide.c_str(),
                               static_cast<double>(loss), static_cast<unsigned long long>(seed), settle_s, k);
    }
    a.led = log.led;
    a.forced = log.forced;
    return a;
}

}  // namespace

// Without loss every decision must reach every robot: the decision's own
// timeouts (a 256 ms reply window per round, at most 32 voting rounds) end
// within ~10 s, so 12 s after each decision point all five robots run the
// same heuristic, every time. One decision is made per interval: led, or,
// for a vote whose every round was rejected, forced by the leader at the
// round cap (hh_decision.h; none on Box2D, seed 1; one of 14 on ODE,
// whose runs earn other rewards, so other votes).
static void test_five_robots_agree_after_every_decision(void **)
{
    for (const char *decide : {"vote", "maxsum", "maxmin"}) {
        const Agreement a = run(decide, 0.0f, 5, 15, 12.0, 1);
        std::printf("%s: agreed %d of %d, %zu led decisions, %d forced\n", decide, a.agreed, a.checked, a.led.size(),
                    a.forced);
        assert_int_equal(a.agreed, a.checked);
        assert_int_equal(static_cast<int>(a.led.size()) + a.forced, a.checked);
        for (const auto &d : a.led) {
            assert_true(d.consensus_ms <= 12000);
            // Score exchange is one request and one window (Fig. 4.12): the
            // first 50 ms tick at or past 256 ms.
            if (std::string(decide) != "vote") assert_int_equal(d.consensus_ms, 300);
        }
    }
}

// 20 % of frames lost per receiver. A follower that misses all three FINAL
// repeats (0.2^3 = 0.8 % per follower and decision) keeps its own choice
// until the next decision, so a split may show at one decision point but
// must not persist. Over 3 seeds × 14 decisions per method we ask that at
// least 90 % agree 12 s after the decision point, and that no split outlives
// the next decision.
static void test_agreement_survives_twenty_percent_loss(void **)
{
    for (const char *decide : {"vote", "maxsum", "maxmin"}) {
        int checked = 0, agreed = 0;
        for (uint64_t seed = 1; seed <= 3; ++seed) {
            const Agreement a = run(decide, 0.2f, 5, 15, 12.0, seed);
            checked += a.checked;
            agreed += a.agreed;
            assert_true(!a.led.empty());
            assert_true(a.longest_split <= 1);
        }
        std::printf("%s with 20%% loss: agreed %d of %d\n", decide, agreed, checked);
        assert_true(agreed * 10 >= checked * 9);
    }
}

// One of five robots fails at 100 s (SimConfig::failures): it stops where
// it is and falls silent. It never proposes again, so the four others must
// go on deciding without it: each decision point still ends in agreement
// among the four within 12 s (no wait on the failed robot stalls them),
// and the failed robot cleans nothing more.
static void test_the_swarm_keeps_deciding_when_a_robot_fails(void **)
{
    for (const char *decide : {"vote", "maxsum"}) {
        SimConfig c = quiet_config("empty_small", 5, 600.0, 4);
        c.noise = SensorNoise{};
        c.scenario.width_m = c.scenario.height_m = 12.0f;
        c.controller = std::string("mab:rw:") + decide + ":" + kSet;
        c.failures = {{2, 100.0}};
        Simulation s(c);
        run_until(s, 100.5);
        assert_true(s.robot(1).failed());
        const Vec2 stopped = s.robot(1).pose().p;
        const double cleaned = s.robot(1).cleaned_m2();
        for (int k = 3; k < 15; ++k) {
            run_until(s, 40.0 * k + 12.0);
            const int h0 = s.robot(0).mind().heuristic;
            for (int i = 2; i < 5; ++i) assert_int_equal(s.robot(i).mind().heuristic, h0);
        }
        assert_true(ctrl_counters_of(&s.robot(0).firmware()->ctrl).decisions >= 12u);
        assert_true(length(s.robot(1).pose().p - stopped) < 0.5f);  // only pushed, never driven
        assert_true(s.robot(1).cleaned_m2() == cleaned);
    }
}

// Chapter 4's point in one run: on the gaps preset no single robot can
// leave its surface, and the learners, with Table 7.1's nine heuristics,
// choose bridging and cross. With Roulette Wheel and voting (the chapter's
// default), seeds 1–3, 2000 s, noise on, measured: 2006–2673 robot-seconds
// of bridging (of 10 000), the first robot on surface 2 at 165–478 s, the
// farthest surface reached 5, 2 and 3, no falls. Asked: bridging chosen, a robot on a second surface,
// nobody falls. (MAX-SUM, an argmax over summed scores, tried bridging in
// its first interval on seed 1, scored the low reward of assembling and
// never chose it again: bridging pays only after the crossing. The
// campaigns in docs/ch4 measure how often that happens.)
static void test_an_mab_swarm_on_gaps_bridges_to_a_second_surface(void **)
{
    if (rests_on_the_span_rule()) {
        skip();
        return;
    }
    for (const char *decide : {"vote"}) {
        for (uint64_t seed = 1; seed <= 3; ++seed) {
            SimConfig c = quiet_config("gaps", 5, 2000.0, seed);
            c.noise = SensorNoise{};
            c.controller = std::string("mab:rw:") + decide + ":9";
            Simulation s(c);
            int bridging_ticks = 0, farthest = 0;
            double first_across_s = -1.0;
            while (s.ticks() < s.total_ticks()) {
                s.tick();
                if (s.ticks() % 20 != 0) continue;  // every second
                for (int i = 0; i < 5; ++i) {
                    const int h = s.robot(i).mind().heuristic;
                    bridging_ticks += h == BHV_BRIDGING_H || h == BHV_BRIDGING_V ? 1 : 0;
                    const int k = s.layout().surface_index(s.robot(i).pose().p);
                    if (k > farthest) farthest = k;
                    if (k >= 1 && first_across_s < 0.0) first_across_s = s.time_s();
                }
            }
            std::printf("%s seed %llu: %d robot-seconds bridging, first on surface 2 at %.0f s, farthest surface %d, "
                        "%d falls\n", decide, static_cast<unsigned long long>(seed), bridging_ticks, first_across_s,
                        farthest + 1, s.falls());
            assert_true(bridging_ticks > 0);
            assert_true(farthest >= 1);
            assert_int_equal(s.falls(), 0);
        }
    }
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_five_robots_agree_after_every_decision),
        cmocka_unit_test(test_agreement_survives_twenty_percent_loss),
        cmocka_unit_test(test_the_swarm_keeps_deciding_when_a_robot_fails),
        cmocka_unit_test(test_an_mab_swarm_on_gaps_bridges_to_a_second_surface),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
