/* The radio frame codec: header and CRC-32 around an LCM payload (frame.h
 * has the wire format). */
#include "swarmhh/proto/frame.h"

#include <assert.h>
#include <string.h>

#include "swarmhh/proto/crc32.h"

static_assert(PROTO_PAYLOAD_MAX == PROTO_FRAME_MAX - PROTO_FRAME_OVERHEAD,
              "a payload fills at most one frame");
static_assert(PROTO_PAYLOAD_MAX <= UINT16_MAX, "payload_len is a u16");

/* Byte offsets in the header (frame.h). */
enum {
    OFF_SENDER = 0,
    OFF_CHANNEL = 2,
    OFF_TYPE = 3,
    OFF_SEQUENCE = 4,
    OFF_PAYLOAD_LEN = 6,
};

static void put_u16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)(v >> 8);
    p[1] = (uint8_t)v;
}

static void put_u32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

static uint16_t get_u16(const uint8_t *p) { return (uint16_t)((unsigned)p[0] << 8 | p[1]); }

static uint32_t get_u32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | (uint32_t)p[3];
}

/* Whether `type` may travel on `channel`, both as read off the wire. */
static proto_frame_status_t check_route(uint8_t channel, uint8_t type)
{
    if (channel >= (unsigned)PROTO_CHANNEL_COUNT) {
        return PROTO_FRAME_ERR_BAD_CHANNEL;
    }
    if (type >= (unsigned)PROTO_TYPE_COUNT) {
        return PROTO_FRAME_ERR_UNKNOWN_TYPE;
    }
    if (proto_type_channel((proto_type_t)type) != (proto_channel_t)channel) {
        return PROTO_FRAME_ERR_WRONG_CHANNEL;
    }
    return PROTO_FRAME_OK;
}

proto_frame_header_t proto_frame_header_for(proto_type_t type, uint16_t sender_id,
                                            uint16_t sequence)
{
    proto_frame_header_t hdr = {
        .sender_id = sender_id,
        .channel = (uint8_t)proto_type_channel(type),
        .type = (uint8_t)type,
        .sequence = sequence,
        .payload_len = 0,
    };
    return hdr;
}

proto_frame_status_t proto_frame_encode(const proto_frame_header_t *hdr, const void *msg,
                                        uint8_t *buf, size_t cap, size_t *len_out)
{
    if (hdr == NULL || msg == NULL || buf == NULL || len_out == NULL) {
        return PROTO_FRAME_ERR_ARG;
    }
    proto_frame_status_t status = check_route(hdr->channel, hdr->type);
    if (status != PROTO_FRAME_OK) {
        return status;
    }
    /* Build the frame locally so buf is written only on success. */
    uint8_t frame[PROTO_FRAME_MAX];
    size_t payload_len = 0;
    status = proto_payload_encode((proto_type_t)hdr->type, msg, frame + PROTO_FRAME_HEADER_SIZE,
                                  PROTO_PAYLOAD_MAX, &payload_len);
    if (status != PROTO_FRAME_OK) {
        return status; /* NO_SPACE here would mean a type outgrew the frame */
    }
    const size_t len = PROTO_FRAME_OVERHEAD + payload_len;
    if (len > cap) {
        return PROTO_FRAME_ERR_NO_SPACE;
    }
    put_u16(frame + OFF_SENDER, hdr->sender_id);
    frame[OFF_CHANNEL] = hdr->channel;
    frame[OFF_TYPE] = hdr->type;
    put_u16(frame + OFF_SEQUENCE, hdr->sequence);
    put_u16(frame + OFF_PAYLOAD_LEN, (uint16_t)payload_len);
    const size_t crc_at = PROTO_FRAME_HEADER_SIZE + payload_len;
    put_u32(frame + crc_at, proto_crc32(frame, crc_at));

    memcpy(buf, frame, len);
    *len_out = len;
    return PROTO_FRAME_OK;
}

proto_frame_status_t proto_frame_decode(const uint8_t *buf, size_t len,
                                        proto_frame_header_t *hdr_out, proto_msg_t *msg_out)
{
    if (buf == NULL || hdr_out == NULL || msg_out == NULL) {
        return PROTO_FRAME_ERR_ARG;
    }
    /* Sizes first: nothing beyond buf[len-1] is read. */
    if (len > PROTO_FRAME_MAX) {
        return PROTO_FRAME_ERR_OVERSIZED;
    }
    if (len < PROTO_FRAME_OVERHEAD) {
        return PROTO_FRAME_ERR_TRUNCATED;
    }
    proto_frame_header_t hdr = {
        .sender_id = get_u16(buf + OFF_SENDER),
        .channel = buf[OFF_CHANNEL],
        .type = buf[OFF_TYPE],
        .sequence = get_u16(buf + OFF_SEQUENCE),
        .payload_len = get_u16(buf + OFF_PAYLOAD_LEN),
    };
    if (hdr.payload_len > PROTO_PAYLOAD_MAX) {
        return PROTO_FRAME_ERR_OVERSIZED;
    }
    const size_t expected = PROTO_FRAME_OVERHEAD + hdr.payload_len;
    if (len < expected) {
        return PROTO_FRAME_ERR_TRUNCATED;
    }
    if (len > expected) {
        return PROTO_FRAME_ERR_LENGTH_MISMATCH;
    }
    /* Integrity before meaning: a damaged frame reads as CORRUPTED, whatever
     * its damaged fields now say. */
    const size_t crc_at = PROTO_FRAME_HEADER_SIZE + hdr.payload_len;
    if (get_u32(buf + crc_at) != proto_crc32(buf, crc_at)) {
        return PROTO_FRAME_ERR_CORRUPTED;
    }
    proto_frame_status_t status = check_route(hdr.channel, hdr.type);
    if (status != PROTO_FRAME_OK) {
        return status;
    }
    proto_msg_t msg;
    status = proto_payload_decode((proto_type_t)hdr.type, buf + PROTO_FRAME_HEADER_SIZE,
                                  hdr.payload_len, &msg);
    if (status != PROTO_FRAME_OK) {
        return status;
    }
    *hdr_out = hdr;
    *msg_out = msg;
    return PROTO_FRAME_OK;
}
