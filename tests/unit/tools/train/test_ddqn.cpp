// Tests for tools/train/ddqn.cpp: Eq. 6.4's target against a hand-computed
// example (and unlike the plain max target, so the test tells the
// readings apart), Table 6.1's defaults, no step before 400 stored
// transitions, the target network's copy period, the same weights bit for
// bit for the same seed, and a toy problem learnt.

#include <cmath>
#include <cstring>

#include "ddqn.hpp"

// cmocka last: its fail() macro would break the C++ headers.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
extern "C" {
#include <cmocka.h>
}

using namespace swarmhh::train;

namespace {

void test_target_selects_with_online_and_evaluates_with_target(void **)
{
    // 3 heuristics (rows) × 2 transitions (columns).
    Eigen::MatrixXf online(3, 2), target(3, 2);
    online << 1.0f, 4.0f,  //
        2.0f, 4.0f,        //
        0.5f, -1.0f;
    target << 5.0f, 7.0f,  //
        3.0f, 9.0f,        //
        8.0f, 1.0f;
    Eigen::VectorXf r(2);
    r << 1.0f, -0.5f;
    const Eigen::VectorXf y = ddqn_targets(online, target, r, 0.99f);
    // transition 0: argmax_h online = 1 (2.0) → y = 1 + 0.99 · 3 = 3.97
    // transition 1: online ties 4.0 at h = 0 and 1 → the lowest, 0 → y = −0.5 + 0.99 · 7 = 6.43
    assert_true(std::fabs(y(0) - 3.97f) < 1e-6f);
    assert_true(std::fabs(y(1) - 6.43f) < 1e-6f);
    // DQN's max over the target network (Eq. 6.2's reading) would give 8.92 and 8.41.
    assert_true(std::fabs(y(0) - (1.0f + 0.99f * 8.0f)) > 1.0f);
    assert_true(std::fabs(y(1) - (-0.5f + 0.99f * 9.0f)) > 1.0f);
}

void test_defaults_are_table_6_1_and_fig_6_1(void **)
{
    const DdqnConfig c = ddqn_default_config();
    assert_true(c.sizes == std::vector<int>({ 13, 64, 64, 64, 64, 8 }));
    assert_true(c.gamma == 0.99f);
    assert_int_equal(c.batch, 32);
    assert_int_equal(c.replay_capacity, 15000);
    assert_int_equal(c.min_replay, 400);
    assert_true(c.adam.alpha == 0.001);
}

Eigen::VectorXf bits(uint32_t s, int n)
{
    Eigen::VectorXf v(n);
    for (int i = 0; i < n; ++i) v(i) = ((s >> i) & 1u) != 0 ? 1.0f : 0.0f;
    return v;
}

DdqnConfig small_config(uint64_t seed)
{
    DdqnConfig c = ddqn_default_config();
    c.sizes = { 13, 16, 8 };
    c.seed = seed;
    return c;
}

// A toy problem: reward 1 for heuristic (s & 7), 0 otherwise.
void feed(DdqnTrainer &t, int n, uint32_t salt)
{
    Rng rng(salt);
    for (int i = 0; i < n; ++i) {
        const auto s = static_cast<uint32_t>(rng.below(8192));
        const auto a = static_cast<int>(rng.below(8));
        const auto s2 = static_cast<uint32_t>(rng.below(8192));
        t.observe(bits(s, 13), a, a == static_cast<int>(s & 7u) ? 1.0f : 0.0f, bits(s2, 13));
    }
}

void test_no_step_before_400_transitions(void **)
{
    DdqnTrainer t(small_config(1));
    feed(t, 399, 5);
    const Eigen::MatrixXf w = t.online().weight(0);
    assert_false(t.train_step());
    assert_true(t.online().weight(0) == w);
    assert_int_equal(t.steps(), 0);
    feed(t, 1, 6);
    assert_true(t.train_step());
    assert_true(t.online().weight(0) != w);
    assert_int_equal(t.steps(), 1);
}

void test_target_network_is_copied_every_period(void **)
{
    DdqnConfig c = small_config(2);
    c.target_period = 10;
    DdqnTrainer t(c);
    feed(t, 400, 7);
    const Eigen::MatrixXf start = t.target().weight(0);
    assert_true(t.online().weight(0) == start);
    for (int i = 0; i < 9; ++i) assert_true(t.train_step());
    assert_true(t.target().weight(0) == start);
    assert_true(t.online().weight(0) != start);
    assert_true(t.train_step());
    assert_true(t.target().weight(0) == t.online().weight(0));
    assert_true(t.target().bias(1) == t.online().bias(1));
}

void test_the_same_seed_gives_the_same_weights(void **)
{
    DdqnTrainer a(small_config(11)), b(small_config(11)), c(small_config(12));
    feed(a, 500, 3);
    feed(b, 500, 3);
    feed(c, 500, 3);
    for (int i = 0; i < 50; ++i) {
        a.train_step();
        b.train_step();
        c.train_step();
    }
    for (int l = 0; l < a.online().layers(); ++l) {
        const auto &wa = a.online().weight(l);
        const auto &wb = b.online().weight(l);
        assert_memory_equal(wa.data(), wb.data(), sizeof(float) * static_cast<std::size_t>(wa.size()));
    }
    assert_true(a.online().weight(0) != c.online().weight(0));
}

void test_a_toy_problem_is_learnt(void **)
{
    DdqnConfig c = small_config(4);
    c.gamma = 0.0f; // a bandit per state: Q(s, h) → E[r]
    c.adam.alpha = 0.01;
    DdqnTrainer t(c);
    feed(t, 4000, 8);
    for (int i = 0; i < 2000; ++i) t.train_step();
    int right = 0;
    for (uint32_t s = 0; s < 8192; s += 37) {
        const Eigen::MatrixXf q = t.online().predict(bits(s, 13));
        Eigen::Index best = 0;
        q.col(0).maxCoeff(&best);
        right += best == static_cast<Eigen::Index>(s & 7u) ? 1 : 0;
    }
    const int total = (8192 + 36) / 37;
    print_message("toy problem: %d of %d states pick the rewarded heuristic, loss %.4f\n", right, total,
                  static_cast<double>(t.last_loss()));
    assert_true(right > total * 9 / 10);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_target_selects_with_online_and_evaluates_with_target),
        cmocka_unit_test(test_defaults_are_table_6_1_and_fig_6_1),
        cmocka_unit_test(test_no_step_before_400_transitions),
        cmocka_unit_test(test_target_network_is_copied_every_period),
        cmocka_unit_test(test_the_same_seed_gives_the_same_weights),
        cmocka_unit_test(test_a_toy_problem_is_learnt),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
