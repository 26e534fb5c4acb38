/* Seed writer for fuzz_nn_blob: valid blobs under the fuzzer's identity
 * (Fig. 6.1's 13-64-64-64-64-8 and smaller, per channel and per layer)
 * and near misses that fail one check each (another target, kind or
 * output count; a zero multiplier; a stale sequence; cut short), so the
 * fuzzer starts past the CRC and at every rejection.
 *   fuzz_nn_seeds <directory>        (the directory must exist) */
#include <stdio.h>
#include <string.h>

#include "fuzz_nn_common.h"
#include "nn_test_blob.h"

static uint32_t g_blob[FUZZ_NN_BUF_BYTES / 4u];
#define BLOB ((uint8_t *)g_blob)

static int write_seed(const char *dir, const char *name, size_t len, unsigned *written)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.nnmb", dir, name);
    FILE *f = fopen(path, "wb");
    if (len == 0u || f == NULL || fwrite(BLOB, 1, len, f) != len || fclose(f) != 0) {
        fprintf(stderr, "cannot write %s\n", path);
        return 1;
    }
    (*written)++;
    return 0;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s <directory>\n", argv[0]);
        return 2;
    }
    const char *dir = argv[1];
    unsigned written = 0;
    int bad = 0;
    nn_test_shape_t fig = nn_test_fig61();
    fig.sequence = 200u;
    bad |= write_seed(dir, "fig61_per_channel", nn_test_blob_write(&fig, 1u, BLOB, sizeof g_blob), &written);
    fig.quant = 1u;
    bad |= write_seed(dir, "fig61_per_layer", nn_test_blob_write(&fig, 2u, BLOB, sizeof g_blob), &written);
    const nn_test_shape_t small = { .layers = 2u, .sizes = { FUZZ_NN_IN, 5u, FUZZ_NN_OUT }, .quant = 2u,
                                    .target_kind = 1u, .target = FUZZ_NN_TARGET, .sequence = 101u };
    bad |= write_seed(dir, "small", nn_test_blob_write(&small, 3u, BLOB, sizeof g_blob), &written);
    const nn_test_shape_t one = { .layers = 1u, .sizes = { FUZZ_NN_IN, FUZZ_NN_OUT }, .quant = 1u,
                                  .target_kind = 1u, .target = FUZZ_NN_TARGET, .sequence = 102u };
    bad |= write_seed(dir, "one_layer", nn_test_blob_write(&one, 4u, BLOB, sizeof g_blob), &written);

    nn_test_shape_t s = small;
    s.target = "exploring,circling";
    bad |= write_seed(dir, "other_target", nn_test_blob_write(&s, 5u, BLOB, sizeof g_blob), &written);
    s = small;
    s.target_kind = 2u;
    bad |= write_seed(dir, "other_kind", nn_test_blob_write(&s, 6u, BLOB, sizeof g_blob), &written);
    s = small;
    s.sizes[2] = 9u;
    bad |= write_seed(dir, "other_outputs", nn_test_blob_write(&s, 7u, BLOB, sizeof g_blob), &written);
    s = small;
    s.sequence = 100u;
    bad |= write_seed(dir, "stale", nn_test_blob_write(&s, 8u, BLOB, sizeof g_blob), &written);
    const size_t len = nn_test_blob_write(&small, 9u, BLOB, sizeof g_blob);
    /* layer 0's first multiplier (H = 96; 5 rows of 16; 5 biases) set to 0 */
    nn_test_wr32(BLOB + 96u + 80u + 20u, 0u);
    nn_test_seal(BLOB, len);
    bad |= write_seed(dir, "zero_multiplier", len, &written);
    (void)nn_test_blob_write(&small, 9u, BLOB, sizeof g_blob);
    bad |= write_seed(dir, "cut_short", len - 7u, &written);
    printf("fuzz_nn_seeds: %u seeds in %s\n", written, dir);
    return bad ? 1 : 0;
}
