/* libFuzzer target: arbitrary bytes offered to a model holder (nn_model.h)
 * that already acts on a valid model. Aborts (a finding) if a status is
 * not an offer's, if a rejected offer changed the acting network, its
 * buffer or its outputs, if the header's own parse and the offer disagree,
 * or if an accepted blob's network, once committed, reads outside its
 * buffer (the sanitizers), has a shape other than the identity's, or
 * gives outputs other than the plain-C kernel's. Then the holder is reset.
 *
 * A custom mutator repairs header_bytes, total_bytes and the CRC of most
 * mutants, so the fuzzer spends its time behind the CRC (padding, the
 * quantisation ranges, the identity) rather than on blobs any CRC refuses.
 * The seeds (fuzz_nn_seeds) are written under the same identity. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_nn_common.h"
#include "hh_policy.h"
#include "nn_model.h"
#include "nn_test_blob.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed);
size_t LLVMFuzzerMutate(uint8_t *data, size_t size, size_t max_size); /* libFuzzer's own */

/* A fuzzer is the caller: static storage is its own business. */
static uint32_t g_a[FUZZ_NN_BUF_BYTES / 4u];
static uint32_t g_b[FUZZ_NN_BUF_BYTES / 4u];
static uint32_t g_first[FUZZ_NN_BUF_BYTES / 4u];
static size_t g_first_len;

static void forward(const nn_net_t *net, uint32_t bits, int8_t *out, int8_t *out_portable)
{
    int8_t in[FUZZ_NN_IN];
    nn_input_from_bits(bits, FUZZ_NN_IN, 127, in);
    int8_t scratch[NN_SCRATCH_BYTES_MAX];
    if (!nn_net_forward(net, in, out, scratch, sizeof scratch)) {
        abort();
    }
    /* the same network, layer by layer, on the plain-C kernel */
    int8_t a[NN_STRIDE(NN_WIDTH_MAX)] = { 0 };
    int8_t b[NN_STRIDE(NN_WIDTH_MAX)] = { 0 };
    memcpy(a, in, sizeof in);
    for (uint8_t l = 0; l < net->layers; ++l) {
        nn_dense_s8_portable(&net->layer[l], a, b);
        memset(a, 0, sizeof a);
        memcpy(a, b, net->layer[l].n_out);
    }
    memcpy(out_portable, a, FUZZ_NN_OUT);
}

static void setup(nn_model_t *m)
{
    const nn_blob_identity_t id = fuzz_nn_identity();
    if (g_first_len == 0u) {
        const nn_test_shape_t s = { .layers = 2u, .sizes = { FUZZ_NN_IN, 16u, FUZZ_NN_OUT }, .quant = 2u,
                                    .target_kind = 1u, .target = FUZZ_NN_TARGET, .sequence = 100u };
        g_first_len = nn_test_blob_write(&s, 1000u, (uint8_t *)g_first, sizeof g_first);
    }
    if (!nn_model_init(m, &id, g_a, g_b, sizeof g_a) ||
        nn_model_offer(m, (const uint8_t *)g_first, g_first_len) != NN_BLOB_OK || !nn_model_commit(m)) {
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    nn_model_t m;
    setup(&m);
    const nn_net_t *acting = nn_model_current(&m);
    int8_t before[FUZZ_NN_OUT];
    int8_t ref[FUZZ_NN_OUT];
    forward(acting, 0x155Au, before, ref);
    const uint8_t active = m.active;

    const nn_blob_status_t status = nn_model_offer(&m, data, size);
    if ((unsigned)status >= (unsigned)NN_BLOB_STATUS_COUNT || (status == NN_BLOB_ERR_ARG && data != NULL)) {
        abort();
    }
    if (status != NN_BLOB_OK) {
        int8_t after[FUZZ_NN_OUT];
        if (m.rejected != 1u || m.rejected_by[status] != 1u || nn_model_commit(&m) ||
            nn_model_current(&m) != acting || m.active != active ||
            memcmp(m.buf[active], g_first, g_first_len) != 0) {
            abort();
        }
        forward(acting, 0x155Au, after, ref);
        if (memcmp(before, after, sizeof before) != 0) {
            abort();
        }
        return 0;
    }
    /* Accepted: it parses the same on its own, and acts after the commit. */
    nn_net_t net;
    nn_blob_header_t h;
    const nn_blob_identity_t id = fuzz_nn_identity();
    if (nn_blob_parse((const uint8_t *)m.buf[active ^ 1u], size, &id, &net, &h) != NN_BLOB_OK ||
        h.total_bytes != size || h.sequence <= 100u || !nn_model_commit(&m)) {
        abort();
    }
    const nn_net_t *now = nn_model_current(&m);
    if (now == acting || nn_net_inputs(now) != FUZZ_NN_IN || nn_net_outputs(now) != FUZZ_NN_OUT) {
        abort();
    }
    for (uint32_t bits = 0; bits < 8u; ++bits) {
        int8_t out[FUZZ_NN_OUT];
        forward(now, bits * 1021u, out, ref);
        if (memcmp(out, ref, sizeof out) != 0) {
            abort();
        }
    }
    return 0;
}

size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed)
{
    size = LLVMFuzzerMutate(data, size, max_size);
    if (seed % 4u == 0u || size < NN_BLOB_FIXED_HEADER_BYTES + NN_BLOB_CRC_BYTES) {
        return size; /* a quarter stay raw: the length and CRC checks get fuzzed too */
    }
    if ((seed >> 2) % 2u == 0u) {
        /* header_bytes and total_bytes as the writer would put them */
        const size_t tlen = (size_t)data[FUZZ_NN_AT_TARGET_LEN] | ((size_t)data[FUZZ_NN_AT_TARGET_LEN + 1u] << 8);
        const size_t header = (NN_BLOB_FIXED_HEADER_BYTES + tlen + 3u) / 4u * 4u;
        nn_test_wr16(data + FUZZ_NN_AT_HEADER_BYTES, (uint32_t)header);
        nn_test_wr32(data + FUZZ_NN_AT_TOTAL_BYTES, (uint32_t)size);
    }
    nn_test_seal(data, size);
    return size;
}
