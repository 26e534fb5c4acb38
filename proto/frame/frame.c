/* The radio frame codec: header and CRC-32 around an LCM payload, and in
 * v2 a SipHash-2-4 tag checked before the payload is read (frame.h has the
 * wire format). */
#include "swarmhh/proto/frame.h"

#include <assert.h>
#include <stdbool.h>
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
        .version = PROTO_FRAME_VERSION_1,
    };
    return hdr;
}

/* The channel byte (frame.h): version nibble over channel nibble. */
#define CHANNEL_NIBBLE_MASK 0x0Fu
#define VERSION_SHIFT 4u
#define COUNTER_HI_SIZE 2u /* [bytes] the counter's high half, MACed after the frame */

static_assert(PROTO_CHANNEL_COUNT <= CHANNEL_NIBBLE_MASK + 1u, "a channel fits its nibble");

static uint8_t channel_byte(uint8_t version, uint8_t channel)
{
    return (uint8_t)((unsigned)(version - 1u) << VERSION_SHIFT | channel);
}

/* The tag of frame[0 .. n-1] with the counter's high half after it (frame.h);
 * frame has room for COUNTER_HI_SIZE bytes past n, which it clobbers. */
static uint64_t frame_tag(const proto_frame_key_t *key, uint8_t *frame, size_t n, uint32_t counter)
{
    put_u16(frame + n, (uint16_t)(counter >> 16));
    return proto_siphash24(key->bytes, frame, n + COUNTER_HI_SIZE);
}

static void put_le64(uint8_t *p, uint64_t v)
{
    for (unsigned i = 0; i < 8u; i++) {
        p[i] = (uint8_t)(v >> (8u * i));
    }
}

/* Encodes version `version` of the frame (v2: `key`, `counter`). */
static proto_frame_status_t encode(const proto_frame_header_t *hdr, uint8_t version, uint32_t counter,
                                   const proto_frame_key_t *key, const void *msg, uint8_t *buf, size_t cap,
                                   size_t *len_out)
{
    if (hdr == NULL || msg == NULL || buf == NULL || len_out == NULL) {
        return PROTO_FRAME_ERR_ARG;
    }
    proto_frame_status_t status = check_route(hdr->channel, hdr->type);
    if (status != PROTO_FRAME_OK) {
        return status;
    }
    const bool v2 = version == PROTO_FRAME_VERSION_2;
    /* Build the frame locally so buf is written only on success (room for
     * the counter's high half past the payload while the tag is computed). */
    uint8_t frame[PROTO_FRAME_MAX + COUNTER_HI_SIZE];
    size_t payload_len = 0;
    status = proto_payload_encode((proto_type_t)hdr->type, msg, frame + PROTO_FRAME_HEADER_SIZE,
                                  v2 ? PROTO_FRAME_V2_PAYLOAD_MAX : PROTO_PAYLOAD_MAX, &payload_len);
    if (status != PROTO_FRAME_OK) {
        return status; /* NO_SPACE here would mean a type outgrew the frame */
    }
    const size_t len = (v2 ? PROTO_FRAME_V2_OVERHEAD : PROTO_FRAME_OVERHEAD) + payload_len;
    if (len > cap) {
        return PROTO_FRAME_ERR_NO_SPACE;
    }
    put_u16(frame + OFF_SENDER, hdr->sender_id);
    frame[OFF_CHANNEL] = channel_byte(version, hdr->channel);
    frame[OFF_TYPE] = hdr->type;
    put_u16(frame + OFF_SEQUENCE, v2 ? (uint16_t)counter : hdr->sequence);
    put_u16(frame + OFF_PAYLOAD_LEN, (uint16_t)payload_len);
    size_t crc_at = PROTO_FRAME_HEADER_SIZE + payload_len;
    if (v2) {
        put_le64(frame + crc_at, frame_tag(key, frame, crc_at, counter));
        crc_at += PROTO_FRAME_TAG_SIZE;
    }
    put_u32(frame + crc_at, proto_crc32(frame, crc_at));

    memcpy(buf, frame, len);
    *len_out = len;
    return PROTO_FRAME_OK;
}

proto_frame_status_t proto_frame_encode(const proto_frame_header_t *hdr, const void *msg,
                                        uint8_t *buf, size_t cap, size_t *len_out)
{
    return encode(hdr, PROTO_FRAME_VERSION_1, 0u, NULL, msg, buf, cap, len_out);
}

proto_frame_status_t proto_frame_encode_auth(const proto_frame_header_t *hdr, uint32_t counter,
                                             const proto_frame_key_t *key, const void *msg, uint8_t *buf,
                                             size_t cap, size_t *len_out)
{
    if (key == NULL) {
        return PROTO_FRAME_ERR_ARG;
    }
    return encode(hdr, PROTO_FRAME_VERSION_2, counter, key, msg, buf, cap, len_out);
}

/* The MAC and replay checks of a v2 frame buf[0 .. n + tag) whose header
 * is hdr; *counter_out the inferred counter. */
static proto_frame_status_t authenticate(const uint8_t *buf, size_t n, const proto_frame_header_t *hdr,
                                         const proto_frame_key_t *key, const proto_replay_t *replay,
                                         uint32_t *counter_out)
{
    const uint32_t counter =
        replay != NULL ? proto_replay_infer(replay, hdr->sender_id, hdr->sequence) : hdr->sequence;
    uint8_t m[PROTO_FRAME_MAX + COUNTER_HI_SIZE];
    memcpy(m, buf, n);
    const uint64_t want = frame_tag(key, m, n, counter);
    /* Every tag byte compared, whatever the first mismatch: no early exit
     * that would time the tag byte by byte. */
    uint8_t diff = 0;
    for (unsigned i = 0; i < PROTO_FRAME_TAG_SIZE; i++) {
        diff |= (uint8_t)(buf[n + i] ^ (uint8_t)(want >> (8u * i)));
    }
    if (diff != 0u) {
        return PROTO_FRAME_ERR_BAD_MAC;
    }
    if (replay != NULL) {
        const proto_frame_status_t status = proto_replay_check(replay, hdr->sender_id, counter);
        if (status != PROTO_FRAME_OK) {
            return status;
        }
    }
    *counter_out = counter;
    return PROTO_FRAME_OK;
}

proto_frame_status_t proto_frame_open(const uint8_t *buf, size_t len, const proto_frame_key_t *key,
                                      const proto_replay_t *replay, proto_frame_header_t *hdr_out,
                                      proto_msg_t *msg_out, uint32_t *counter_out)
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
        .channel = (uint8_t)(buf[OFF_CHANNEL] & CHANNEL_NIBBLE_MASK),
        .type = buf[OFF_TYPE],
        .sequence = get_u16(buf + OFF_SEQUENCE),
        .payload_len = get_u16(buf + OFF_PAYLOAD_LEN),
        .version = (uint8_t)((buf[OFF_CHANNEL] >> VERSION_SHIFT) + 1u),
    };
    if (hdr.version != PROTO_FRAME_VERSION_1 && hdr.version != PROTO_FRAME_VERSION_2) {
        return PROTO_FRAME_ERR_BAD_VERSION;
    }
    const bool v2 = hdr.version == PROTO_FRAME_VERSION_2;
    const size_t overhead = v2 ? PROTO_FRAME_V2_OVERHEAD : PROTO_FRAME_OVERHEAD;
    if (len < overhead) {
        return PROTO_FRAME_ERR_TRUNCATED;
    }
    if (hdr.payload_len > (v2 ? PROTO_FRAME_V2_PAYLOAD_MAX : PROTO_PAYLOAD_MAX)) {
        return PROTO_FRAME_ERR_OVERSIZED;
    }
    const size_t expected = overhead + hdr.payload_len;
    if (len < expected) {
        return PROTO_FRAME_ERR_TRUNCATED;
    }
    if (len > expected) {
        return PROTO_FRAME_ERR_LENGTH_MISMATCH;
    }
    /* Integrity before meaning: a damaged frame reads as CORRUPTED, whatever
     * its damaged fields now say. */
    const size_t crc_at = len - PROTO_FRAME_CRC_SIZE;
    if (get_u32(buf + crc_at) != proto_crc32(buf, crc_at)) {
        return PROTO_FRAME_ERR_CORRUPTED;
    }
    proto_frame_status_t status = check_route(hdr.channel, hdr.type);
    if (status != PROTO_FRAME_OK) {
        return status;
    }
    /* Authenticity before the payload is read: with a key only verified v2
     * frames pass, without one only v1 frames. */
    uint32_t counter = hdr.sequence;
    if (v2 != (key != NULL)) {
        return PROTO_FRAME_ERR_BAD_MAC;
    }
    if (v2) {
        status = authenticate(buf, PROTO_FRAME_HEADER_SIZE + hdr.payload_len, &hdr, key, replay, &counter);
        if (status != PROTO_FRAME_OK) {
            return status;
        }
    }
    proto_msg_t msg;
    status = proto_payload_decode((proto_type_t)hdr.type, buf + PROTO_FRAME_HEADER_SIZE,
                                  hdr.payload_len, &msg);
    if (status != PROTO_FRAME_OK) {
        return status;
    }
    *hdr_out = hdr;
    *msg_out = msg;
    if (counter_out != NULL) {
        *counter_out = counter;
    }
    return PROTO_FRAME_OK;
}

proto_frame_status_t proto_frame_decode(const uint8_t *buf, size_t len,
                                        proto_frame_header_t *hdr_out, proto_msg_t *msg_out)
{
    return proto_frame_open(buf, len, NULL, NULL, hdr_out, msg_out, NULL);
}
