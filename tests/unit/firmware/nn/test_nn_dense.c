/* Tests for firmware/nn/nn_dense.c: requantisation against hand-computed
 * integers (exact, half-up rounding of ±.5, saturation at both ends,
 * ReLU), a layer against hand sums in both requantisation modes, padding
 * that never reaches a sum, and nn_dense_s8 equal to the plain-C path
 * (on the host they are the same path; the board image compares the DSP
 * path). Built against firmware/nn alone. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "nn_dense.h"

#define Q31_HALF (INT32_C(1) << 30) /* M = 2^30 with n = 31: a scale of 0.5 */

static void test_requantize_is_exact_when_the_scale_divides(void **state)
{
    (void)state;
    assert_int_equal(nn_requantize(100, Q31_HALF, 31u, false), 50);   /* 100 · 0.5 */
    assert_int_equal(nn_requantize(-100, Q31_HALF, 31u, false), -50);
    assert_int_equal(nn_requantize(0, Q31_HALF, 31u, false), 0);
    assert_int_equal(nn_requantize(77, Q31_HALF, 30u, false), 77);     /* scale 1 */
}

static void test_requantize_rounds_half_up(void **state)
{
    (void)state;
    /* 3 · 0.5 = 1.5 → 2; −3 · 0.5 = −1.5 → −1 (towards +∞, not away from 0) */
    assert_int_equal(nn_requantize(3, Q31_HALF, 31u, false), 2);
    assert_int_equal(nn_requantize(-3, Q31_HALF, 31u, false), -1);
    /* just below and above a half: 5 · 0.25 = 1.25 → 1; 7 · 0.25 = 1.75 → 2 */
    assert_int_equal(nn_requantize(5, Q31_HALF, 32u, false), 1);
    assert_int_equal(nn_requantize(7, Q31_HALF, 32u, false), 2);
    assert_int_equal(nn_requantize(-5, Q31_HALF, 32u, false), -1);
    assert_int_equal(nn_requantize(-7, Q31_HALF, 32u, false), -2);
    /* shift 1 (the smallest): 3 · 1 / 2 = 1.5 → 2 */
    assert_int_equal(nn_requantize(3, 1, 1u, false), 2);
}

static void test_requantize_saturates_and_relu_clamps_at_zero(void **state)
{
    (void)state;
    assert_int_equal(nn_requantize(128, Q31_HALF, 30u, false), 127);
    assert_int_equal(nn_requantize(-129, Q31_HALF, 30u, false), -128);
    assert_int_equal(nn_requantize(-128, Q31_HALF, 30u, false), -128);
    assert_int_equal(nn_requantize(INT32_C(1) << 30, INT32_MAX, 1u, false), 127);
    assert_int_equal(nn_requantize(-(INT32_C(1) << 30), INT32_MAX, 1u, false), -128);
    assert_int_equal(nn_requantize(-(INT32_C(1) << 30), INT32_MAX, 62u, false), 0); /* −0.5 + 2^−32 → 0 */
    assert_int_equal(nn_requantize(-1, Q31_HALF, 30u, true), 0);
    assert_int_equal(nn_requantize(-1000, Q31_HALF, 30u, true), 0);
    assert_int_equal(nn_requantize(1000, Q31_HALF, 30u, true), 127);
    assert_int_equal(nn_requantize(5, Q31_HALF, 30u, true), 5);
}

/* 3 inputs (stride 4), 2 outputs. */
static const int8_t k_weights[2 * 4] = { 1, 2, 3, 0, -1, -2, -3, 0 };
static const int32_t k_bias[2] = { 10, 0 };
static const int32_t k_mult_layer[1] = { Q31_HALF };
static const uint8_t k_shift_layer[1] = { 30u };           /* scale 1 */
static const int32_t k_mult_channel[2] = { Q31_HALF, Q31_HALF };
static const uint8_t k_shift_channel[2] = { 31u, 30u };    /* 0.5, 1 */

static nn_dense_t small_layer(bool per_channel, bool relu)
{
    return (nn_dense_t){ .n_in = 3u, .n_out = 2u, .stride = 4u, .per_channel = per_channel, .relu = relu,
                         .weights = k_weights, .bias = k_bias,
                         .multiplier = per_channel ? k_mult_channel : k_mult_layer,
                         .shift = per_channel ? k_shift_channel : k_shift_layer };
}

static void test_layer_matches_hand_sums(void **state)
{
    (void)state;
    /* acc0 = 10 + 4 + 10 + 18 = 42, acc1 = −4 − 10 − 18 = −32; the input's
     * padding byte (99) meets a zero weight */
    const int8_t in[4] = { 4, 5, 6, 99 };
    int8_t out[2];
    nn_dense_t l = small_layer(false, false);
    nn_dense_s8(&l, in, out);
    assert_int_equal(out[0], 42);
    assert_int_equal(out[1], -32);
    l = small_layer(false, true);
    nn_dense_s8(&l, in, out);
    assert_int_equal(out[0], 42);
    assert_int_equal(out[1], 0);
    /* per channel: 42 · 0.5 = 21, −32 · 1 */
    l = small_layer(true, false);
    nn_dense_s8(&l, in, out);
    assert_int_equal(out[0], 21);
    assert_int_equal(out[1], -32);
}

static void test_extreme_products_accumulate_exactly(void **state)
{
    (void)state;
    /* 256 inputs of −128 against weights −128: 256 · 16384 = 2^22, plus the
     * largest bias 2^30, scaled by 2^−24: (2^30 + 2^22) / 2^24 = 64.25 → 64 */
    static int8_t w[NN_WIDTH_MAX];
    static int8_t in[NN_WIDTH_MAX];
    memset(w, -128, sizeof w);
    memset(in, -128, sizeof in);
    const int32_t bias[1] = { NN_BIAS_MAX };
    const int32_t mult[1] = { Q31_HALF };
    const uint8_t shift[1] = { 54u };
    const nn_dense_t l = { .n_in = NN_WIDTH_MAX, .n_out = 1u, .stride = NN_WIDTH_MAX, .per_channel = false,
                           .relu = false, .weights = w, .bias = bias, .multiplier = mult, .shift = shift };
    int8_t out[1];
    nn_dense_s8(&l, in, out);
    assert_int_equal(out[0], 64);
    nn_dense_s8_portable(&l, in, out);
    assert_int_equal(out[0], 64);
}

static void test_selected_path_equals_the_plain_c_path(void **state)
{
    (void)state;
    enum { NI = 13, NO = 9, STRIDE = 16 };
    int8_t w[NO * STRIDE] = { 0 };
    int32_t bias[NO];
    int32_t mult[NO];
    uint8_t shift[NO];
    uint32_t x = 12345u;
    for (int trial = 0; trial < 200; ++trial) {
        for (int o = 0; o < NO; ++o) {
            for (int i = 0; i < NI; ++i) {
                x = x * 1664525u + 1013904223u;
                w[nn_dense_weight_offset(STRIDE, NO, (size_t)o, (size_t)i)] = (int8_t)(x >> 24);
            }
            x = x * 1664525u + 1013904223u;
            bias[o] = (int32_t)(x >> 16) - 32768;
            mult[o] = (int32_t)((1u << 30) | (x & 0x3FFFFFFFu));
            shift[o] = (uint8_t)(30u + x % 12u);
        }
        int8_t in[STRIDE];
        for (int i = 0; i < STRIDE; ++i) {
            x = x * 1664525u + 1013904223u;
            in[i] = (int8_t)(x >> 24);
        }
        const nn_dense_t l = { .n_in = NI, .n_out = NO, .stride = STRIDE, .per_channel = (trial % 2) != 0,
                               .relu = (trial % 3) != 0, .weights = w, .bias = bias, .multiplier = mult,
                               .shift = shift };
        int8_t a[NO];
        int8_t b[NO];
        nn_dense_s8(&l, in, a);
        nn_dense_s8_portable(&l, in, b);
        assert_memory_equal(a, b, sizeof a);
    }
    assert_string_equal(nn_dense_path(), "c"); /* the host has no DSP extension */
}

static void test_weight_layout_interleaves_blocks_of_four_rows(void **state)
{
    (void)state;
    /* stride 16, 9 rows: rows 0 .. 7 in two interleaved blocks, row 8 alone */
    assert_int_equal(nn_dense_weight_offset(16u, 9u, 0u, 0u), 0u);
    assert_int_equal(nn_dense_weight_offset(16u, 9u, 1u, 0u), 4u);   /* row 1's first word beside row 0's */
    assert_int_equal(nn_dense_weight_offset(16u, 9u, 0u, 4u), 16u);  /* row 0's second word after the four firsts */
    assert_int_equal(nn_dense_weight_offset(16u, 9u, 1u, 13u), 53u); /* 16·3 + 4·1 + 1 */
    assert_int_equal(nn_dense_weight_offset(16u, 9u, 5u, 0u), 68u);  /* block 1 starts at 4·16 */
    assert_int_equal(nn_dense_weight_offset(16u, 9u, 7u, 15u), 127u);
    assert_int_equal(nn_dense_weight_offset(16u, 9u, 8u, 2u), 130u); /* the last row: row-major */
    assert_int_equal(nn_dense_weight_offset(4u, 3u, 2u, 1u), 9u);    /* fewer than 4 rows: row-major */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_requantize_is_exact_when_the_scale_divides),
        cmocka_unit_test(test_requantize_rounds_half_up),
        cmocka_unit_test(test_requantize_saturates_and_relu_clamps_at_zero),
        cmocka_unit_test(test_layer_matches_hand_sums),
        cmocka_unit_test(test_extreme_products_accumulate_exactly),
        cmocka_unit_test(test_selected_path_equals_the_plain_c_path),
        cmocka_unit_test(test_weight_layout_interleaves_blocks_of_four_rows),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
