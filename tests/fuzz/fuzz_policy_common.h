/* What fuzz_policy_load and its seed writer share: the destination table's
 * shape (1 heuristic, so a blob is 49 KB and an execution is quick), the
 * identity it loads under, a learnt-looking table, and the CRC repair. */
#ifndef SWARMHH_TESTS_FUZZ_FUZZ_POLICY_COMMON_H
#define SWARMHH_TESTS_FUZZ_FUZZ_POLICY_COMMON_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "hh_policy.h"

#define FUZZ_POLICY_K 1u
/* Offsets from hh_policy.h's table that the mutator repairs. */
#define FUZZ_POLICY_AT_HEADER_BYTES 10u
#define FUZZ_POLICY_AT_ENCODING_LEN 44u
#define FUZZ_POLICY_AT_SET_LEN 46u
#define FUZZ_POLICY_AT_TEXTS 48u

static inline hh_policy_identity_t fuzz_policy_identity(void)
{
    return (hh_policy_identity_t){ "table5.1", 13u, "exploring" };
}

/* Init t over the caller's storage with Table 5.2's configuration and fill
 * it from `seed`: Q in [-64, 64), N(s) anything, ε and iterations of a
 * learner part-way (seed 0: the fresh table). */
static inline bool fuzz_policy_fill(hh_qtable_t *t, float *q, uint16_t *visits, uint32_t seed)
{
    const hh_qtable_config_t c = hh_qtable_default_config();
    if (!hh_qtable_init(t, &c, FUZZ_POLICY_K, q, HH_QTABLE_VALUES(FUZZ_POLICY_K), visits, HH_QTABLE_STATES)) {
        return false;
    }
    if (seed == 0u) {
        return true;
    }
    uint32_t x = seed * 2654435761u + 1u; /* an LCG is plenty for seeds */
    for (uint16_t s = 0; s < HH_QTABLE_STATES; ++s) {
        x = x * 1664525u + 1013904223u;
        (void)hh_qtable_set(t, s, 0u, (float)(int32_t)(x >> 8) / 131072.0f - 64.0f);
        visits[s] = (uint16_t)(x >> 16);
    }
    return hh_qtable_restore_progress(t, 0.5f / (float)(seed + 1u), seed * 200u + 17u);
}

/* The CRC of everything before a blob's last 4 bytes, into them. */
static inline void fuzz_policy_seal(uint8_t *blob, size_t len)
{
    const uint32_t crc = hh_policy_crc32(blob, len - HH_POLICY_CRC_BYTES);
    for (unsigned i = 0; i < HH_POLICY_CRC_BYTES; ++i) {
        blob[len - HH_POLICY_CRC_BYTES + i] = (uint8_t)(crc >> (8u * i));
    }
}

#endif /* SWARMHH_TESTS_FUZZ_FUZZ_POLICY_COMMON_H */
