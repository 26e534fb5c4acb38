/* Result codes of the payload and frame codecs: one distinct code per way a
 * frame can be malformed, so a receiver can count each kind. */
#ifndef SWARMHH_PROTO_STATUS_H
#define SWARMHH_PROTO_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/* Decode checks run in the order proto_frame_open (frame.h) lists and the
 * first failing one is reported; values are appended, never renumbered. */
typedef enum proto_frame_status {
    PROTO_FRAME_OK = 0,
    PROTO_FRAME_ERR_ARG,             /* a NULL pointer (caller bug) */
    PROTO_FRAME_ERR_NO_SPACE,        /* encode: output buffer smaller than the frame */
    PROTO_FRAME_ERR_OVERSIZED,       /* longer than PROTO_FRAME_MAX, or payload length field > the version's maximum (frame.h) */
    PROTO_FRAME_ERR_TRUNCATED,       /* shorter than the version's header and trailer, or than the payload length field says */
    PROTO_FRAME_ERR_LENGTH_MISMATCH, /* bytes after the CRC the length field announces */
    PROTO_FRAME_ERR_CORRUPTED,       /* CRC-32 mismatch */
    PROTO_FRAME_ERR_BAD_CHANNEL,     /* channel is not a proto_channel_t */
    PROTO_FRAME_ERR_UNKNOWN_TYPE,    /* type is not a proto_type_t */
    PROTO_FRAME_ERR_WRONG_CHANNEL,   /* the type never travels on that channel (telemetry: never on the radio) */
    PROTO_FRAME_ERR_PAYLOAD,         /* LCM decode failed: fingerprint mismatch, payload too short or too long */
    PROTO_FRAME_ERR_FIELD_RANGE,     /* a field outside the range its .lcm file documents */
    PROTO_FRAME_ERR_BAD_VERSION,     /* the format version (frame.h, byte 2's high nibble) is unknown */
    PROTO_FRAME_ERR_BAD_MAC,         /* v2: tag mismatch (forged, damaged, or another key); or a frame the receiver cannot verify (v2 with no key) or must not accept unverified (v1 with a key) */
    PROTO_FRAME_ERR_REPLAYED,        /* v2: a counter already accepted from that sender, or below its window (replay.h) */
    PROTO_FRAME_STATUS_COUNT
} proto_frame_status_t;

/* A short constant English name of `status` ("ok", "truncated", ...);
 * "unknown status" for a value outside the enum. Never NULL. */
const char *proto_frame_status_str(proto_frame_status_t status);

#ifdef __cplusplus
}
#endif

#endif /* SWARMHH_PROTO_STATUS_H */
