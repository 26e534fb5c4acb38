/* libFuzzer target: arbitrary bytes as the model channel's messages into
 * the DQN controllers' receiver (controller/dqn_learner.c: decode, chunk
 * reassembly, offer to the model holder) of a robot that acts on a valid
 * model. The input is a stream of records, [length: 1 byte][length bytes],
 * each one message (hal_ops_t.model_receive). Aborts (a finding) if, with
 * no blob accepted, the acting model's sequence or its choice in any of a
 * spread of states changed; if a counter went backwards; or if an accepted
 * model's choice is out of range. Memory errors and UB are the sanitizers'.
 *
 * A custom mutator puts model_chunk_t's LCM fingerprint at the start of
 * most records of the chunk's length, so the fuzzer spends its time behind
 * the decoder (field checks, reassembly, the blob validator). */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "controller/dqn_learner.h"
#include "controller/q.h"
#include "dqn_test_model.h"
#include "hal_fake.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed);
size_t LLVMFuzzerMutate(uint8_t *data, size_t size, size_t max_size);

#define K 8u
#define TARGET "exploring,circling,neighbourhood"
#define ID 3u

static uint32_t g_model[CTRL_DQN_STORAGE_WORDS];
static uint8_t g_blob[CTRL_DQN_BLOB_MAX];
static hal_fake_t g_fake;

static uint8_t choice(const ctrl_dqn_learner_t *l, uint16_t s) { return ctrl_dqn_learner_greedy(l, s, 0u); }

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    hal_fake_init(&g_fake);
    g_fake.robot_id = ID;
    ctrl_q_config_t cfg = ctrl_q_default_config();
    sense_t sense;
    neighbours_t nb;
    neighbours_init(&nb);
    sense_read(&g_fake.hal, &sense);
    ctrl_env_t env = { .hal = &g_fake.hal, .q = &cfg, .sense = &sense, .neighbours = &nb };
    env.storage.model = g_model;
    env.storage.model_words = CTRL_DQN_STORAGE_WORDS;
    ctrl_dqn_learner_t l;
    if (!ctrl_dqn_learner_init(&l, &env, NN_BLOB_TARGET_HEURISTICS, TARGET, K)) {
        abort();
    }
    /* A valid acting model, sequence 100. */
    const size_t len = dqn_test_blob(K, NN_BLOB_TARGET_HEURISTICS, TARGET, 100u, false, g_blob, sizeof g_blob);
    if (len == 0u || nn_model_offer(&l.model, g_blob, len) != NN_BLOB_OK || !nn_model_commit(&l.model)) {
        abort();
    }
    uint8_t before[64];
    for (unsigned i = 0; i < 64u; ++i) {
        before[i] = choice(&l, (uint16_t)(i * 127u));
    }
    const uint32_t accepted = l.model.accepted;
    ctrl_dqn_counters_t last = l.counters;
    size_t at = 0u;
    while (at < size) {
        const size_t n = data[at++];
        const size_t take = n <= size - at ? n : size - at;
        (void)ctrl_dqn_learner_receive(&l, data + at, take);
        at += take;
        const ctrl_dqn_counters_t c = l.counters;
        if (c.chunks < last.chunks || c.chunks_refused < last.chunks_refused || c.blobs_dropped < last.blobs_dropped ||
            c.blobs_offered < last.blobs_offered || l.rx_next < 0 || l.rx_next > (int32_t)CTRL_DQN_BLOB_MAX) {
            abort();
        }
        last = c;
    }
    (void)nn_model_commit(&l.model);
    if (l.model.accepted == accepted) {
        if (nn_model_sequence(&l.model) != 100u) {
            abort();
        }
        for (unsigned i = 0; i < 64u; ++i) {
            if (choice(&l, (uint16_t)(i * 127u)) != before[i]) {
                abort();
            }
        }
    } else {
        for (unsigned i = 0; i < 64u; ++i) {
            if (choice(&l, (uint16_t)(i * 127u)) >= K) {
                abort();
            }
        }
    }
    return 0;
}

size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed)
{
    size = LLVMFuzzerMutate(data, size, max_size);
    if (seed % 4u == 0u) {
        return size; /* a quarter stay raw: the decoder's own checks get fuzzed too */
    }
    swarmhh_model_model_chunk_t zero;
    memset(&zero, 0, sizeof zero);
    uint8_t enc[PROTO_PAYLOAD_MAX];
    const int n = swarmhh_model_model_chunk_t_encode(enc, 0, (int)sizeof enc, &zero);
    if (n <= 8) {
        return size;
    }
    size_t at = 0u;
    while (at < size) {
        const size_t len = data[at++];
        if (len == (size_t)n && at + 8u <= size) {
            memcpy(data + at, enc, 8u); /* the fingerprint */
        }
        at += len;
    }
    return size;
}
