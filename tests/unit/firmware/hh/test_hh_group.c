/* Tests for firmware/hh/hh_group.c: Eq. 4.6 acceptance at its edges, and
 * Eq. 4.7 MAX-SUM against Eq. 4.8 MAX-MIN on a matrix where they disagree.
 * Built against firmware/hh alone (the domain barrier, DESIGN.md invariant 1). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>

#include "hh_group.h"

static void test_half_of_the_replies_accepting_passes_at_delta_one_half(void **state)
{
    (void)state;
    assert_true(hh_group_accepts(2, 4, 0.5f));   /* exactly half: ≥ */
    assert_true(hh_group_accepts(3, 4, 0.5f));
    assert_true(hh_group_accepts(4, 4, 0.5f));
    assert_true(hh_group_accepts(1, 1, 0.5f));
}

static void test_one_accept_among_many_rejects_fails(void **state)
{
    (void)state;
    /* The literal Σ d_n ≥ 0.5 would pass these; δ is a fraction of N. */
    assert_false(hh_group_accepts(1, 4, 0.5f));
    assert_false(hh_group_accepts(1, 3, 0.5f));
    assert_false(hh_group_accepts(9, 19, 0.5f));
    assert_true(hh_group_accepts(10, 19, 0.5f));
    assert_false(hh_group_accepts(0, 1, 0.5f));
}

static void test_no_replies_accepts_so_a_lone_robot_decides(void **state)
{
    (void)state;
    assert_true(hh_group_accepts(0, 0, 0.5f));
    assert_true(hh_group_accepts(0, 0, 1.0f));
}

static void test_delta_bounds_and_impossible_counts(void **state)
{
    (void)state;
    assert_true(hh_group_accepts(0, 5, 0.0f));   /* δ = 0: always */
    assert_false(hh_group_accepts(4, 5, 1.0f));  /* δ = 1: unanimity */
    assert_true(hh_group_accepts(5, 5, 1.0f));
    assert_false(hh_group_accepts(7, 3, 1.1f));  /* clamped to 3 of 3 < 3.3 */
    assert_true(hh_group_accepts(7, 3, 1.0f));
}

/* Rows are robots, columns heuristics:
 *            h0    h1    h2
 *   robot 0  10     5     1
 *   robot 1   1     5     2
 *   robot 2   9     4     3
 * sums 20, 14, 6 → MAX-SUM picks h0; minima 1, 4, 1 → MAX-MIN picks h1. */
static const float matrix[3][4] = { /* stride 4: the last column is padding */
    { 10.0f, 5.0f, 1.0f, 99.0f },
    { 1.0f, 5.0f, 2.0f, 99.0f },
    { 9.0f, 4.0f, 3.0f, 99.0f },
};

static void test_max_sum_picks_the_largest_column_sum(void **state)
{
    (void)state;
    assert_int_equal(hh_group_max_sum(&matrix[0][0], 3, 3, 4, false, 0u), 0);
    assert_int_equal(hh_group_max_sum(&matrix[0][0], 3, 4, 4, false, 0u), 3); /* padding counted only if asked */
}

static void test_max_min_picks_the_largest_column_minimum(void **state)
{
    (void)state;
    assert_int_equal(hh_group_max_min(&matrix[0][0], 3, 3, 4, false, 0u), 1);
}

static void test_one_row_reduces_both_to_argmax(void **state)
{
    (void)state;
    const float row[4] = { 0.1f, 0.7f, 0.3f, 0.7f };
    assert_int_equal(hh_group_max_sum(row, 1, 4, 4, false, 0u), 1); /* tie → lower index */
    assert_int_equal(hh_group_max_min(row, 1, 4, 4, false, 0u), 1);
}

static void test_ties_and_empty_inputs_give_the_lowest_index(void **state)
{
    (void)state;
    const float flat[2][3] = { { 1.0f, 1.0f, 1.0f }, { 1.0f, 1.0f, 1.0f } };
    assert_int_equal(hh_group_max_sum(&flat[0][0], 2, 3, 3, false, 0u), 0);
    assert_int_equal(hh_group_max_min(&flat[0][0], 2, 3, 3, false, 0u), 0);
    assert_int_equal(hh_group_max_sum(&flat[0][0], 0, 3, 3, false, 0u), 0);
    assert_int_equal(hh_group_max_min(&flat[0][0], 2, 0, 3, false, 0u), 0);
}

static void test_a_nan_column_never_wins(void **state)
{
    (void)state;
    const float m[2][3] = { { NAN, 1.0f, 2.0f }, { 5.0f, 1.0f, NAN } };
    assert_int_equal(hh_group_max_sum(&m[0][0], 2, 3, 3, false, 0u), 1);
    assert_int_equal(hh_group_max_min(&m[0][0], 2, 3, 3, false, 0u), 1);
}

/* v2 (random_ties): a tie goes to each tied column about equally often, for
 * MAX-SUM and MAX-MIN; v1 (without): the lowest index, whatever the word. */
static void test_ties_are_broken_at_random_when_asked(void **state)
{
    (void)state;
    const float m[2][4] = { { 1.0f, 3.0f, 0.0f, 2.0f }, { 1.0f, 1.0f, 0.5f, 2.0f } }; /* sums 2 4 .5 4; mins 1 1 0 2 */
    const float u[2][4] = { { 9.0f, 9.0f, 9.0f, 9.0f }, { 9.0f, 9.0f, 9.0f, 9.0f } };
    uint32_t w = 77u;
    unsigned sum1 = 0u, sum3 = 0u, all[4] = { 0 };
    const unsigned n = 4000u;
    for (unsigned i = 0; i < n; ++i) {
        w ^= w << 13; w ^= w >> 17; w ^= w << 5;
        const uint8_t c = hh_group_max_sum(&m[0][0], 2, 4, 4, true, w);
        sum1 += c == 1u;
        sum3 += c == 3u;
        all[hh_group_max_min(&u[0][0], 2, 4, 4, true, w)]++;
        assert_int_equal(hh_group_max_min(&m[0][0], 2, 4, 4, true, w), 3); /* no tie: the max */
        assert_int_equal(hh_group_max_sum(&m[0][0], 2, 4, 4, false, w), 1);
        assert_int_equal(hh_group_max_min(&u[0][0], 2, 4, 4, false, w), 0);
    }
    assert_int_equal(sum1 + sum3, n);
    assert_true(sum1 > 1850u && sum1 < 2150u); /* 4.7 σ of Binomial(4000, 1/2) */
    for (unsigned c = 0; c < 4u; ++c) {
        assert_true(all[c] > 880u && all[c] < 1120u); /* 4.4 σ of Binomial(4000, 1/4) */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ties_are_broken_at_random_when_asked),
        cmocka_unit_test(test_half_of_the_replies_accepting_passes_at_delta_one_half),
        cmocka_unit_test(test_one_accept_among_many_rejects_fails),
        cmocka_unit_test(test_no_replies_accepts_so_a_lone_robot_decides),
        cmocka_unit_test(test_delta_bounds_and_impossible_counts),
        cmocka_unit_test(test_max_sum_picks_the_largest_column_sum),
        cmocka_unit_test(test_max_min_picks_the_largest_column_minimum),
        cmocka_unit_test(test_one_row_reduces_both_to_argmax),
        cmocka_unit_test(test_ties_and_empty_inputs_give_the_lowest_index),
        cmocka_unit_test(test_a_nan_column_never_wins),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
