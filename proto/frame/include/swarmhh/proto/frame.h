/* The radio frame codec (DESIGN.md invariant 7): sender, channel, type,
 * sequence, length, an LCM payload and a CRC-32, and a decoder that rejects
 * malformed input with a distinct code and no side effect. Two versions of
 * the format share the header; version 2 adds a keyed MAC (docs/security.md).
 *
 * Wire format, every multi-byte field big-endian (network order) unless
 * said otherwise:
 *
 *   offset  size  field
 *   0       2     sender_id    u16, the sender's robot id (hal_robot_id)
 *   2       1     version | channel: high nibble the format version - 1
 *                              (0: v1, 1: v2), low nibble a proto_channel_t.
 *                              v1 predates the nibble: its channel byte was
 *                              always < 16, so every v1 frame reads as v1.
 *   3       1     type         u8, a proto_type_t (radio types only)
 *   4       2     sequence     u16; v1: the sender's counter, not interpreted;
 *                              v2: the low 16 bits of the sender's 32-bit
 *                              frame counter (replay.h infers the high 16)
 *   6       2     payload_len  u16, n = bytes of payload, at most
 *                              PROTO_PAYLOAD_MAX (v1), PROTO_FRAME_V2_PAYLOAD_MAX (v2)
 *   8       n     payload      the LCM encoding of the type (payload.h)
 *   v1:
 *   8+n     4     crc32        CRC-32/ISO-HDLC (crc32.h) of bytes 0 .. 8+n-1
 *   v2:
 *   8+n     8     tag          SipHash-2-4 (siphash.h) under the swarm key of
 *                              bytes 0 .. 8+n-1 followed by the counter's high
 *                              16 bits (2 bytes), the 64-bit output
 *                              little-endian, untruncated
 *   16+n    4     crc32        of bytes 0 .. 16+n-1
 *
 * v2 keeps the CRC beside the MAC so a receiver tells noise (CORRUPTED)
 * from forgery or a wrong key (BAD_MAC) in its counts. A whole frame is at
 * most PROTO_FRAME_MAX bytes, the HAL's HAL_RADIO_FRAME_MAX. Each radio
 * type belongs to one channel (proto_type_channel); a frame whose type is
 * not of its channel is rejected, and telemetry types never travel in
 * frames. */
#ifndef SWARMHH_PROTO_FRAME_H
#define SWARMHH_PROTO_FRAME_H

#include <stddef.h>
#include <stdint.h>

#include "swarmhh/proto/payload.h"
#include "swarmhh/proto/replay.h"
#include "swarmhh/proto/siphash.h"
#include "swarmhh/proto/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define PROTO_FRAME_MAX 128u        /* [bytes] whole frame; equals HAL_RADIO_FRAME_MAX */
#define PROTO_FRAME_HEADER_SIZE 8u  /* [bytes] */
#define PROTO_FRAME_CRC_SIZE 4u     /* [bytes] */
#define PROTO_FRAME_OVERHEAD (PROTO_FRAME_HEADER_SIZE + PROTO_FRAME_CRC_SIZE)
/* PROTO_PAYLOAD_MAX (payload.h) is PROTO_FRAME_MAX - PROTO_FRAME_OVERHEAD. */
#define PROTO_FRAME_TAG_SIZE 8u     /* [bytes] v2's MAC tag */
#define PROTO_FRAME_V2_OVERHEAD (PROTO_FRAME_OVERHEAD + PROTO_FRAME_TAG_SIZE)
#define PROTO_FRAME_V2_PAYLOAD_MAX (PROTO_FRAME_MAX - PROTO_FRAME_V2_OVERHEAD) /* [bytes] */

/* Format versions (the high nibble of byte 2, plus one). */
#define PROTO_FRAME_VERSION_1 1u    /* CRC only */
#define PROTO_FRAME_VERSION_2 2u    /* SipHash-2-4 tag and CRC */

/* The per-swarm key of v2 frames (hal_radio_key provides it). */
typedef struct proto_frame_key {
    uint8_t bytes[PROTO_SIPHASH_KEY_SIZE];
} proto_frame_key_t;

/* The header fields, in host order. */
typedef struct proto_frame_header {
    uint16_t sender_id;   /* robot id, 0 .. 65534 */
    uint8_t channel;      /* proto_channel_t */
    uint8_t type;         /* proto_type_t */
    uint16_t sequence;    /* chosen by the sender */
    uint16_t payload_len; /* [bytes]; set by decode, ignored (computed) by encode */
    uint8_t version;      /* PROTO_FRAME_VERSION_*; set by decode, ignored by encode */
} proto_frame_header_t;

/* A header for a message of radio `type`, on that type's channel, with
 * payload_len 0 (encode computes it). For a telemetry or unknown type the
 * channel is PROTO_CHANNEL_COUNT, which encode rejects as BAD_CHANNEL. */
proto_frame_header_t proto_frame_header_for(proto_type_t type, uint16_t sender_id,
                                            uint16_t sequence);

/* Encodes one frame: hdr (payload_len ignored) and `msg`, a pointer to the
 * struct of hdr->type (e.g. a swarmhh_radio_voting_t for
 * PROTO_TYPE_VOTING, or a proto_msg_t), into buf[0 .. cap-1]; sets *len_out
 * to the frame length. The fields are validated as proto_payload_validate
 * does, so nothing is sent that a receiver would reject. On failure neither
 * buf nor *len_out is touched. Errors: ARG, BAD_CHANNEL, UNKNOWN_TYPE,
 * WRONG_CHANNEL, FIELD_RANGE, NO_SPACE. */
proto_frame_status_t proto_frame_encode(const proto_frame_header_t *hdr, const void *msg,
                                        uint8_t *buf, size_t cap, size_t *len_out);

/* Decodes the frame buf[0 .. len-1]: on PROTO_FRAME_OK, *hdr_out holds the
 * header and the member of *msg_out named by hdr_out->type the message. On
 * any failure neither *hdr_out nor *msg_out is touched. Checks, in order:
 * ARG, OVERSIZED (len > PROTO_FRAME_MAX), TRUNCATED (len < overhead),
 * OVERSIZED (payload_len > PROTO_PAYLOAD_MAX), TRUNCATED (len < the frame
 * payload_len announces), LENGTH_MISMATCH (len > that), CORRUPTED (CRC),
 * BAD_CHANNEL, UNKNOWN_TYPE, WRONG_CHANNEL, PAYLOAD, FIELD_RANGE; a frame
 * of an unknown version is BAD_VERSION (proto_frame_open has the order). */
proto_frame_status_t proto_frame_decode(const uint8_t *buf, size_t len,
                                        proto_frame_header_t *hdr_out, proto_msg_t *msg_out);
/* (proto_frame_decode is proto_frame_open with no key: it accepts v1
 * frames only and refuses a v2 frame, which it cannot verify, as BAD_MAC.) */

/* Encodes a v2 frame as proto_frame_encode does a v1 one, under `key`,
 * with the sender's 32-bit frame `counter` (hdr->sequence is ignored: the
 * wire carries counter's low 16 bits, the MAC covers all 32). A sender
 * never uses a counter twice under one key. Errors: those of
 * proto_frame_encode (ARG also for a NULL key). */
proto_frame_status_t proto_frame_encode_auth(const proto_frame_header_t *hdr, uint32_t counter,
                                             const proto_frame_key_t *key, const void *msg, uint8_t *buf,
                                             size_t cap, size_t *len_out);

/* Decodes and, with a key, authenticates the frame buf[0 .. len-1].
 * key NULL: v1 frames only (a v2 frame is BAD_MAC). key set: v2 frames
 * only (a v1 frame, which carries no MAC, is BAD_MAC); the counter is
 * inferred from `replay` (replay.h; NULL: the sequence itself, and no
 * replay check), the tag checked (BAD_MAC) and then the counter
 * (REPLAYED), all before the payload is decoded. On PROTO_FRAME_OK,
 * *hdr_out, *msg_out and, if not NULL, *counter_out (v1: the sequence)
 * are set; the caller then records the counter (proto_replay_accept). On
 * any failure nothing is written. Checks, in order: ARG, OVERSIZED (len >
 * PROTO_FRAME_MAX), TRUNCATED (len < PROTO_FRAME_OVERHEAD), BAD_VERSION,
 * TRUNCATED (len < the version's overhead), OVERSIZED (payload_len >
 * the version's maximum), TRUNCATED, LENGTH_MISMATCH, CORRUPTED,
 * BAD_CHANNEL, UNKNOWN_TYPE, WRONG_CHANNEL, BAD_MAC, REPLAYED, PAYLOAD,
 * FIELD_RANGE. */
proto_frame_status_t proto_frame_open(const uint8_t *buf, size_t len, const proto_frame_key_t *key,
                                      const proto_replay_t *replay, proto_frame_header_t *hdr_out,
                                      proto_msg_t *msg_out, uint32_t *counter_out);

#ifdef __cplusplus
}
#endif

#endif /* SWARMHH_PROTO_FRAME_H */
