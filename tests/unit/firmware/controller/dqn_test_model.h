/* For the DQN controllers' tests: a known one-layer model blob and the
 * model-channel messages that carry it. The network is 13 → k with weight
 * k − o from input bit o to output o (o < k), bias 16 on output 0 alone,
 * M · 2^-n = 1/16: output o is about 7.9 (k − o) when state bit o is set
 * (input code 127), else 0, and output 0 gains 1. Its outputs never tie at
 * the top: the argmax is the lowest set bit of the state below k, or 0 when
 * none is set (the robot breaks ties at random, so a test model has none). */
#ifndef SWARMHH_TESTS_DQN_TEST_MODEL_H
#define SWARMHH_TESTS_DQN_TEST_MODEL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "../nn/nn_test_blob.h"
#include "hal_fake.h"
#include "nn_dense.h"
#include "swarmhh/proto/payload.h"

/* The choice the known network makes in state s among k outputs. */
static inline uint8_t dqn_test_expected(uint16_t s, uint8_t k)
{
    for (uint8_t o = 0; o < k; ++o) {
        if ((s >> o) & 1u) {
            return o;
        }
    }
    return 0u;
}

/* The known blob for k outputs, `kind` and `target`, into buf; its length.
 * With `reverse`, output o reads bit k-1-o (another model: another argmax). */
static inline size_t dqn_test_blob(uint8_t k, uint8_t kind, const char *target, uint32_t sequence, bool reverse,
                                   uint8_t *buf, size_t cap)
{
    const nn_test_shape_t shape = { .layers = 1u,
                                    .sizes = { 13u, k },
                                    .quant = 1u,
                                    .target_kind = kind,
                                    .target = target,
                                    .sequence = sequence };
    const size_t len = nn_test_blob_write(&shape, 1u, buf, cap);
    if (len == 0u) {
        return 0u;
    }
    const size_t h = (64u + strlen(target) + 3u) / 4u * 4u;
    const size_t stride = NN_STRIDE(13u);
    uint8_t *w = buf + h;
    memset(w, 0, (size_t)k * stride);
    for (uint8_t o = 0; o < k; ++o) {
        const uint8_t bit = reverse ? (uint8_t)(k - 1u - o) : o;
        if (bit < 13u) { /* outputs past the 13 inputs read nothing: always 0 */
            w[nn_dense_weight_offset(stride, k, o, bit)] = (uint8_t)(k - o);
        }
    }
    uint8_t *bias = w + (size_t)k * stride;
    memset(bias, 0, 4u * (size_t)k);
    nn_test_wr32(bias, 16u);                /* output 0's bias: 1 after the scale */
    nn_test_wr32(bias + 4u * k, 1u << 30); /* M = 2^30 ... */
    bias[4u * k + 4u] = 34u;                /* ... n = 34: M · 2^-n = 1/16 */
    nn_test_seal(buf, len);
    return len;
}

/* The blob as model_chunk_t payloads pushed on the fake's model channel
 * for robot `id`; the number of messages, 0 if one did not fit. */
static inline unsigned dqn_test_send(hal_fake_t *fake, uint16_t id, uint32_t sequence, const uint8_t *blob,
                                     size_t len)
{
    unsigned n = 0u;
    for (size_t off = 0; off < len; off += SWARMHH_MODEL_MODEL_CHUNK_T_DATA_MAX) {
        swarmhh_model_model_chunk_t c;
        memset(&c, 0, sizeof c);
        c.robot_id = (int16_t)id;
        c.sequence = (int32_t)sequence;
        c.total_bytes = (int32_t)len;
        c.offset = (int32_t)off;
        const size_t left = len - off;
        c.length = (int16_t)(left < SWARMHH_MODEL_MODEL_CHUNK_T_DATA_MAX ? left : SWARMHH_MODEL_MODEL_CHUNK_T_DATA_MAX);
        memcpy(c.data, blob + off, (size_t)c.length);
        uint8_t bytes[PROTO_PAYLOAD_MAX];
        size_t blen = 0u;
        if (proto_payload_encode(PROTO_TYPE_MODEL_CHUNK, &c, bytes, sizeof bytes, &blen) != PROTO_FRAME_OK ||
            !hal_fake_push_model(fake, bytes, blen)) {
            return 0u;
        }
        n++;
    }
    return n;
}

#endif /* SWARMHH_TESTS_DQN_TEST_MODEL_H */
