/* A model-blob writer for tests and the fuzzer's seeds, written from
 * nn_blob.h's table (not from nn_blob.c): a blob of any shape with weights
 * and quantisation drawn from a seed, sealed with the CRC. */
#ifndef SWARMHH_TESTS_NN_TEST_BLOB_H
#define SWARMHH_TESTS_NN_TEST_BLOB_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "hh_policy.h"
#include "nn_blob.h"

typedef struct nn_test_shape {
    uint8_t layers;
    uint16_t sizes[NN_BLOB_SIZES];
    uint8_t quant;          /* nn_blob_quant_t */
    uint8_t target_kind;    /* nn_blob_target_kind_t */
    const char *target;
    uint32_t sequence;
} nn_test_shape_t;

static inline uint32_t nn_test_rand(uint32_t *x)
{
    *x = *x * 1664525u + 1013904223u; /* an LCG is plenty for test data */
    return *x >> 8;
}

static inline void nn_test_wr16(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
}

static inline void nn_test_wr32(uint8_t *p, uint32_t v)
{
    for (unsigned i = 0; i < 4u; ++i) {
        p[i] = (uint8_t)(v >> (8u * i));
    }
}

static inline void nn_test_seal(uint8_t *blob, size_t len)
{
    nn_test_wr32(blob + len - 4u, hh_policy_crc32(blob, len - 4u));
}

/* The blob of `s` into buf (cap bytes), weights from `seed`; its length,
 * or 0 if it does not fit. Multipliers are in [2^30, 2^31), shifts 36 ..
 * 40 (a real scale of about 2^-6 .. 2^-10), biases within ±2^12. */
static inline size_t nn_test_blob_write(const nn_test_shape_t *s, uint32_t seed, uint8_t *buf, size_t cap)
{
    const size_t tlen = strlen(s->target);
    size_t total = nn_blob_size(s->layers, s->sizes, (uint16_t)tlen, s->quant);
    if (total == 0u || total > cap) {
        return 0u;
    }
    memset(buf, 0, total);
    memcpy(buf, "SWHHNNMB", 8);
    nn_test_wr16(buf + 8, 1u);
    const size_t h = (64u + tlen + 3u) / 4u * 4u;
    nn_test_wr16(buf + 10, (uint32_t)h);
    nn_test_wr32(buf + 12, (uint32_t)total);
    nn_test_wr32(buf + 16, s->sequence);
    buf[20] = s->layers;
    buf[21] = s->target_kind;
    buf[22] = s->quant;
    buf[23] = 1u;
    for (unsigned i = 0; i <= s->layers; ++i) {
        nn_test_wr16(buf + 24 + 2u * i, s->sizes[i]);
    }
    nn_test_wr16(buf + 42, (uint32_t)tlen);
    const float in_scale = 1.0f / 127.0f;
    const float out_scale = 0.05f;
    uint32_t bits;
    memcpy(&bits, &in_scale, 4);
    nn_test_wr32(buf + 44, bits);
    memcpy(&bits, &out_scale, 4);
    nn_test_wr32(buf + 48, bits);
    memcpy(buf + 64, s->target, tlen);
    uint32_t x = seed * 2654435761u + 7u;
    size_t at = h;
    for (unsigned l = 0; l < s->layers; ++l) {
        const size_t ni = s->sizes[l];
        const size_t no = s->sizes[l + 1u];
        const size_t stride = (ni + 3u) / 4u * 4u;
        const size_t m = s->quant == 2u ? no : 1u;
        for (size_t o = 0; o < no; ++o) {
            for (size_t i = 0; i < ni; ++i) {
                buf[at + nn_dense_weight_offset(stride, no, o, i)] = (uint8_t)nn_test_rand(&x);
            }
        }
        at += no * stride;
        for (size_t o = 0; o < no; ++o) {
            nn_test_wr32(buf + at + 4u * o, (uint32_t)((int32_t)(nn_test_rand(&x) % 8193u) - 4096));
        }
        at += 4u * no;
        for (size_t c = 0; c < m; ++c) {
            nn_test_wr32(buf + at + 4u * c, (1u << 30) | (nn_test_rand(&x) & 0x3FFFFFFFu));
        }
        at += 4u * m;
        for (size_t c = 0; c < m; ++c) {
            buf[at + c] = (uint8_t)(36u + nn_test_rand(&x) % 5u);
        }
        at += m;
        at = (at + 3u) / 4u * 4u;
    }
    nn_test_seal(buf, total);
    return total;
}

/* Fig. 6.1's 13-64-64-64-64-8, per channel, over a heuristic set. */
static inline nn_test_shape_t nn_test_fig61(void)
{
    return (nn_test_shape_t){ .layers = 5u,
                              .sizes = { 13u, 64u, 64u, 64u, 64u, 8u },
                              .quant = 2u,
                              .target_kind = 1u,
                              .target = "exploring,circling,neighbourhood",
                              .sequence = 1u };
}

static inline nn_blob_identity_t nn_test_identity(const nn_test_shape_t *s)
{
    return (nn_blob_identity_t){ s->target_kind, s->target, s->sizes[0], s->sizes[s->layers] };
}

#endif /* SWARMHH_TESTS_NN_TEST_BLOB_H */
