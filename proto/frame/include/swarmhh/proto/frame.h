/* The radio frame codec (DESIGN.md invariant 7): sender, channel, type,
 * sequence, length, an LCM payload and a CRC-32, and a decoder that rejects
 * malformed input with a distinct code and no side effect.
 *
 * Wire format, every multi-byte field big-endian (network order):
 *
 *   offset  size  field
 *   0       2     sender_id    u16, the sender's robot id (hal_robot_id)
 *   2       1     channel      u8, a proto_channel_t
 *   3       1     type         u8, a proto_type_t (radio types only)
 *   4       2     sequence     u16, the sender's counter; the codec does not interpret it
 *   6       2     payload_len  u16, n = bytes of payload, at most PROTO_PAYLOAD_MAX
 *   8       n     payload      the LCM encoding of the type (payload.h)
 *   8+n     4     crc32        CRC-32/ISO-HDLC (crc32.h) of bytes 0 .. 8+n-1
 *
 * A whole frame is at most PROTO_FRAME_MAX bytes, the HAL's
 * HAL_RADIO_FRAME_MAX. Each radio type belongs to one channel
 * (proto_type_channel); a frame whose type is not of its channel is
 * rejected, and telemetry types never travel in frames. */
#ifndef SWARMHH_PROTO_FRAME_H
#define SWARMHH_PROTO_FRAME_H

#include <stddef.h>
#include <stdint.h>

#include "swarmhh/proto/payload.h"
#include "swarmhh/proto/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define PROTO_FRAME_MAX 128u        /* [bytes] whole frame; equals HAL_RADIO_FRAME_MAX */
#define PROTO_FRAME_HEADER_SIZE 8u  /* [bytes] */
#define PROTO_FRAME_CRC_SIZE 4u     /* [bytes] */
#define PROTO_FRAME_OVERHEAD (PROTO_FRAME_HEADER_SIZE + PROTO_FRAME_CRC_SIZE)
/* PROTO_PAYLOAD_MAX (payload.h) is PROTO_FRAME_MAX - PROTO_FRAME_OVERHEAD. */

/* The header fields, in host order. */
typedef struct proto_frame_header {
    uint16_t sender_id;   /* robot id, 0 .. 65534 */
    uint8_t channel;      /* proto_channel_t */
    uint8_t type;         /* proto_type_t */
    uint16_t sequence;    /* chosen by the sender */
    uint16_t payload_len; /* [bytes]; set by decode, ignored (computed) by encode */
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
 * BAD_CHANNEL, UNKNOWN_TYPE, WRONG_CHANNEL, PAYLOAD, FIELD_RANGE. */
proto_frame_status_t proto_frame_decode(const uint8_t *buf, size_t len,
                                        proto_frame_header_t *hdr_out, proto_msg_t *msg_out);

#ifdef __cplusplus
}
#endif

#endif /* SWARMHH_PROTO_FRAME_H */
