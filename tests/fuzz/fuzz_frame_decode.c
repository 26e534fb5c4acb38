/* libFuzzer target: arbitrary bytes into the frame decoder, three ways:
 * proto_frame_decode (no key: v1 only), proto_frame_open under the fuzz
 * key without a replay window, and under the key with a window that has
 * heard the frame's sender. Aborts (a finding) if a rejected frame touched
 * the outputs (or the window), if a status is not a decode result, if an
 * accepted frame does not re-encode to exactly the input bytes, if a
 * receiver accepts a version it must not (v2 without a key, v1 with one),
 * or if a frame accepted once is accepted again after its counter was
 * recorded. Memory errors and UB are the sanitizers' findings.
 *
 * A custom mutator repairs the length field, the v2 tag (under the fuzz
 * key, with the sequence as the counter) and the CRC of most mutants, so
 * the fuzzer spends its time behind the CRC and MAC checks (routing, LCM
 * decoding, field checks) rather than on frames any CRC rejects. */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "swarmhh/proto/crc32.h"
#include "swarmhh/proto/frame.h"
#include "swarmhh/proto/siphash.h"

#include "fuzz_frame_key.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed);
size_t LLVMFuzzerMutate(uint8_t *data, size_t size, size_t max_size); /* libFuzzer's own */

#define SENTINEL 0xA5

/* One way of decoding: key NULL is proto_frame_decode. */
static void check_one(const uint8_t *data, size_t size, const proto_frame_key_t *key, proto_replay_t *replay)
{
    proto_frame_header_t hdr;
    proto_msg_t msg;
    uint32_t counter = 0xA5A5A5A5u;
    memset(&hdr, SENTINEL, sizeof hdr);
    memset(&msg, SENTINEL, sizeof msg);
    const proto_frame_header_t hdr_before = hdr;
    const proto_msg_t msg_before = msg;
    proto_replay_t replay_before;
    if (replay != NULL) {
        replay_before = *replay;
    }

    const proto_frame_status_t status = key == NULL ? proto_frame_decode(data, size, &hdr, &msg)
                                                    : proto_frame_open(data, size, key, replay, &hdr, &msg, &counter);
    if ((unsigned)status >= (unsigned)PROTO_FRAME_STATUS_COUNT) {
        abort();
    }
    if (replay != NULL && memcmp(replay, &replay_before, sizeof *replay) != 0) {
        abort(); /* opening never records */
    }
    if (status != PROTO_FRAME_OK) {
        /* No side effect on failure. */
        if (memcmp(&hdr, &hdr_before, sizeof hdr) != 0 || memcmp(&msg, &msg_before, sizeof msg) != 0 ||
            counter != 0xA5A5A5A5u) {
            abort();
        }
        /* Encode-only codes never come out of a decode of real bytes; a
         * receiver without a window never calls a frame replayed. */
        if (status == PROTO_FRAME_ERR_NO_SPACE || (status == PROTO_FRAME_ERR_ARG && data != NULL) ||
            (status == PROTO_FRAME_ERR_REPLAYED && replay == NULL)) {
            abort();
        }
        return;
    }

    /* Accepted: only the version this receiver takes, and canonical, so
     * encoding what was decoded gives back the same bytes. */
    const bool v2 = hdr.version == PROTO_FRAME_VERSION_2;
    if (v2 != (key != NULL) || !proto_type_is_radio((proto_type_t)hdr.type) ||
        hdr.payload_len + (v2 ? PROTO_FRAME_V2_OVERHEAD : PROTO_FRAME_OVERHEAD) != size) {
        abort();
    }
    uint8_t again[PROTO_FRAME_MAX];
    size_t len = 0;
    const proto_frame_status_t re = v2 ? proto_frame_encode_auth(&hdr, counter, key, &msg, again, sizeof again, &len)
                                       : proto_frame_encode(&hdr, &msg, again, sizeof again, &len);
    if (re != PROTO_FRAME_OK || len != size || memcmp(again, data, size) != 0) {
        abort();
    }
    /* Recorded, the same frame is a replay. */
    if (replay != NULL) {
        proto_replay_accept(replay, hdr.sender_id, counter);
        proto_frame_header_t h2;
        proto_msg_t m2;
        if (proto_frame_open(data, size, key, replay, &h2, &m2, NULL) != PROTO_FRAME_ERR_REPLAYED) {
            abort();
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    check_one(data, size, NULL, NULL);
    check_one(data, size, &fuzz_frame_key, NULL);
    /* A window that has heard the sender (if the header is there to read)
     * a little behind the frame's sequence, so inference and the window's
     * edges are exercised. */
    proto_replay_t replay;
    proto_replay_init(&replay);
    if (size >= PROTO_FRAME_HEADER_SIZE) {
        const uint16_t sender = (uint16_t)(data[0] << 8 | data[1]);
        const uint16_t sequence = (uint16_t)(data[4] << 8 | data[5]);
        proto_replay_accept(&replay, sender, (uint32_t)sequence - (uint32_t)(data[size - 1] % 80u));
    }
    check_one(data, size, &fuzz_frame_key, &replay);
    return 0;
}

size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed)
{
    size = LLVMFuzzerMutate(data, size, max_size);
    if (seed % 4u == 0u || size < PROTO_FRAME_OVERHEAD) {
        return size; /* a quarter stay raw: the size and CRC checks get fuzzed too */
    }
    const bool v2 = size >= PROTO_FRAME_V2_OVERHEAD && (data[2] >> 4) == PROTO_FRAME_VERSION_2 - 1u;
    const size_t payload_len = size - (v2 ? PROTO_FRAME_V2_OVERHEAD : PROTO_FRAME_OVERHEAD);
    if ((seed >> 2) % 2u == 0u && payload_len <= UINT16_MAX) {
        data[6] = (uint8_t)(payload_len >> 8);
        data[7] = (uint8_t)payload_len;
    }
    if (v2 && (seed >> 3) % 4u != 0u) {
        /* Re-sign (frame.h: the tag covers the frame and the counter's high
         * half, here 0: the counter is the sequence). */
        uint8_t m[PROTO_FRAME_MAX + 2u];
        const size_t n = PROTO_FRAME_HEADER_SIZE + payload_len;
        if (n <= PROTO_FRAME_MAX) {
            memcpy(m, data, n);
            m[n] = 0u;
            m[n + 1u] = 0u;
            const uint64_t tag = proto_siphash24(fuzz_frame_key.bytes, m, n + 2u);
            for (unsigned b = 0; b < PROTO_FRAME_TAG_SIZE; b++) {
                data[n + b] = (uint8_t)(tag >> (8u * b));
            }
        }
    }
    const uint32_t crc = proto_crc32(data, size - PROTO_FRAME_CRC_SIZE);
    data[size - 4] = (uint8_t)(crc >> 24);
    data[size - 3] = (uint8_t)(crc >> 16);
    data[size - 2] = (uint8_t)(crc >> 8);
    data[size - 1] = (uint8_t)crc;
    return size;
}
