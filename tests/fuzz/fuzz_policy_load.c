/* libFuzzer target: arbitrary bytes into hh_policy_load, onto a learnt
 * 1-heuristic table. Aborts (a finding) if a status is not a load result,
 * if a rejected blob touched the table (its struct, Q or N), if the header
 * parser and the loader disagree, or if an accepted blob does not
 * re-serialise to exactly the input bytes. Memory errors and UB are the
 * sanitizers' findings.
 *
 * A custom mutator repairs the header length and the CRC of most mutants,
 * so the fuzzer spends its time behind the CRC check (identity, parameters,
 * values) rather than on blobs any CRC rejects. The seeds (fuzz_policy_seeds)
 * use the same table and identity (fuzz_policy_common.h). */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_policy_common.h"
#include "hh_policy.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed);
size_t LLVMFuzzerMutate(uint8_t *data, size_t size, size_t max_size); /* libFuzzer's own */

/* The destination and its reference copy (a fuzzer is the caller: static
 * storage is its own business). */
static float g_q[HH_QTABLE_VALUES(FUZZ_POLICY_K)];
static uint16_t g_visits[HH_QTABLE_STATES];
static float g_q_ref[HH_QTABLE_VALUES(FUZZ_POLICY_K)];
static uint16_t g_visits_ref[HH_QTABLE_STATES];
static hh_qtable_t g_ref;
static int g_ready;
static uint8_t g_again[HH_POLICY_BYTES_MAX(FUZZ_POLICY_K)];

static void setup_once(void)
{
    if (g_ready) {
        return;
    }
    /* A table unlike any seed (seed 1000), so that a partial load shows. */
    if (!fuzz_policy_fill(&g_ref, g_q_ref, g_visits_ref, 1000u)) {
        abort();
    }
    g_ready = 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    setup_once();
    memcpy(g_q, g_q_ref, sizeof g_q);
    memcpy(g_visits, g_visits_ref, sizeof g_visits);
    hh_qtable_t t = g_ref;
    t.q = g_q;
    t.visits = g_visits;
    const hh_qtable_t before = t;
    const hh_policy_identity_t id = fuzz_policy_identity();

    const hh_policy_status_t status = hh_policy_load(&t, &id, data, size);
    hh_policy_header_t h;
    const hh_policy_status_t header_status = hh_policy_inspect(data, size, &h);
    if ((unsigned)status >= (unsigned)HH_POLICY_STATUS_COUNT || status == HH_POLICY_ERR_NO_SPACE ||
        (status == HH_POLICY_ERR_ARG && data != NULL)) {
        abort(); /* save-only codes, or ARG for a valid table and identity */
    }
    /* The loader runs the parser's checks first: a header the parser
     * rejects is rejected by the load with the same status. */
    if (header_status != HH_POLICY_OK && data != NULL && status != header_status) {
        abort();
    }
    if (status != HH_POLICY_OK) {
        if (memcmp(&t, &before, sizeof t) != 0 || memcmp(g_q, g_q_ref, sizeof g_q) != 0 ||
            memcmp(g_visits, g_visits_ref, sizeof g_visits) != 0) {
            abort(); /* no side effect on failure */
        }
        return 0;
    }
    /* Accepted: canonical, so saving what was loaded gives the same bytes. */
    if (header_status != HH_POLICY_OK || h.total_bytes != size || size != hh_policy_size(FUZZ_POLICY_K, &id)) {
        abort();
    }
    size_t len = 0;
    if (hh_policy_save(&t, &id, g_again, sizeof g_again, &len) != HH_POLICY_OK || len != size ||
        memcmp(g_again, data, size) != 0) {
        abort();
    }
    return 0;
}

size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed)
{
    size = LLVMFuzzerMutate(data, size, max_size);
    if (seed % 4u == 0u || size < FUZZ_POLICY_AT_TEXTS + HH_POLICY_CRC_BYTES) {
        return size; /* a quarter stay raw: the length and CRC checks get fuzzed too */
    }
    if ((seed >> 2) % 2u == 0u) {
        /* header_bytes from the text lengths, as the writer would put it */
        const size_t unpadded = FUZZ_POLICY_AT_TEXTS + data[FUZZ_POLICY_AT_ENCODING_LEN] +
                                ((size_t)data[FUZZ_POLICY_AT_SET_LEN] |
                                 ((size_t)data[FUZZ_POLICY_AT_SET_LEN + 1u] << 8));
        const size_t header = (unpadded + HH_POLICY_ALIGN - 1u) / HH_POLICY_ALIGN * HH_POLICY_ALIGN;
        data[FUZZ_POLICY_AT_HEADER_BYTES] = (uint8_t)header;
        data[FUZZ_POLICY_AT_HEADER_BYTES + 1u] = (uint8_t)(header >> 8);
    }
    fuzz_policy_seal(data, size);
    return size;
}
