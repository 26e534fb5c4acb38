// Tests for tools/train/replay.hpp: Table 6.1's capacity bound (the
// 15,001st transition replaces the oldest, counted), batches of distinct
// stored indices only, a batch larger than the memory refused, and the
// same draws for the same seed.

#include <algorithm>
#include <stdexcept>

#include "replay.hpp"

// cmocka last: its fail() macro would break the C++ headers.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
extern "C" {
#include <cmocka.h>
}

using namespace swarmhh::train;

namespace {

Eigen::VectorXf vec(float v)
{
    return Eigen::VectorXf::Constant(13, v);
}

void test_capacity_bounds_the_memory_and_replaces_the_oldest(void **)
{
    Replay r(13, 15000);
    for (int i = 0; i < 15010; ++i) {
        r.push(vec(static_cast<float>(i)), i % 8, static_cast<float>(i), vec(static_cast<float>(i + 1)));
    }
    assert_int_equal(r.size(), 15000);
    assert_int_equal(r.capacity(), 15000);
    assert_int_equal(r.pushed(), 15010);
    assert_int_equal(r.replaced(), 10);
    float lowest = 1e9f;
    for (std::size_t i = 0; i < r.size(); ++i) {
        lowest = std::min(lowest, r.reward(i));
        assert_true(r.state(i)(0) == r.reward(i)); // each slot whole
        assert_true(r.next_state(i)(12) == r.reward(i) + 1.0f);
    }
    assert_true(lowest == 10.0f); // transitions 0 .. 9 are gone
}

void test_batches_are_distinct_stored_indices(void **)
{
    Replay r(13, 100);
    for (int i = 0; i < 40; ++i) {
        r.push(vec(0.0f), 0, static_cast<float>(i), vec(0.0f));
    }
    Rng rng(3);
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<std::size_t> idx = r.sample_indices(32, rng);
        assert_int_equal(idx.size(), 32);
        std::sort(idx.begin(), idx.end());
        assert_true(std::adjacent_find(idx.begin(), idx.end()) == idx.end());
        assert_true(idx.back() < 40);
    }
    bool threw = false;
    try {
        (void)r.sample_indices(41, rng);
    } catch (const std::invalid_argument &) {
        threw = true;
    }
    assert_true(threw);
    Rng a(9), b(9);
    assert_true(r.sample_indices(32, a) == r.sample_indices(32, b));
}

void test_a_wrong_state_size_is_refused(void **)
{
    Replay r(13, 10);
    bool threw = false;
    try {
        r.push(Eigen::VectorXf::Zero(12), 0, 0.0f, vec(0.0f));
    } catch (const std::invalid_argument &) {
        threw = true;
    }
    assert_true(threw);
    assert_int_equal(r.size(), 0);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_capacity_bounds_the_memory_and_replaces_the_oldest),
        cmocka_unit_test(test_batches_are_distinct_stored_indices),
        cmocka_unit_test(test_a_wrong_state_size_is_refused),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
