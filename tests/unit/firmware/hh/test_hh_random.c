/* Tests for firmware/hh/hh_random.c: uniform indices, by hand and by count.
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_word_maps_to_its_share_of_the_range),
        cmocka_unit_test(test_selection_frequencies_are_uniform),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
