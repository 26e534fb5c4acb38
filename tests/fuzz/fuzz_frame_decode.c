/* libFuzzer target: arbitrary bytes into proto_frame_decode. Aborts (a
 * finding) if a rejected frame touched the outputs, if a status is not a
 * decode result, or if an accepted frame does not re-encode to exactly the
 * input bytes. Memory errors and UB are the sanitizers' findings.
 *
 * A custom mutator repairs the length field and CRC of most mutants, so the
 * fuzzer spends its time behind the CRC check (routing, LCM decoding, field
 * checks) rather than on frames any CRC rejects. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "swarmhh/proto/crc32.h"
#include "swarmhh/proto/frame.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed);
size_t LLVMFuzzerMutate(uint8_t *data, size_t size, size_t max_size); /* libFuzzer's own */

#define SENTINEL 0xA5

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    proto_frame_header_t hdr;
    proto_msg_t msg;
    memset(&hdr, SENTINEL, sizeof hdr);
    memset(&msg, SENTINEL, sizeof msg);
    const proto_frame_header_t hdr_before = hdr;
    const proto_msg_t msg_before = msg;

    const proto_frame_status_t status = proto_frame_decode(data, size, &hdr, &msg);
    if ((unsigned)status >= (unsigned)PROTO_FRAME_STATUS_COUNT) {
        abort();
    }
    if (status != PROTO_FRAME_OK) {
        /* No side effect on failure. */
        if (memcmp(&hdr, &hdr_before, sizeof hdr) != 0 || memcmp(&msg, &msg_before, sizeof msg) != 0) {
            abort();
        }
        /* Encode-only codes never come out of a decode of real bytes. */
        if (status == PROTO_FRAME_ERR_NO_SPACE || (status == PROTO_FRAME_ERR_ARG && data != NULL)) {
            abort();
        }
        return 0;
    }

    /* Accepted: the frame is canonical, so encoding what was decoded gives
     * back the same bytes. */
    if (hdr.payload_len + PROTO_FRAME_OVERHEAD != size || !proto_type_is_radio((proto_type_t)hdr.type)) {
        abort();
    }
    uint8_t again[PROTO_FRAME_MAX];
    size_t len = 0;
    if (proto_frame_encode(&hdr, &msg, again, sizeof again, &len) != PROTO_FRAME_OK) {
        abort();
    }
    if (len != size || memcmp(again, data, size) != 0) {
        abort();
    }
    return 0;
}

size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed)
{
    size = LLVMFuzzerMutate(data, size, max_size);
    if (seed % 4u == 0u || size < PROTO_FRAME_OVERHEAD) {
        return size; /* a quarter stay raw: the size and CRC checks get fuzzed too */
    }
    const size_t payload_len = size - PROTO_FRAME_OVERHEAD;
    if ((seed >> 2) % 2u == 0u && payload_len <= UINT16_MAX) {
        data[6] = (uint8_t)(payload_len >> 8);
        data[7] = (uint8_t)payload_len;
    }
    const uint32_t crc = proto_crc32(data, size - PROTO_FRAME_CRC_SIZE);
    data[size - 4] = (uint8_t)(crc >> 24);
    data[size - 3] = (uint8_t)(crc >> 16);
    data[size - 2] = (uint8_t)(crc >> 8);
    data[size - 1] = (uint8_t)crc;
    return size;
}
