/* Seed writer for fuzz_frame_decode: one valid frame file per radio type,
 * sample variant and format version (v2 under the fuzz key), so the fuzzer
 * starts past the CRC, MAC and fingerprint checks.
 *   fuzz_frame_seeds <directory>        (the directory must exist) */
#include <stdio.h>
#include <stdlib.h>

#include "proto_samples.h"
#include "swarmhh/proto/frame.h"

#include "fuzz_frame_key.h"

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s <directory>\n", argv[0]);
        return 2;
    }
    unsigned written = 0;
    for (int t = 0; t < (int)PROTO_TYPE_RADIO_COUNT; t++) {
        for (unsigned v = 0; v < PROTO_SAMPLE_VARIANTS; v++) {
            proto_msg_t msg;
            proto_sample((proto_type_t)t, v, &msg);
            const proto_frame_header_t hdr =
                proto_frame_header_for((proto_type_t)t, (uint16_t)(1u + v), (uint16_t)(100u * v));
            for (unsigned version = PROTO_FRAME_VERSION_1; version <= PROTO_FRAME_VERSION_2; version++) {
                uint8_t frame[PROTO_FRAME_MAX];
                size_t len = 0;
                const proto_frame_status_t status =
                    version == PROTO_FRAME_VERSION_1
                        ? proto_frame_encode(&hdr, &msg, frame, sizeof frame, &len)
                        : proto_frame_encode_auth(&hdr, hdr.sequence, &fuzz_frame_key, &msg, frame, sizeof frame, &len);
                if (status != PROTO_FRAME_OK) {
                    fprintf(stderr, "encode %s/%u v%u: %s\n", proto_sample_type_name((proto_type_t)t), v, version,
                            proto_frame_status_str(status));
                    return 1;
                }
                char path[4096];
                snprintf(path, sizeof path, "%s/%s_%u_v%u.frame", argv[1], proto_sample_type_name((proto_type_t)t), v,
                         version);
                FILE *f = fopen(path, "wb");
                if (f == NULL || fwrite(frame, 1, len, f) != len || fclose(f) != 0) {
                    fprintf(stderr, "cannot write %s\n", path);
                    return 1;
                }
                written++;
            }
        }
    }
    printf("fuzz_frame_seeds: %u frames in %s\n", written, argv[1]);
    return 0;
}
