/* Tests for firmware/nn/nn_net.c: a two-layer network against hand
 * integers (ReLU on the hidden layer only), the scratch it asks for and
 * refuses below, argmax's lowest-index tie rule, and the bit-vector input.
 * Built against firmware/nn alone. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "nn_net.h"

#define SCALE_ONE_M (INT32_C(1) << 30)
#define SCALE_ONE_N 30u

/* 2 inputs → 3 hidden (ReLU) → 2 outputs, every scale 1. */
static const int8_t k_w0[3 * 4] = { 1, 1, 0, 0, 1, -1, 0, 0, -1, -1, 0, 0 };
static const int32_t k_b0[3] = { 0, 0, 5 };
static const int8_t k_w1[2 * 4] = { 1, 2, 3, 0, -1, 0, 1, 0 };
static const int32_t k_b1[2] = { -1, 0 };
static const int32_t k_m[1] = { SCALE_ONE_M };
static const uint8_t k_n[1] = { SCALE_ONE_N };

static nn_net_t hand_net(void)
{
    nn_net_t net = { .layers = 2u };
    net.layer[0] = (nn_dense_t){ .n_in = 2u, .n_out = 3u, .stride = 4u, .relu = true, .weights = k_w0,
                                 .bias = k_b0, .multiplier = k_m, .shift = k_n };
    net.layer[1] = (nn_dense_t){ .n_in = 3u, .n_out = 2u, .stride = 4u, .relu = false, .weights = k_w1,
                                 .bias = k_b1, .multiplier = k_m, .shift = k_n };
    return net;
}

static void test_two_layers_match_hand_integers(void **state)
{
    (void)state;
    const nn_net_t net = hand_net();
    int8_t scratch[NN_SCRATCH_BYTES(3)];
    memset(scratch, 0x5A, sizeof scratch); /* stale contents must not matter */
    /* in (3, 7): hidden = relu(10, −4, −5) = (10, 0, 0); out = (10 − 1, −10) */
    const int8_t in[2] = { 3, 7 };
    int8_t out[2];
    assert_true(nn_net_forward(&net, in, out, scratch, sizeof scratch));
    assert_int_equal(out[0], 9);
    assert_int_equal(out[1], -10);
    /* in (−3, −1): hidden = relu(−4, −2, 9) = (0, 0, 9); out = (27 − 1, 9) */
    const int8_t in2[2] = { -3, -1 };
    assert_true(nn_net_forward(&net, in2, out, scratch, sizeof scratch));
    assert_int_equal(out[0], 26);
    assert_int_equal(out[1], 9);
}

static void test_forward_refuses_too_little_scratch(void **state)
{
    (void)state;
    const nn_net_t net = hand_net();
    assert_int_equal(nn_net_scratch_bytes(&net), 8u);
    assert_int_equal(nn_net_inputs(&net), 2u);
    assert_int_equal(nn_net_outputs(&net), 2u);
    int8_t scratch[8];
    const int8_t in[2] = { 1, 1 };
    int8_t out[2] = { 42, 42 };
    assert_false(nn_net_forward(&net, in, out, scratch, 7u));
    assert_int_equal(out[0], 42);
    const nn_net_t empty = { .layers = 0u };
    assert_false(nn_net_forward(&empty, in, out, scratch, sizeof scratch));
    assert_int_equal(nn_net_outputs(&empty), 0u);
}

static void test_argmax_takes_the_lowest_index_among_equals(void **state)
{
    (void)state;
    const int8_t q[5] = { -3, 7, 2, 7, -128 };
    assert_int_equal(nn_argmax_s8(q, 5u), 1u);
    const int8_t flat[3] = { -128, -128, -128 };
    assert_int_equal(nn_argmax_s8(flat, 3u), 0u);
    assert_int_equal(nn_argmax_s8(q, 0u), 0u);
}

static void test_input_from_bits_puts_bit_zero_first(void **state)
{
    (void)state;
    int8_t v[13];
    nn_input_from_bits(0x1005u, 13u, 127, v); /* bits 0, 2, 12 */
    const int8_t expect[13] = { 127, 0, 127, 0, 0, 0, 0, 0, 0, 0, 0, 0, 127 };
    assert_memory_equal(v, expect, sizeof v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_two_layers_match_hand_integers),
        cmocka_unit_test(test_forward_refuses_too_little_scratch),
        cmocka_unit_test(test_argmax_takes_the_lowest_index_among_equals),
        cmocka_unit_test(test_input_from_bits_puts_bit_zero_first),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
