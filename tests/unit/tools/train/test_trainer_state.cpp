// Tests for tools/train/trainer_state.cpp: a trainer saved and loaded into
// a fresh one continues exactly as the original (same networks, Adam
// moments and steps, so the next gradient step from the same batch gives
// the same weights); and every rejection class leaves the trainer as it was:
// short, magic, version, a shape that differs from the run's, length, CRC,
// a non-finite parameter.
#include <cstring>
#include <stdexcept>
#include <string>

#include "ddqn.hpp"
#include "trainer_state.hpp"

extern "C" {
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>

#include <cmocka.h>
}

extern "C" {
#include "hh_policy.h"
}

using namespace swarmhh::train;

namespace {

DdqnConfig small(uint64_t seed)
{
    DdqnConfig c = ddqn_default_config();
    c.sizes = { 13, 16, 8 };
    c.min_replay = 40;
    c.seed = seed;
    return c;
}

void feed(DdqnTrainer &t, int n, uint32_t x)
{
    for (int i = 0; i < n; ++i) {
        x = x * 1664525u + 1013904223u;
        Eigen::VectorXf s = Eigen::VectorXf::Zero(13), s2 = Eigen::VectorXf::Zero(13);
        s((x >> 8) % 13) = 1.0f;
        s2((x >> 16) % 13) = 1.0f;
        t.observe(s, static_cast<int>((x >> 4) % 8), static_cast<float>((x >> 20) % 7) * 0.1f, s2);
        (void)t.train_step();
    }
}

std::string load_error(DdqnTrainer &t, const std::vector<uint8_t> &bytes)
{
    uint32_t seq = 0;
    try {
        load_trainer_state(t, bytes, &seq);
    } catch (const std::invalid_argument &e) {
        return e.what();
    }
    return "";
}

void reseal(std::vector<uint8_t> &b)
{
    const uint32_t crc = hh_policy_crc32(b.data(), b.size() - 4);
    for (int i = 0; i < 4; ++i) b[b.size() - 4 + static_cast<size_t>(i)] = static_cast<uint8_t>(crc >> (8 * i));
}

}  // namespace

static void test_a_loaded_trainer_holds_what_was_saved(void **)
{
    DdqnTrainer a(small(3));
    feed(a, 120, 7u);
    const std::vector<uint8_t> bytes = save_trainer_state(a, 17u);
    DdqnTrainer b(small(99));  // other initial weights
    uint32_t seq = 0;
    load_trainer_state(b, bytes, &seq);
    assert_int_equal(seq, 17);
    assert_int_equal(b.steps(), a.steps());
    assert_int_equal(b.adam().steps(), a.adam().steps());
    for (int l = 0; l < a.online().layers(); ++l) {
        assert_true(b.online().weight(l) == a.online().weight(l));
        assert_true(b.online().bias(l) == a.online().bias(l));
        assert_true(b.target().weight(l) == a.target().weight(l));
        assert_true(b.adam().m_weight(l) == a.adam().m_weight(l));
        assert_true(b.adam().v_bias(l) == a.adam().v_bias(l));
    }
    assert_true(save_trainer_state(b, 17u) == bytes);
}

static void test_every_rejection_names_the_problem_and_changes_nothing(void **)
{
    DdqnTrainer a(small(3));
    feed(a, 60, 5u);
    const std::vector<uint8_t> good = save_trainer_state(a, 2u);
    DdqnTrainer b(small(4));
    const std::vector<uint8_t> before = save_trainer_state(b, 2u);

    std::vector<uint8_t> x(good.begin(), good.begin() + 10);
    assert_true(load_error(b, x).find("too short") != std::string::npos);
    x = good;
    x[0] = 'X';
    assert_true(load_error(b, x).find("magic") != std::string::npos);
    x = good;
    x[8] = 2;
    assert_true(load_error(b, x).find("version 2") != std::string::npos);
    DdqnTrainer other(DdqnConfig{ small(1) });
    DdqnConfig wide = small(1);
    wide.sizes = { 13, 32, 8 };
    DdqnTrainer w(wide);
    assert_true(load_error(w, good).find("network 13-16-8 differs from the run's 13-32-8") != std::string::npos);
    x = good;
    x.resize(x.size() - 40);
    assert_true(load_error(b, x).find("length") != std::string::npos);
    x = good;
    x[x.size() / 2] ^= 0x04u;
    assert_true(load_error(b, x).find("CRC mismatch") != std::string::npos);
    x = good;
    const float nan = std::nanf("");
    std::memcpy(x.data() + x.size() - 8, &nan, 4);  // the last Adam moment
    reseal(x);
    assert_true(load_error(b, x).find("not finite") != std::string::npos);
    assert_true(save_trainer_state(b, 2u) == before);  // b untouched by every refusal
}

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_loaded_trainer_holds_what_was_saved),
        cmocka_unit_test(test_every_rejection_names_the_problem_and_changes_nothing),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
