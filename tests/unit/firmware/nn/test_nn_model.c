/* Tests for firmware/nn/nn_model.c: an accepted blob acts only after the
 * commit between ticks; a corrupted, foreign, stale or oversized blob
 * leaves the acting model exactly as it was and is counted by its status;
 * an oversized offer keeps what was staged. Built against firmware/nn. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "nn_model.h"
#include "nn_test_blob.h"

#define SLOT_WORDS 4096u /* 16 KiB: Fig. 6.1's blob is 16 300 B, so use a smaller net */

static uint32_t g_a[SLOT_WORDS];
static uint32_t g_b[SLOT_WORDS];
static uint32_t g_src[SLOT_WORDS + 64u];
#define SRC ((uint8_t *)g_src)

static nn_test_shape_t shape(uint32_t sequence)
{
    return (nn_test_shape_t){ .layers = 3u, .sizes = { 13u, 32u, 32u, 8u }, .quant = 2u, .target_kind = 1u,
                              .target = "h0,h1,h2,h3,h4,h5,h6,h7", .sequence = sequence };
}

static size_t blob(uint32_t sequence, uint32_t seed)
{
    const nn_test_shape_t s = shape(sequence);
    return nn_test_blob_write(&s, seed, SRC, sizeof g_src);
}

static void run(const nn_model_t *m, int8_t out[8])
{
    const nn_net_t *net = nn_model_current(m);
    assert_non_null(net);
    int8_t in[13];
    nn_input_from_bits(0x0A5Bu, 13u, 127, in);
    int8_t scratch[NN_SCRATCH_BYTES_MAX];
    assert_true(nn_net_forward(net, in, out, scratch, sizeof scratch));
}

static void init(nn_model_t *m)
{
    const nn_test_shape_t s = shape(0u);
    const nn_blob_identity_t id = nn_test_identity(&s);
    assert_true(nn_model_init(m, &id, g_a, g_b, sizeof g_a));
}

static void test_an_accepted_blob_acts_only_after_the_commit(void **state)
{
    (void)state;
    nn_model_t m;
    init(&m);
    assert_null(nn_model_current(&m));
    assert_false(nn_model_commit(&m));
    assert_int_equal(nn_model_offer(&m, SRC, blob(1u, 11u)), NN_BLOB_OK);
    assert_null(nn_model_current(&m)); /* staged, not acting */
    assert_true(nn_model_commit(&m));
    assert_int_equal(nn_model_sequence(&m), 1u);
    int8_t first[8];
    run(&m, first);

    /* A second model staged: the first still acts until the commit. */
    assert_int_equal(nn_model_offer(&m, SRC, blob(2u, 22u)), NN_BLOB_OK);
    memset(SRC, 0, sizeof g_src); /* the sender's buffer is not read again */
    int8_t again[8];
    run(&m, again);
    assert_memory_equal(first, again, sizeof first);
    assert_true(nn_model_commit(&m));
    assert_int_equal(nn_model_sequence(&m), 2u);
    int8_t second[8];
    run(&m, second);
    assert_memory_not_equal(first, second, sizeof first);
    assert_int_equal(m.accepted, 2u);
    assert_int_equal(m.commits, 2u);
    assert_int_equal(m.rejected, 0u);
}

static void test_a_rejected_blob_leaves_the_model_and_is_counted(void **state)
{
    (void)state;
    nn_model_t m;
    init(&m);
    assert_int_equal(nn_model_offer(&m, SRC, blob(5u, 11u)), NN_BLOB_OK);
    assert_true(nn_model_commit(&m));
    int8_t before[8];
    run(&m, before);
    const nn_net_t *acting = nn_model_current(&m);

    size_t len = blob(6u, 33u);
    SRC[200] ^= 0x04u; /* corrupted in transit */
    assert_int_equal(nn_model_offer(&m, SRC, len), NN_BLOB_ERR_CRC);
    len = blob(6u, 33u);
    assert_int_equal(nn_model_offer(&m, SRC, len - 3u), NN_BLOB_ERR_TRUNCATED);
    len = blob(5u, 33u); /* the same sequence as the acting model */
    assert_int_equal(nn_model_offer(&m, SRC, len), NN_BLOB_ERR_STALE);
    len = blob(4u, 33u);
    assert_int_equal(nn_model_offer(&m, SRC, len), NN_BLOB_ERR_STALE);
    nn_test_shape_t other = shape(7u);
    other.target = "h0,h1,h2,h3,h4,h5,h7,h6";
    len = nn_test_blob_write(&other, 1u, SRC, sizeof g_src);
    assert_int_equal(nn_model_offer(&m, SRC, len), NN_BLOB_ERR_TARGET);
    assert_int_equal(nn_model_offer(&m, NULL, 10u), NN_BLOB_ERR_ARG);

    assert_false(nn_model_commit(&m)); /* nothing was staged */
    assert_ptr_equal(nn_model_current(&m), acting);
    assert_int_equal(nn_model_sequence(&m), 5u);
    int8_t after[8];
    run(&m, after);
    assert_memory_equal(before, after, sizeof before);
    assert_int_equal(m.rejected, 6u);
    assert_int_equal(m.rejected_by[NN_BLOB_ERR_CRC], 1u);
    assert_int_equal(m.rejected_by[NN_BLOB_ERR_TRUNCATED], 1u);
    assert_int_equal(m.rejected_by[NN_BLOB_ERR_STALE], 2u);
    assert_int_equal(m.rejected_by[NN_BLOB_ERR_TARGET], 1u);
    assert_int_equal(m.rejected_by[NN_BLOB_ERR_ARG], 1u);
    assert_int_equal(m.accepted, 1u);
}

static void test_an_oversized_offer_keeps_what_was_staged(void **state)
{
    (void)state;
    nn_model_t m;
    init(&m);
    assert_int_equal(nn_model_offer(&m, SRC, blob(1u, 11u)), NN_BLOB_OK);
    assert_int_equal(nn_model_offer(&m, SRC, sizeof g_a + 4u), NN_BLOB_ERR_NO_SPACE);
    assert_int_equal(m.rejected_by[NN_BLOB_ERR_NO_SPACE], 1u);
    assert_true(nn_model_commit(&m));
    assert_int_equal(nn_model_sequence(&m), 1u);
}

static void test_a_bad_offer_drops_an_uncommitted_stage(void **state)
{
    (void)state;
    nn_model_t m;
    init(&m);
    assert_int_equal(nn_model_offer(&m, SRC, blob(1u, 11u)), NN_BLOB_OK);
    assert_true(nn_model_commit(&m));
    assert_int_equal(nn_model_offer(&m, SRC, blob(2u, 22u)), NN_BLOB_OK);
    const size_t len = blob(3u, 33u);
    SRC[100] ^= 1u;
    assert_int_equal(nn_model_offer(&m, SRC, len), NN_BLOB_ERR_CRC);
    assert_false(nn_model_commit(&m)); /* the stage was overwritten by the bad copy */
    assert_int_equal(nn_model_sequence(&m), 1u);
}

static void test_init_refuses_bad_arguments(void **state)
{
    (void)state;
    nn_model_t m;
    const nn_test_shape_t s = shape(0u);
    nn_blob_identity_t id = nn_test_identity(&s);
    assert_false(nn_model_init(&m, &id, g_a, g_a, sizeof g_a));
    assert_false(nn_model_init(&m, &id, NULL, g_b, sizeof g_a));
    assert_false(nn_model_init(NULL, &id, g_a, g_b, sizeof g_a));
    id.target = "";
    assert_false(nn_model_init(&m, &id, g_a, g_b, sizeof g_a));
    id = nn_test_identity(&s);
    id.target_kind = 3u;
    assert_false(nn_model_init(&m, &id, g_a, g_b, sizeof g_a));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_an_accepted_blob_acts_only_after_the_commit),
        cmocka_unit_test(test_a_rejected_blob_leaves_the_model_and_is_counted),
        cmocka_unit_test(test_an_oversized_offer_keeps_what_was_staged),
        cmocka_unit_test(test_a_bad_offer_drops_an_uncommitted_stage),
        cmocka_unit_test(test_init_refuses_bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
