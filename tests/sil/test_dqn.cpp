// SIL: the DQN controllers (chapter 6) through the real firmware, each
// robot trained in process by its own DDQN host (sim/dqn_host.hpp) from
// the transitions it reports, acting on the int8 blobs it is sent: with
// training on, the swarm's team reward in the last third of a gaps run
// exceeds its first third over 5 seeds (and a run without training, whose
// robots never get a model and choose at random, falls away); a robot
// given a corrupted blob counts it and keeps acting on its previous model;
// the same seed gives the same telemetry, blobs included.
#include "sim/dqn_host.hpp"  // Eigen before cmocka's macros

#include "sil_support.hpp"

#include "swarmhh/proto/payload.h"

using namespace sil;

namespace {

// Gaps on 40 m × 40 m (four 0.67 m gaps, five surfaces of about 40 m ×
// 7.5 m): on the preset's 20 m × 20 m a swarm of 5 cleans most of its
// surface within 1500 s and every controller's reward falls with the dirt
// (measured: q, random:8 and dqn alike), which would hide what is learnt.
SimConfig dqn_config(const std::string &controller, double seconds, uint64_t seed, bool train)
{
    SimConfig c = quiet_config("gaps", 5, seconds, seed);
    c.scenario.width_m = c.scenario.height_m = 40.0f;
    c.controller = controller;
    c.dqn.enabled = train;
    return c;
}

// The team reward (the robots' own Eq. 3.4 rewards summed) per interval.
struct TeamReward final : RunObserver {
    std::vector<double> team;
    void on_interval(const Simulation &, const IntervalRow &row) override
    {
        double r = 0.0;
        for (const auto &p : row.robots) r += static_cast<double>(p.reward);
        team.push_back(r);
    }
    double mean(size_t from, size_t to) const
    {
        double s = 0.0;
        for (size_t i = from; i < to; ++i) s += team[i];
        return s / static_cast<double>(to - from);
    }
};

// Robot `robot`'s transitions, in order.
struct Transitions final : RunObserver {
    int robot = 0;
    std::vector<swarmhh_telemetry_dqn_transition_t> got;
    void on_telemetry(const Simulation &, int r, uint8_t type_id, const uint8_t *payload, size_t len) override
    {
        if (r != robot || type_id != PROTO_TYPE_DQN_TRANSITION) return;
        proto_msg_t m;
        assert_int_equal(proto_payload_decode(PROTO_TYPE_DQN_TRANSITION, payload, len, &m), PROTO_FRAME_OK);
        got.push_back(m.dqn_transition);
    }
};

constexpr double kRunS = 1500.0;

}  // namespace

static void test_with_training_the_team_reward_rises_over_a_gaps_run(void **state)
{
    (void)state;
#ifndef __OPTIMIZE__
    // Ten runs of 1500 s with training: minutes in the release build, far
    // longer unoptimised under the sanitizers. The claim is the release
    // preset's (docs/dqn.md's figures).
    print_message("skipped: the 5-seed learning runs are for an optimised build (the release preset)\n");
    skip();
#endif
    double first = 0.0, last = 0.0, last_untrained = 0.0;
    for (uint64_t seed = 1; seed <= 5; ++seed) {
        Simulation s(dqn_config("dqn", kRunS, seed, true));
        TeamReward tr;
        s.add_observer(&tr);
        s.run();
        const size_t n = tr.team.size(), third = n / 3;
        const double f = tr.mean(0, third), l = tr.mean(n - third, n);
        uint64_t blobs = 0;
        uint32_t random_late = 0, greedy = 0;
        for (int i = 0; i < s.robot_count(); ++i) {
            assert_non_null(s.robot(i).trainer());
            blobs += s.robot(i).trainer()->counters().blobs;
            const nn_model_t *model = nullptr;
            const ctrl_dqn_counters_t *c = robot_dqn_counters(s.robot(i).firmware(), &model);
            assert_non_null(c);
            assert_true(nn_model_sequence(model) > 0u);  // every robot acts on a model it was sent
            assert_int_equal(model->rejected, 0);
            greedy += c->greedy_choices;
            random_late += c->random_choices;
        }
        Simulation u(dqn_config("dqn", kRunS, seed, false));
        TeamReward tu;
        u.add_observer(&tu);
        u.run();
        const double lu = tu.mean(tu.team.size() - third, tu.team.size());
        print_message("seed %llu: team reward first third %.3f, last third %.3f (x%.2f); untrained last third %.3f; "
                      "%llu blobs, %u network choices, %u random before a model\n",
                      static_cast<unsigned long long>(seed), f, l, l / f, lu, static_cast<unsigned long long>(blobs),
                      greedy, random_late);
        assert_true(blobs >= 5u);
        first += f;
        last += l;
        last_untrained += lu;
    }
    print_message("over 5 seeds: first third %.3f, last third %.3f; untrained last third %.3f\n", first / 5.0,
                  last / 5.0, last_untrained / 5.0);
    assert_true(last > first);
    assert_true(last > last_untrained);
}

static void test_a_robot_given_a_corrupted_blob_keeps_acting_on_its_previous_model(void **state)
{
    (void)state;
    Simulation s(dqn_config("dqn", kRunS, 2, true));
    Transitions tx;
    tx.robot = 0;
    s.add_observer(&tx);
    SimRobot &r = s.robot(0);
    const nn_model_t *model = nullptr;
    (void)robot_dqn_counters(r.firmware(), &model);
    // Until robot 1 acts on its second model (400 transitions, 100 steps, 100 more), at most 1200 s.
    while (nn_model_sequence(model) < 2u && s.time_s() < 1200.0) s.tick();
    const uint32_t before = nn_model_sequence(model);
    assert_true(before > 0u);
    // What the acting model chooses in every state.
    const ctrl_dqn_learner_t *l = &r.firmware()->ctrl.state.dqn.learner;
    std::vector<uint8_t> choice(Q_STATE_COUNT);
    for (uint32_t st = 0; st < Q_STATE_COUNT; ++st) choice[st] = ctrl_dqn_learner_greedy(l, static_cast<uint16_t>(st), 0u);
    // The trainer's next blob, one byte flipped on the way.
    std::vector<uint8_t> blob = r.trainer()->blob(r.trainer()->sequence() + 1u);
    blob[blob.size() / 2] ^= 0x10u;
    for (const auto &m : dqn_model_chunks(r.id(), r.trainer()->sequence() + 1u, blob))
        r.deliver_model_message(m.data(), m.size());
    r.trainer()->set_sequence(r.trainer()->sequence() + 1u);  // its next good blob is newer still
    const size_t seen = tx.got.size();
    s.tick();
    s.tick();
    assert_int_equal(model->rejected_by[NN_BLOB_ERR_CRC], 1);
    assert_int_equal(model->rejected, 1);
    assert_int_equal(nn_model_sequence(model), before);
    for (uint32_t st = 0; st < Q_STATE_COUNT; ++st)
        assert_int_equal(ctrl_dqn_learner_greedy(l, static_cast<uint16_t>(st), 0u), choice[st]);
    // It goes on acting: the transitions after it name the previous model
    // until the trainer's next good blob.
    run_until(s, s.time_s() + 20.0);
    assert_true(tx.got.size() > seen);
    for (size_t i = seen; i < tx.got.size(); ++i) {
        const uint32_t seq = static_cast<uint32_t>(tx.got[i].model_sequence);
        assert_true(seq == before || seq > before + 1u);  // never the corrupted one
    }
    assert_int_equal(static_cast<uint32_t>(tx.got[seen].model_sequence), before);
    print_message("robot 1 kept model %u after a corrupted blob; %zu transitions since\n", before,
                  tx.got.size() - seen);
}

// --dqn-initial network (DqnTrainingConfig.initial_model): every robot acts
// on its trainer's untrained network (blob 1) from its second iteration
// (the blob sent at tick 0 is committed at the controller's next step), so
// at most its first choice is random, and its transitions name model 1
// until the first trained blob; the default (random) acts on no model then.
static void test_with_an_initial_network_robots_act_on_it_from_the_start(void **state)
{
    (void)state;
    for (int initial = 0; initial < 2; ++initial) {
        SimConfig c = dqn_config("dqn", 60.0, 3, true);
        c.dqn.initial_model = initial != 0;
        Simulation s(c);
        Transitions tx;
        tx.robot = 1;
        s.add_observer(&tx);
        s.run();
        assert_true(tx.got.size() > 30u);
        for (int i = 0; i < s.robot_count(); ++i) {
            const nn_model_t *model = nullptr;
            const ctrl_dqn_counters_t *k = robot_dqn_counters(s.robot(i).firmware(), &model);
            assert_non_null(k);
            assert_int_equal(s.robot(i).trainer()->counters().steps, 0);  // fewer than 400 transitions
            if (initial != 0) {
                assert_int_equal(nn_model_sequence(model), 1);
                assert_true(k->random_choices <= 1u);
                assert_true(k->greedy_choices > 0u);
            } else {
                assert_int_equal(nn_model_sequence(model), 0);
                assert_int_equal(k->greedy_choices, 0);
            }
        }
        for (size_t i = 1; i < tx.got.size(); ++i)
            assert_int_equal(tx.got[i].model_sequence, initial != 0 ? 1 : 0);
    }
}

// Everything a robot reports, blobs' effects included, per seed.
struct Bytes final : RunObserver {
    std::vector<uint8_t> all;
    void on_telemetry(const Simulation &, int robot, uint8_t type, const uint8_t *b, size_t n) override
    {
        all.push_back(static_cast<uint8_t>(robot + 1));
        all.push_back(type);
        all.insert(all.end(), b, b + n);
    }
};

static void test_the_same_seed_gives_the_same_run(void **state)
{
    (void)state;
    for (const char *ctrl : { "dqn", "dqn:actions" }) {
        Bytes a, b;
        Simulation sa(dqn_config(ctrl, 700.0, 4, true));
        sa.add_observer(&a);
        sa.run();
        Simulation sb(dqn_config(ctrl, 700.0, 4, true));
        sb.add_observer(&b);
        sb.run();
        assert_true(a.all.size() > 1000u);
        assert_true(a.all == b.all);
        assert_true(sa.robot(0).trainer()->counters().blobs > 0u);
        assert_true(sa.robot(0).trainer()->counters().blobs == sb.robot(0).trainer()->counters().blobs);
    }
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_with_training_the_team_reward_rises_over_a_gaps_run),
        cmocka_unit_test(test_a_robot_given_a_corrupted_blob_keeps_acting_on_its_previous_model),
        cmocka_unit_test(test_the_same_seed_gives_the_same_run),
        cmocka_unit_test(test_with_an_initial_network_robots_act_on_it_from_the_start),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
