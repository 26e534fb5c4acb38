/* Seed writer for fuzz_model_channel: record streams ([length][bytes]...)
 * of a valid blob newer than the acting one in its chunks, the same with a
 * chunk missing, with a byte of the blob flipped, and another robot's.
 *   fuzz_model_channel_seeds <directory>        (the directory must exist) */
#include <stdio.h>
#include <string.h>

#include "dqn_test_model.h"

#define K 8u
#define TARGET "exploring,circling,neighbourhood"

static uint8_t g_blob[2048u];
static hal_fake_t g_fake;

static int write_stream(const char *dir, const char *name, unsigned skip)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.chunks", dir, name);
    FILE *f = fopen(path, "wb");
    if (f == NULL) {
        return 1;
    }
    for (unsigned i = 0; i < g_fake.model_count; ++i) {
        if (i == skip) {
            continue;
        }
        const uint8_t len = (uint8_t)g_fake.model_rx[i].len;
        fwrite(&len, 1, 1, f);
        fwrite(g_fake.model_rx[i].bytes, 1, len, f);
    }
    return fclose(f) != 0;
}

static unsigned stream(uint16_t id, uint32_t seq, size_t flip)
{
    const size_t len = dqn_test_blob(K, NN_BLOB_TARGET_HEURISTICS, TARGET, seq, true, g_blob, sizeof g_blob);
    if (flip < len) {
        g_blob[flip] ^= 0x08u;
    }
    hal_fake_init(&g_fake);
    return dqn_test_send(&g_fake, id, seq, g_blob, len);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s <directory>\n", argv[0]);
        return 2;
    }
    int bad = 0;
    bad |= stream(3u, 101u, (size_t)-1) == 0u || write_stream(argv[1], "valid_newer", ~0u);
    bad |= stream(3u, 101u, (size_t)-1) == 0u || write_stream(argv[1], "chunk_missing", 1u);
    bad |= stream(3u, 101u, 100u) == 0u || write_stream(argv[1], "byte_flipped", ~0u);
    bad |= stream(4u, 101u, (size_t)-1) == 0u || write_stream(argv[1], "another_robot", ~0u);
    bad |= stream(3u, 50u, (size_t)-1) == 0u || write_stream(argv[1], "stale", ~0u);
    return bad ? 1 : 0;
}
