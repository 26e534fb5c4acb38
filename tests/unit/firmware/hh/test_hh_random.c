/* Tests for firmware/hh/hh_random.c: uniform indices, by hand and by count,
 * and the word mixer.
 * Built against firmware/hh alone: no HAL or behaviour header is reachable
 * (the domain barrier, DESIGN.md invariant 1). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "hh_random.h"

static void test_word_maps_to_its_share_of_the_range(void **state)
{
    (void)state;
    assert_int_equal(hh_random_select(0u, 9), 0);
    assert_int_equal(hh_random_select(0xFFFFFFFFu, 9), 8);
    assert_int_equal(hh_random_select(0x80000000u, 8), 4);   /* half-way → 8/2 */
    assert_int_equal(hh_random_select(0x7FFFFFFFu, 8), 3);
    assert_int_equal(hh_random_select(0x12345678u, 1), 0);
}

static void test_selection_frequencies_are_uniform(void **state)
{
    (void)state;
    /* 90000 draws from an LCG over 9 heuristics: each expected 10000, sd
     * sqrt(90000·(1/9)(8/9)) = 94.3; allow 5 sd. */
    unsigned counts[9] = { 0 };
    uint32_t x = 12345u;
    for (int i = 0; i < 90000; ++i) {
        x = x * 1664525u + 1013904223u; /* Numerical Recipes LCG */
        counts[hh_random_select(x, 9)]++;
    }
    for (int k = 0; k < 9; ++k) {
        assert_in_range(counts[k], 10000 - 472, 10000 + 472);
    }
}

static void test_mix_is_lowbias32(void **state)
{
    (void)state;
    /* Values of lowbias32 (x ^= x>>16; x *= 0x7FEB352D; x ^= x>>15;
     * x *= 0x846CA68B; x ^= x>>16) worked out off-line. */
    assert_int_equal(hh_random_mix(0u), 0u);
    assert_int_equal(hh_random_mix(1u), 0x688990C0u);
    assert_int_equal(hh_random_mix(0x12345678u), 0xF5E71C96u);
}

static void test_mixed_consecutive_words_select_uniformly(void **state)
{
    (void)state;
    /* Words 0, 1, 2, ... are anything but random; mixed, they select each
     * of 9 indices 10000 ± 5 sd times (sd 94.3, as above). */
    unsigned counts[9] = { 0 };
    for (uint32_t w = 0; w < 90000u; ++w) {
        counts[hh_random_select(hh_random_mix(w), 9)]++;
    }
    for (int k = 0; k < 9; ++k) {
        assert_in_range(counts[k], 10000 - 472, 10000 + 472);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_word_maps_to_its_share_of_the_range),
        cmocka_unit_test(test_selection_frequencies_are_uniform),
        cmocka_unit_test(test_mix_is_lowbias32),
        cmocka_unit_test(test_mixed_consecutive_words_select_uniformly),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
