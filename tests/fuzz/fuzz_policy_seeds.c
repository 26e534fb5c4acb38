/* Seed writer for fuzz_policy_load: valid blobs of the fuzzer's table and
 * identity (fresh and learnt), and near misses that fail one check each
 * (another heuristic set, encoding, γ, k; a NaN; cut short), so the fuzzer
 * starts past the CRC and at every rejection.
 *   fuzz_policy_seeds <directory>        (the directory must exist) */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fuzz_policy_common.h"
#include "hh_policy.h"

static float g_q[HH_QTABLE_VALUES(2)];
static uint16_t g_visits[HH_QTABLE_STATES];
static uint8_t g_blob[HH_POLICY_BYTES_MAX(2)];

static int write_seed(const char *dir, const char *name, const uint8_t *bytes, size_t len, unsigned *written)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.qpol", dir, name);
    FILE *f = fopen(path, "wb");
    if (f == NULL || fwrite(bytes, 1, len, f) != len || fclose(f) != 0) {
        fprintf(stderr, "cannot write %s\n", path);
        return 1;
    }
    (*written)++;
    return 0;
}

static size_t save(const hh_qtable_t *t, const hh_policy_identity_t *id)
{
    size_t len = 0;
    const hh_policy_status_t s = hh_policy_save(t, id, g_blob, sizeof g_blob, &len);
    if (s != HH_POLICY_OK) {
        fprintf(stderr, "save: %s\n", hh_policy_status_str(s));
        return 0;
    }
    return len;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s <directory>\n", argv[0]);
        return 2;
    }
    const char *dir = argv[1];
    const hh_policy_identity_t id = fuzz_policy_identity();
    unsigned written = 0;
    int bad = 0;
    hh_qtable_t t;
    size_t len = 0;

    const uint32_t seeds[] = { 0u, 1u, 2u, 9u };
    for (size_t i = 0; i < sizeof seeds / sizeof seeds[0]; ++i) {
        char name[32];
        snprintf(name, sizeof name, "valid_%u", (unsigned)seeds[i]);
        if (!fuzz_policy_fill(&t, g_q, g_visits, seeds[i]) || (len = save(&t, &id)) == 0u) {
            return 1;
        }
        bad |= write_seed(dir, name, g_blob, len, &written);
    }

    /* One check each. */
    (void)fuzz_policy_fill(&t, g_q, g_visits, 3u);
    const hh_policy_identity_t other_set = { id.encoding_id, id.state_bits, "exploring,circling" };
    const hh_policy_identity_t other_encoding = { "table5.9", id.state_bits, id.heuristic_set };
    if ((len = save(&t, &other_set)) == 0u) return 1;
    bad |= write_seed(dir, "other_set", g_blob, len, &written);
    if ((len = save(&t, &other_encoding)) == 0u) return 1;
    bad |= write_seed(dir, "other_encoding", g_blob, len, &written);
    if ((len = save(&t, &id)) == 0u) return 1;
    bad |= write_seed(dir, "header_only", g_blob, FUZZ_POLICY_AT_TEXTS + 20u, &written);
    g_blob[len - HH_POLICY_CRC_BYTES - 1u] ^= 1u; /* a visit count, CRC left stale */
    bad |= write_seed(dir, "bad_crc", g_blob, len, &written);
    g_blob[len - HH_POLICY_CRC_BYTES - 1u] ^= 1u;
    const float nan = (float)NAN;
    uint32_t nan_bits;
    memcpy(&nan_bits, &nan, sizeof nan_bits);
    const size_t q0 = (size_t)g_blob[FUZZ_POLICY_AT_HEADER_BYTES] | ((size_t)g_blob[FUZZ_POLICY_AT_HEADER_BYTES + 1u] << 8);
    for (unsigned i = 0; i < 4u; ++i) {
        g_blob[q0 + i] = (uint8_t)(nan_bits >> (8u * i));
    }
    fuzz_policy_seal(g_blob, len);
    bad |= write_seed(dir, "nan", g_blob, len, &written);

    hh_qtable_config_t c = hh_qtable_default_config();
    c.gamma = 0.9f;
    if (!hh_qtable_init(&t, &c, FUZZ_POLICY_K, g_q, HH_QTABLE_VALUES(FUZZ_POLICY_K), g_visits, HH_QTABLE_STATES) ||
        (len = save(&t, &id)) == 0u) {
        return 1;
    }
    bad |= write_seed(dir, "other_gamma", g_blob, len, &written);

    c = hh_qtable_default_config();
    if (!hh_qtable_init(&t, &c, 2u, g_q, HH_QTABLE_VALUES(2), g_visits, HH_QTABLE_STATES) ||
        (len = save(&t, &id)) == 0u) {
        return 1;
    }
    bad |= write_seed(dir, "two_heuristics_cut", g_blob, 4096u, &written);

    if (bad) {
        return 1;
    }
    printf("fuzz_policy_seeds: %u blobs in %s\n", written, dir);
    return 0;
}
