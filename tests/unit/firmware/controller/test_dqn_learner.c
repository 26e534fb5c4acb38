/* Tests for firmware/controller/dqn_learner.c: the DQN controllers' model
 * channel, model and choice on the fake HAL — a blob sent in chunks is
 * reassembled, offered and committed at the next step; the network's choice
 * from a known blob in every state; before any model every choice is
 * random; tied outputs are broken at random; a corrupted blob, a chunk out of order, another robot's chunk and
 * an undecodable message are refused and counted and the robot keeps its
 * previous model; ε follows Table 5.2's schedule per iteration learnt. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "controller/controller.h"
#include "dqn_test_model.h"
#include "hal_fake.h"

#define K 8u
#define TARGET "exploring,circling,neighbourhood"

static uint32_t g_model[CTRL_DQN_STORAGE_WORDS];
static hal_fake_t g_fake;
static ctrl_q_config_t g_cfg;
static sense_t g_sense;
static neighbours_t g_nb;
static ctrl_dqn_learner_t g_l;
static uint8_t g_blob[CTRL_DQN_BLOB_MAX];

static ctrl_env_t env(void)
{
    ctrl_env_t e = { .hal = &g_fake.hal, .q = &g_cfg, .sense = &g_sense, .neighbours = &g_nb };
    e.storage.model = g_model;
    e.storage.model_words = CTRL_DQN_STORAGE_WORDS;
    return e;
}

static void setup(void)
{
    hal_fake_init(&g_fake);
    g_fake.robot_id = 3u;
    g_cfg = ctrl_q_default_config();
    neighbours_init(&g_nb);
    sense_read(&g_fake.hal, &g_sense);
    const ctrl_env_t e = env();
    assert_true(ctrl_dqn_learner_fits(&e));
    assert_true(ctrl_dqn_learner_init(&g_l, &e, NN_BLOB_TARGET_HEURISTICS, TARGET, K));
}

/* Deliver blob `seq` (reverse: the other known model) and run the two
 * steps that offer and commit it. */
static void send_and_commit(uint32_t seq, bool reverse)
{
    const size_t len = dqn_test_blob(K, NN_BLOB_TARGET_HEURISTICS, TARGET, seq, reverse, g_blob, sizeof g_blob);
    assert_true(len > 0u);
    assert_true(dqn_test_send(&g_fake, 3u, seq, g_blob, len) > 0u);
    const ctrl_env_t e = env();
    ctrl_dqn_learner_between_ticks(&g_l, &e); /* reassembled and offered */
    ctrl_dqn_learner_between_ticks(&g_l, &e); /* committed */
}

static void test_storage_is_required(void **state)
{
    (void)state;
    setup();
    ctrl_env_t e = env();
    e.storage.model_words = CTRL_DQN_STORAGE_WORDS - 1u;
    assert_false(ctrl_dqn_learner_fits(&e));
    e.storage.model = NULL;
    assert_false(ctrl_dqn_learner_fits(&e));
    e = env();
    assert_false(ctrl_dqn_learner_init(&g_l, &e, NN_BLOB_TARGET_HEURISTICS, TARGET, 0u));
    assert_false(ctrl_dqn_learner_init(&g_l, &e, NN_BLOB_TARGET_HEURISTICS, TARGET, CTRL_DQN_OUTPUTS_MAX + 1u));
}

static void test_a_blob_in_chunks_is_committed_at_the_step_after_it_completes(void **state)
{
    (void)state;
    setup();
    const size_t len = dqn_test_blob(K, NN_BLOB_TARGET_HEURISTICS, TARGET, 1u, false, g_blob, sizeof g_blob);
    const unsigned n = dqn_test_send(&g_fake, 3u, 1u, g_blob, len);
    assert_true(n >= 2u); /* more than one chunk */
    const ctrl_env_t e = env();
    ctrl_dqn_learner_between_ticks(&g_l, &e);
    assert_int_equal(g_l.counters.chunks, n);
    assert_int_equal(g_l.counters.blobs_offered, 1);
    assert_int_equal(ctrl_dqn_learner_sequence(&g_l), 0); /* staged, not acting yet */
    assert_int_equal(ctrl_dqn_learner_greedy(&g_l, 5u, 0u), K);
    ctrl_dqn_learner_between_ticks(&g_l, &e);
    assert_int_equal(ctrl_dqn_learner_sequence(&g_l), 1);
}

static void test_the_choice_from_a_known_blob_in_every_state(void **state)
{
    (void)state;
    setup();
    send_and_commit(1u, false);
    g_l.epsilon = 0.0f; /* greedy */
    for (uint32_t s = 0; s < Q_STATE_COUNT; ++s) {
        const uint8_t want = dqn_test_expected((uint16_t)s, K);
        assert_int_equal(ctrl_dqn_learner_greedy(&g_l, (uint16_t)s, 0u), want);
        assert_int_equal(ctrl_dqn_learner_select(&g_l, (uint16_t)s, hal_random_u32(&g_fake.hal)), want);
    }
    assert_int_equal(g_l.counters.greedy_choices, Q_STATE_COUNT);
    assert_int_equal(g_l.counters.random_choices, 0);
}

static void test_before_any_model_every_choice_is_random(void **state)
{
    (void)state;
    setup();
    g_l.epsilon = 0.0f; /* even greedy: there is no network */
    unsigned seen[K] = { 0 };
    for (unsigned i = 0; i < 800u; ++i) {
        const uint8_t c = ctrl_dqn_learner_select(&g_l, 1u, hal_random_u32(&g_fake.hal));
        assert_true(c < K);
        seen[c]++;
    }
    for (unsigned h = 0; h < K; ++h) {
        assert_true(seen[h] > 50u); /* about 100 each */
    }
    assert_int_equal(g_l.counters.random_choices, 800);
}

/* Equal largest int8 outputs: the network's choice goes to one of the tied
 * outputs, uniformly over the words, never to another output. The blob is
 * the known one with no weights and a bias that lifts outputs 2 and 5 to
 * the same code (2), every other output 0. */
static void test_tied_outputs_are_broken_at_random(void **state)
{
    (void)state;
    setup();
    const size_t len = dqn_test_blob(K, NN_BLOB_TARGET_HEURISTICS, TARGET, 1u, false, g_blob, sizeof g_blob);
    assert_true(len > 0u);
    const size_t h = (64u + strlen(TARGET) + 3u) / 4u * 4u;
    uint8_t *w = g_blob + h;
    memset(w, 0, (size_t)K * NN_STRIDE(13u));
    uint8_t *bias = w + (size_t)K * NN_STRIDE(13u);
    memset(bias, 0, 4u * (size_t)K);
    nn_test_wr32(bias + 4u * 2u, 32u);
    nn_test_wr32(bias + 4u * 5u, 32u);
    nn_test_seal(g_blob, len);
    assert_true(dqn_test_send(&g_fake, 3u, 1u, g_blob, len) > 0u);
    const ctrl_env_t e = env();
    ctrl_dqn_learner_between_ticks(&g_l, &e);
    ctrl_dqn_learner_between_ticks(&g_l, &e);
    assert_int_equal(ctrl_dqn_learner_sequence(&g_l), 1);
    assert_int_equal(ctrl_dqn_learner_greedy(&g_l, 9u, 0u), 2); /* word 0: the lowest tied index */
    g_l.epsilon = 0.0f;
    unsigned seen[K] = { 0 };
    for (unsigned i = 0; i < 1000u; ++i) {
        const uint8_t c = ctrl_dqn_learner_select(&g_l, (uint16_t)(i % Q_STATE_COUNT), hal_random_u32(&g_fake.hal));
        assert_true(c < K);
        seen[c]++;
    }
    for (unsigned o = 0; o < K; ++o) {
        if (o == 2u || o == 5u) {
            assert_true(seen[o] > 400u); /* about 500 each */
        } else {
            assert_int_equal(seen[o], 0);
        }
    }
    assert_int_equal(g_l.counters.greedy_choices, 1000);
}

static void test_a_corrupted_blob_is_counted_and_the_previous_model_kept(void **state)
{
    (void)state;
    setup();
    send_and_commit(1u, false);
    const size_t len = dqn_test_blob(K, NN_BLOB_TARGET_HEURISTICS, TARGET, 2u, true, g_blob, sizeof g_blob);
    g_blob[200] ^= 0x40u; /* a weight flipped in transit: the CRC no longer matches */
    assert_true(dqn_test_send(&g_fake, 3u, 2u, g_blob, len) > 0u);
    const ctrl_env_t e = env();
    ctrl_dqn_learner_between_ticks(&g_l, &e);
    ctrl_dqn_learner_between_ticks(&g_l, &e);
    assert_int_equal(g_l.model.rejected, 1);
    assert_int_equal(g_l.model.rejected_by[NN_BLOB_ERR_CRC], 1);
    assert_int_equal(ctrl_dqn_learner_sequence(&g_l), 1); /* still the first model ... */
    for (uint32_t s = 0; s < Q_STATE_COUNT; s += 7u) {
        assert_int_equal(ctrl_dqn_learner_greedy(&g_l, (uint16_t)s, 0u), dqn_test_expected((uint16_t)s, K)); /* ... acting */
    }
    /* A good blob 3 is taken after it. */
    send_and_commit(3u, true);
    assert_int_equal(ctrl_dqn_learner_sequence(&g_l), 3);
    assert_int_equal(ctrl_dqn_learner_greedy(&g_l, 1u << (K - 1u), 0u), 0); /* reversed: bit k-1 is output 0 */
}

static void test_chunks_out_of_order_or_foreign_are_refused(void **state)
{
    (void)state;
    setup();
    send_and_commit(1u, false);
    const size_t len = dqn_test_blob(K, NN_BLOB_TARGET_HEURISTICS, TARGET, 2u, true, g_blob, sizeof g_blob);
    hal_fake_t staging;
    hal_fake_init(&staging);
    const unsigned n = dqn_test_send(&staging, 3u, 2u, g_blob, len);
    assert_true(n >= 3u);
    /* Every chunk but the second: a gap. */
    for (unsigned i = 0; i < n; ++i) {
        if (i != 1u) {
            assert_true(hal_fake_push_model(&g_fake, staging.model_rx[i].bytes, staging.model_rx[i].len));
        }
    }
    /* Another robot's first chunk, and bytes that are no chunk. */
    hal_fake_t other;
    hal_fake_init(&other);
    (void)dqn_test_send(&other, 4u, 9u, g_blob, len);
    assert_true(hal_fake_push_model(&g_fake, other.model_rx[0].bytes, other.model_rx[0].len));
    const uint8_t junk[5] = { 1, 2, 3, 4, 5 };
    assert_true(hal_fake_push_model(&g_fake, junk, sizeof junk));
    const ctrl_env_t e = env();
    ctrl_dqn_learner_between_ticks(&g_l, &e);
    ctrl_dqn_learner_between_ticks(&g_l, &e);
    assert_int_equal(g_l.counters.chunks_refused, (n - 2u) + 2u); /* the rest after the gap, the foreign, the junk */
    assert_int_equal(g_l.counters.blobs_dropped, 1);
    assert_int_equal(ctrl_dqn_learner_sequence(&g_l), 1);
}

static void test_epsilon_follows_table_5_2_per_iteration_learnt(void **state)
{
    (void)state;
    setup();
    const ctrl_env_t e = env();
    assert_true(g_l.epsilon == 0.5f);
    ctrl_dqn_learner_learnt(&g_l, &e, 199u);
    assert_true(g_l.epsilon == 0.5f);
    ctrl_dqn_learner_learnt(&g_l, &e, 1u); /* the 200th */
    assert_float_equal(g_l.epsilon, 0.4f, 1e-7f);
    ctrl_dqn_learner_learnt(&g_l, &e, 200u); /* a stretch of 200 counts 200 */
    assert_float_equal(g_l.epsilon, 0.32f, 1e-7f);
    assert_int_equal(g_l.iterations, 400);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_storage_is_required),
        cmocka_unit_test(test_a_blob_in_chunks_is_committed_at_the_step_after_it_completes),
        cmocka_unit_test(test_the_choice_from_a_known_blob_in_every_state),
        cmocka_unit_test(test_before_any_model_every_choice_is_random),
        cmocka_unit_test(test_tied_outputs_are_broken_at_random),
        cmocka_unit_test(test_a_corrupted_blob_is_counted_and_the_previous_model_kept),
        cmocka_unit_test(test_chunks_out_of_order_or_foreign_are_refused),
        cmocka_unit_test(test_epsilon_follows_table_5_2_per_iteration_learnt),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
