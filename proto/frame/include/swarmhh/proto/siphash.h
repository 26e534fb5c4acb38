/* SipHash-2-4 (Aumasson and Bernstein, "SipHash: a fast short-input PRF",
 * 2012): a keyed 64-bit PRF, the radio frames' MAC (frame.h, format v2).
 * The reference implementation's 64 published test vectors (key 00..0f,
 * messages 00, 00 01, ..., of length 0..63) are checked in
 * tests/unit/proto/frame/test_siphash.c. Plain C, no table, no state. */
#ifndef SWARMHH_PROTO_SIPHASH_H
#define SWARMHH_PROTO_SIPHASH_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PROTO_SIPHASH_KEY_SIZE 16u /* [bytes] k0 = key[0..7], k1 = key[8..15], little-endian */

/* SipHash-2-4 of data[0 .. len-1] under `key`. The reference's 8 output
 * bytes are this value little-endian. */
uint64_t proto_siphash24(const uint8_t key[PROTO_SIPHASH_KEY_SIZE], const uint8_t *data, size_t len);

#ifdef __cplusplus
}
#endif

#endif /* SWARMHH_PROTO_SIPHASH_H */
