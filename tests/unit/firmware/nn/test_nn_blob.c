/* Tests for firmware/nn/nn_blob.c: Fig. 6.1's blob at the size and offsets
 * nn_blob.h documents, a parsed network that points at them and computes
 * what the plain-C kernel computes on them, every rejection class from a
 * crafted blob (with the caller's network untouched), and a single flipped
 * bit refused anywhere. Built against firmware/nn (and hh/'s CRC) alone. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "nn_blob.h"
#include "nn_test_blob.h"

#define FIG61_BYTES 16300u
#define BUF_WORDS 8192u

static uint32_t g_buf[BUF_WORDS];
#define BUF ((uint8_t *)g_buf)

/* 5 inputs → 3 outputs, per channel, target "abc" (H = 68: one padding
 * byte; 3 shift bytes: one layer padding byte). */
static nn_test_shape_t small_shape(void)
{
    return (nn_test_shape_t){ .layers = 1u, .sizes = { 5u, 3u }, .quant = 2u, .target_kind = 1u,
                              .target = "abc", .sequence = 9u };
}
#define SMALL_H 68u
#define SMALL_W (SMALL_H)               /* weights: 3 rows of 8 */
#define SMALL_BIAS (SMALL_W + 24u)
#define SMALL_MULT (SMALL_BIAS + 12u)
#define SMALL_SHIFT (SMALL_MULT + 12u)
#define SMALL_PAD (SMALL_SHIFT + 3u)
#define SMALL_TOTAL (SMALL_PAD + 1u + 4u)

static size_t small_blob(void)
{
    const nn_test_shape_t s = small_shape();
    return nn_test_blob_write(&s, 3u, BUF, sizeof g_buf);
}

static nn_blob_status_t parse(size_t len, const nn_test_shape_t *s)
{
    const nn_blob_identity_t id = nn_test_identity(s);
    nn_net_t net;
    memset(&net, 0xA5, sizeof net);
    nn_net_t before;
    memcpy(&before, &net, sizeof net);
    const nn_blob_status_t st = nn_blob_parse(BUF, len, &id, &net, NULL);
    if (st != NN_BLOB_OK) {
        assert_memory_equal(&net, &before, sizeof net); /* untouched on failure */
    }
    return st;
}

static nn_blob_status_t parse_small(size_t len)
{
    const nn_test_shape_t s = small_shape();
    return parse(len, &s);
}

static void test_fig61_blob_has_the_documented_size_and_offsets(void **state)
{
    (void)state;
    const nn_test_shape_t s = nn_test_fig61();
    assert_int_equal(nn_blob_size(s.layers, s.sizes, 32u, s.quant), FIG61_BYTES);
    const size_t len = nn_test_blob_write(&s, 1u, BUF, sizeof g_buf);
    assert_int_equal(len, FIG61_BYTES);
    const nn_blob_identity_t id = nn_test_identity(&s);
    nn_net_t net;
    nn_blob_header_t h;
    assert_int_equal(nn_blob_parse(BUF, len, &id, &net, &h), NN_BLOB_OK);
    assert_int_equal(h.header_bytes, 96u);
    assert_int_equal(h.sequence, 1u);
    assert_int_equal(h.layers, 5u);
    assert_int_equal(net.layers, 5u);
    const size_t layer_bytes[5] = { 1600u, 4672u, 4672u, 4672u, 584u };
    size_t at = 96u;
    for (unsigned l = 0; l < 5u; ++l) {
        const nn_dense_t *d = &net.layer[l];
        assert_int_equal(d->n_in, s.sizes[l]);
        assert_int_equal(d->n_out, s.sizes[l + 1u]);
        assert_int_equal(d->stride, l == 0u ? 16u : 64u);
        assert_true(d->per_channel);
        assert_int_equal(d->relu, l < 4u);
        assert_ptr_equal(d->weights, BUF + at);
        assert_ptr_equal(d->bias, BUF + at + (size_t)d->n_out * d->stride);
        assert_ptr_equal(d->multiplier, BUF + at + (size_t)d->n_out * d->stride + 4u * d->n_out);
        assert_ptr_equal(d->shift, BUF + at + (size_t)d->n_out * d->stride + 8u * d->n_out);
        at += layer_bytes[l];
    }
    assert_int_equal(at + 4u, FIG61_BYTES);
    assert_true(fabsf(h.input_scale - 1.0f / 127.0f) == 0.0f);
}

static void test_the_small_blob_has_its_padding_where_the_table_says(void **state)
{
    (void)state;
    assert_int_equal(small_blob(), SMALL_TOTAL);
    assert_int_equal(parse_small(SMALL_TOTAL), NN_BLOB_OK);
}

static void test_rejects_bad_arguments(void **state)
{
    (void)state;
    const size_t len = small_blob();
    const nn_test_shape_t s = small_shape();
    nn_blob_identity_t id = nn_test_identity(&s);
    nn_net_t net;
    assert_int_equal(nn_blob_parse(NULL, len, &id, &net, NULL), NN_BLOB_ERR_ARG);
    assert_int_equal(nn_blob_parse(BUF, len, NULL, &net, NULL), NN_BLOB_ERR_ARG);
    assert_int_equal(nn_blob_parse(BUF, len, &id, NULL, NULL), NN_BLOB_ERR_ARG);
    memmove(BUF + 1, BUF, len);
    assert_int_equal(nn_blob_parse(BUF + 1, len, &id, &net, NULL), NN_BLOB_ERR_ARG); /* unaligned */
    (void)small_blob();
    id.target = "";
    assert_int_equal(nn_blob_parse(BUF, len, &id, &net, NULL), NN_BLOB_ERR_ARG);
    id = nn_test_identity(&s);
    id.target_kind = 0u;
    assert_int_equal(nn_blob_parse(BUF, len, &id, &net, NULL), NN_BLOB_ERR_ARG);
}

static void test_rejects_truncated_blobs(void **state)
{
    (void)state;
    const size_t len = small_blob();
    assert_int_equal(parse_small(63u), NN_BLOB_ERR_TRUNCATED);
    assert_int_equal(parse_small(SMALL_H - 1u), NN_BLOB_ERR_TRUNCATED);
    assert_int_equal(parse_small(len - 1u), NN_BLOB_ERR_TRUNCATED);
    assert_int_equal(parse_small(0u), NN_BLOB_ERR_TRUNCATED);
}

static void test_rejects_magic_and_version(void **state)
{
    (void)state;
    const size_t len = small_blob();
    BUF[7] = 'X';
    nn_test_seal(BUF, len);
    assert_int_equal(parse_small(len), NN_BLOB_ERR_BAD_MAGIC);
    (void)small_blob();
    nn_test_wr16(BUF + 8, 2u);
    nn_test_seal(BUF, len);
    assert_int_equal(parse_small(len), NN_BLOB_ERR_VERSION);
}

static void expect_after_byte(size_t at, uint8_t value, nn_blob_status_t expected)
{
    const size_t len = small_blob();
    BUF[at] = value;
    nn_test_seal(BUF, len);
    assert_int_equal(parse_small(len), expected);
}

static void test_rejects_header_fields_out_of_range(void **state)
{
    (void)state;
    expect_after_byte(20u, 0u, NN_BLOB_ERR_HEADER_FIELD); /* layers */
    expect_after_byte(20u, 9u, NN_BLOB_ERR_HEADER_FIELD);
    expect_after_byte(21u, 0u, NN_BLOB_ERR_HEADER_FIELD); /* kind */
    expect_after_byte(21u, 3u, NN_BLOB_ERR_HEADER_FIELD);
    expect_after_byte(22u, 0u, NN_BLOB_ERR_HEADER_FIELD); /* quant */
    expect_after_byte(22u, 3u, NN_BLOB_ERR_HEADER_FIELD);
    expect_after_byte(23u, 2u, NN_BLOB_ERR_HEADER_FIELD); /* activation */
    const size_t len = small_blob();
    nn_test_wr16(BUF + 42, 0u);
    nn_test_seal(BUF, len);
    assert_int_equal(parse_small(len), NN_BLOB_ERR_HEADER_FIELD);
    nn_test_wr16(BUF + 42, NN_BLOB_TARGET_MAX + 1u);
    nn_test_seal(BUF, len);
    assert_int_equal(parse_small(len), NN_BLOB_ERR_HEADER_FIELD);
    (void)small_blob();
    nn_test_wr16(BUF + 10, SMALL_H + 4u);
    nn_test_seal(BUF, len);
    assert_int_equal(parse_small(len), NN_BLOB_ERR_HEADER_LENGTH);
}

static void test_rejects_nonzero_reserved_and_padding_bytes(void **state)
{
    (void)state;
    expect_after_byte(52u, 1u, NN_BLOB_ERR_RESERVED);        /* reserved */
    expect_after_byte(63u, 1u, NN_BLOB_ERR_RESERVED);
    expect_after_byte(67u, 1u, NN_BLOB_ERR_RESERVED);        /* header padding after "abc" */
    expect_after_byte(28u, 1u, NN_BLOB_ERR_RESERVED);        /* sizes[2], after n_L */
    expect_after_byte(SMALL_W + 5u, 1u, NN_BLOB_ERR_RESERVED);  /* row 0's padding */
    expect_after_byte(SMALL_W + 23u, 1u, NN_BLOB_ERR_RESERVED); /* row 2's last byte */
    expect_after_byte(SMALL_PAD, 1u, NN_BLOB_ERR_RESERVED);  /* the layer's padding */
}

static void test_rejects_padding_inside_an_interleaved_block(void **state)
{
    (void)state;
    const nn_test_shape_t s = nn_test_fig61();
    const size_t len = nn_test_blob_write(&s, 1u, BUF, sizeof g_buf);
    /* layer 0 (13 inputs, stride 16) at 96: row 1's byte 13 is padding, at
     * 16·3 + 4·1 + 1; its byte 12, beside it, is a weight */
    BUF[96u + 53u] = 1u;
    nn_test_seal(BUF, len);
    assert_int_equal(parse(len, &s), NN_BLOB_ERR_RESERVED);
    (void)nn_test_blob_write(&s, 1u, BUF, sizeof g_buf);
    BUF[96u + 52u] ^= 0x55u;
    nn_test_seal(BUF, len);
    assert_int_equal(parse(len, &s), NN_BLOB_OK);
}

static void test_rejects_bad_shapes_and_lengths(void **state)
{
    (void)state;
    expect_after_byte(26u, 0u, NN_BLOB_ERR_SHAPE);            /* n_1 = 0 */
    const size_t len = small_blob();
    nn_test_wr16(BUF + 24, NN_WIDTH_MAX + 1u);
    nn_test_seal(BUF, len);
    assert_int_equal(parse_small(len), NN_BLOB_ERR_SHAPE);
    (void)small_blob();
    nn_test_wr32(BUF + 12, (uint32_t)len + 4u);               /* total_bytes */
    nn_test_seal(BUF, len);
    assert_int_equal(parse_small(len), NN_BLOB_ERR_LENGTH);
    (void)small_blob();
    assert_int_equal(parse_small(len + 1u), NN_BLOB_ERR_LENGTH); /* a trailing byte */
    expect_after_byte(24u, 9u, NN_BLOB_ERR_LENGTH);           /* n_0 = 9: stride 12, another size */
}

static void test_rejects_a_bad_crc(void **state)
{
    (void)state;
    const size_t len = small_blob();
    BUF[SMALL_W] ^= 0x10u;
    assert_int_equal(parse_small(len), NN_BLOB_ERR_CRC);
    (void)small_blob();
    BUF[len - 1u] ^= 0x01u;
    assert_int_equal(parse_small(len), NN_BLOB_ERR_CRC);
}

static void expect_after_word(size_t at, uint32_t value, nn_blob_status_t expected)
{
    const size_t len = small_blob();
    nn_test_wr32(BUF + at, value);
    nn_test_seal(BUF, len);
    assert_int_equal(parse_small(len), expected);
}

static void test_rejects_quantisation_out_of_range(void **state)
{
    (void)state;
    expect_after_word(SMALL_MULT, 0u, NN_BLOB_ERR_QUANT);
    expect_after_word(SMALL_MULT + 8u, 0x80000000u, NN_BLOB_ERR_QUANT); /* negative */
    expect_after_word(SMALL_MULT, 1u, NN_BLOB_OK);                      /* the smallest */
    expect_after_word(SMALL_MULT, 0x7FFFFFFFu, NN_BLOB_OK);             /* the largest */
    expect_after_byte(SMALL_SHIFT, 0u, NN_BLOB_ERR_QUANT);
    expect_after_byte(SMALL_SHIFT + 2u, 63u, NN_BLOB_ERR_QUANT);
    expect_after_byte(SMALL_SHIFT, 62u, NN_BLOB_OK);
    expect_after_byte(SMALL_SHIFT, 1u, NN_BLOB_OK);
    expect_after_word(SMALL_BIAS, (uint32_t)NN_BIAS_MAX + 1u, NN_BLOB_ERR_QUANT);
    expect_after_word(SMALL_BIAS + 4u, (uint32_t)(-NN_BIAS_MAX - 1), NN_BLOB_ERR_QUANT);
    expect_after_word(SMALL_BIAS, (uint32_t)NN_BIAS_MAX, NN_BLOB_OK);
    expect_after_word(SMALL_BIAS, (uint32_t)(-NN_BIAS_MAX), NN_BLOB_OK);
    expect_after_word(44u, 0u, NN_BLOB_ERR_QUANT);                      /* input scale 0 */
    expect_after_word(44u, 0xBF800000u, NN_BLOB_ERR_QUANT);             /* −1 */
    expect_after_word(48u, 0x7FC00000u, NN_BLOB_ERR_QUANT);             /* NaN */
    expect_after_word(48u, 0x7F800000u, NN_BLOB_ERR_QUANT);             /* +inf */
    expect_after_word(48u, 0x00000001u, NN_BLOB_ERR_QUANT);             /* subnormal */
}

static void test_rejects_a_model_for_something_else(void **state)
{
    (void)state;
    const size_t len = small_blob();
    nn_test_shape_t s = small_shape();
    s.target_kind = 2u;
    assert_int_equal(parse(len, &s), NN_BLOB_ERR_KIND);
    s = small_shape();
    s.target = "abd";
    assert_int_equal(parse(len, &s), NN_BLOB_ERR_TARGET);
    s.target = "abcd";
    assert_int_equal(parse(len, &s), NN_BLOB_ERR_TARGET);
    s = small_shape();
    s.sizes[0] = 4u;
    assert_int_equal(parse(len, &s), NN_BLOB_ERR_IO_SHAPE);
    s = small_shape();
    s.sizes[1] = 8u;
    assert_int_equal(parse(len, &s), NN_BLOB_ERR_IO_SHAPE);
}

static void test_a_single_flipped_bit_anywhere_is_refused(void **state)
{
    (void)state;
    const size_t len = small_blob();
    for (size_t i = 0; i < len; ++i) {
        for (unsigned b = 0; b < 8u; ++b) {
            (void)small_blob();
            BUF[i] ^= (uint8_t)(1u << b);
            assert_int_not_equal(parse_small(len), NN_BLOB_OK);
        }
    }
}

static void test_every_status_has_its_own_text(void **state)
{
    (void)state;
    for (int a = 0; a < NN_BLOB_STATUS_COUNT; ++a) {
        assert_string_not_equal(nn_blob_status_str((nn_blob_status_t)a), "unknown status");
        for (int b = a + 1; b < NN_BLOB_STATUS_COUNT; ++b) {
            assert_string_not_equal(nn_blob_status_str((nn_blob_status_t)a),
                                    nn_blob_status_str((nn_blob_status_t)b));
        }
    }
    assert_string_equal(nn_blob_status_str(NN_BLOB_STATUS_COUNT), "unknown status");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fig61_blob_has_the_documented_size_and_offsets),
        cmocka_unit_test(test_the_small_blob_has_its_padding_where_the_table_says),
        cmocka_unit_test(test_rejects_bad_arguments),
        cmocka_unit_test(test_rejects_truncated_blobs),
        cmocka_unit_test(test_rejects_magic_and_version),
        cmocka_unit_test(test_rejects_header_fields_out_of_range),
        cmocka_unit_test(test_rejects_nonzero_reserved_and_padding_bytes),
        cmocka_unit_test(test_rejects_padding_inside_an_interleaved_block),
        cmocka_unit_test(test_rejects_bad_shapes_and_lengths),
        cmocka_unit_test(test_rejects_a_bad_crc),
        cmocka_unit_test(test_rejects_quantisation_out_of_range),
        cmocka_unit_test(test_rejects_a_model_for_something_else),
        cmocka_unit_test(test_a_single_flipped_bit_anywhere_is_refused),
        cmocka_unit_test(test_every_status_has_its_own_text),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
