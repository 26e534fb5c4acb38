/* Tests for proto/frame/frame.c: radio types round-trip through frames, the
 * wire layout is the documented big-endian one, and every class of bad
 * frame is rejected with its own code and no side effect. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdint.h>
#include <string.h>

#include "proto_msg_assert.h"
#include "proto_samples.h"
#include "swarmhh/proto/crc32.h"
#include "swarmhh/proto/frame.h"

#define SENTINEL 0xA5
#define ROOM (PROTO_FRAME_MAX + 8u) /* buffers with space to grow a frame past the maximum */

/* ---- Helpers --------------------------------------------------------------- */

/* Encodes sample `variant` of radio `type` into buf; returns the length. */
static size_t encode_sample(proto_type_t type, unsigned variant, uint8_t *buf, size_t cap,
                            proto_msg_t *msg_out)
{
    proto_msg_t msg;
    proto_sample(type, variant, &msg);
    const proto_frame_header_t hdr = proto_frame_header_for(type, (uint16_t)(0xBEE0u + variant), 0xC0DEu);
    size_t len = 0;
    assert_int_equal(proto_frame_encode(&hdr, &msg, buf, cap, &len), PROTO_FRAME_OK);
    if (msg_out != NULL) {
        *msg_out = msg;
    }
    return len;
}

/* Rewrites the CRC trailer of buf[0 .. len-1] to match its contents, as a
 * sender of a well-formed but semantically bad frame would. */
static void fix_crc(uint8_t *buf, size_t len)
{
    const uint32_t crc = proto_crc32(buf, len - PROTO_FRAME_CRC_SIZE);
    buf[len - 4] = (uint8_t)(crc >> 24);
    buf[len - 3] = (uint8_t)(crc >> 16);
    buf[len - 2] = (uint8_t)(crc >> 8);
    buf[len - 1] = (uint8_t)crc;
}

static void set_payload_len(uint8_t *buf, size_t payload_len)
{
    buf[6] = (uint8_t)(payload_len >> 8);
    buf[7] = (uint8_t)payload_len;
}

/* Decodes buf and asserts the status; on failure, that neither output was
 * touched (both start as a sentinel pattern). Returns the status. */
static proto_frame_status_t expect_decode(const uint8_t *buf, size_t len, proto_frame_status_t want)
{
    proto_frame_header_t hdr;
    proto_msg_t msg;
    memset(&hdr, SENTINEL, sizeof hdr);
    memset(&msg, SENTINEL, sizeof msg);
    const proto_frame_header_t hdr_before = hdr;
    const proto_msg_t msg_before = msg;
    const proto_frame_status_t got = proto_frame_decode(buf, len, &hdr, &msg);
    if (got != want) {
        fail_msg("decode: want \"%s\", got \"%s\"", proto_frame_status_str(want), proto_frame_status_str(got));
    }
    if (want != PROTO_FRAME_OK) {
        assert_memory_equal(&hdr, &hdr_before, sizeof hdr);
        assert_memory_equal(&msg, &msg_before, sizeof msg);
    }
    return got;
}

/* ---- Round trips and layout -------------------------------------------------- */

static void test_every_radio_type_round_trips(void **state)
{
    (void)state;
    for (int t = 0; t < (int)PROTO_TYPE_RADIO_COUNT; t++) {
        for (unsigned v = 0; v < PROTO_SAMPLE_VARIANTS; v++) {
            print_message("  %s variant %u\n", proto_sample_type_name((proto_type_t)t), v);
            uint8_t buf[PROTO_FRAME_MAX];
            proto_msg_t in;
            const size_t len = encode_sample((proto_type_t)t, v, buf, sizeof buf, &in);
            assert_int_equal(len, PROTO_FRAME_OVERHEAD + proto_payload_size((proto_type_t)t));

            proto_frame_header_t hdr;
            proto_msg_t out;
            memset(&out, SENTINEL, sizeof out);
            assert_int_equal(proto_frame_decode(buf, len, &hdr, &out), PROTO_FRAME_OK);
            assert_int_equal(hdr.sender_id, 0xBEE0u + v);
            assert_int_equal(hdr.channel, proto_type_channel((proto_type_t)t));
            assert_int_equal(hdr.type, t);
            assert_int_equal(hdr.sequence, 0xC0DEu);
            assert_int_equal(hdr.payload_len, proto_payload_size((proto_type_t)t));
            proto_assert_msg_equal((proto_type_t)t, &in, &out);
        }
    }
}

static void test_header_extremes_round_trip(void **state)
{
    (void)state;
    static const uint16_t values[] = {0x0000u, 0x0001u, 0x7FFFu, 0x8000u, 0xFFFEu, 0xFFFFu};
    for (size_t i = 0; i < sizeof values / sizeof values[0]; i++) {
        proto_msg_t msg;
        proto_sample(PROTO_TYPE_CONTROL, 0, &msg);
        const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_CONTROL, values[i],
                                                                values[sizeof values / sizeof values[0] - 1 - i]);
        uint8_t buf[PROTO_FRAME_MAX];
        size_t len;
        assert_int_equal(proto_frame_encode(&hdr, &msg, buf, sizeof buf, &len), PROTO_FRAME_OK);
        proto_frame_header_t got;
        proto_msg_t out;
        assert_int_equal(proto_frame_decode(buf, len, &got, &out), PROTO_FRAME_OK);
        assert_int_equal(got.sender_id, hdr.sender_id);
        assert_int_equal(got.sequence, hdr.sequence);
    }
}

static void test_header_for_puts_each_type_on_its_channel(void **state)
{
    (void)state;
    const proto_frame_header_t v = proto_frame_header_for(PROTO_TYPE_VOTING, 7, 9);
    assert_int_equal(v.channel, PROTO_CHANNEL_HH);
    assert_int_equal(v.type, PROTO_TYPE_VOTING);
    assert_int_equal(v.sender_id, 7);
    assert_int_equal(v.sequence, 9);
    assert_int_equal(proto_frame_header_for(PROTO_TYPE_HEURISTIC_SCORE, 0, 0).channel, PROTO_CHANNEL_HH);
    assert_int_equal(proto_frame_header_for(PROTO_TYPE_Q_SCORE, 0, 0).channel, PROTO_CHANNEL_HH);
    assert_int_equal(proto_frame_header_for(PROTO_TYPE_CONTROL, 0, 0).channel, PROTO_CHANNEL_CONTROL);
}

static void test_wire_layout_is_big_endian_with_a_crc_trailer(void **state)
{
    (void)state;
    proto_msg_t msg;
    proto_sample(PROTO_TYPE_CONTROL, 0, &msg);
    const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_CONTROL, 0x1234u, 0xABCDu);
    uint8_t buf[PROTO_FRAME_MAX];
    size_t len;
    assert_int_equal(proto_frame_encode(&hdr, &msg, buf, sizeof buf, &len), PROTO_FRAME_OK);

    const size_t payload_len = proto_payload_size(PROTO_TYPE_CONTROL);
    const uint8_t want_header[PROTO_FRAME_HEADER_SIZE] = {
        0x12, 0x34,                      /* sender */
        PROTO_CHANNEL_CONTROL,           /* channel */
        PROTO_TYPE_CONTROL,              /* type */
        0xAB, 0xCD,                      /* sequence */
        0x00, (uint8_t)payload_len,      /* payload length */
    };
    assert_memory_equal(buf, want_header, sizeof want_header);

    uint8_t payload[PROTO_PAYLOAD_MAX];
    size_t n;
    assert_int_equal(proto_payload_encode(PROTO_TYPE_CONTROL, &msg, payload, sizeof payload, &n), PROTO_FRAME_OK);
    assert_int_equal(n, payload_len);
    assert_memory_equal(buf + PROTO_FRAME_HEADER_SIZE, payload, payload_len);

    const uint32_t crc = proto_crc32(buf, PROTO_FRAME_HEADER_SIZE + payload_len);
    const uint8_t *trailer = buf + PROTO_FRAME_HEADER_SIZE + payload_len;
    assert_int_equal(trailer[0], (crc >> 24) & 0xFFu);
    assert_int_equal(trailer[1], (crc >> 16) & 0xFFu);
    assert_int_equal(trailer[2], (crc >> 8) & 0xFFu);
    assert_int_equal(trailer[3], crc & 0xFFu);
    assert_int_equal(len, PROTO_FRAME_OVERHEAD + payload_len);
}

/* ---- Encode errors ------------------------------------------------------------ */

/* Encodes and asserts the status and that buf and *len are untouched. */
static void expect_encode_error(const proto_frame_header_t *hdr, const proto_msg_t *msg, size_t cap,
                                proto_frame_status_t want)
{
    uint8_t buf[PROTO_FRAME_MAX], before[PROTO_FRAME_MAX];
    memset(buf, SENTINEL, sizeof buf);
    memcpy(before, buf, sizeof buf);
    size_t len = 4242;
    assert_int_equal(proto_frame_encode(hdr, msg, buf, cap, &len), want);
    assert_int_equal(len, 4242);
    assert_memory_equal(buf, before, sizeof buf);
}

static void test_encode_rejects_bad_headers_and_writes_nothing(void **state)
{
    (void)state;
    proto_msg_t msg;
    proto_sample(PROTO_TYPE_VOTING, 0, &msg);
    proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_VOTING, 1, 1);

    hdr.channel = PROTO_CHANNEL_COUNT;
    expect_encode_error(&hdr, &msg, PROTO_FRAME_MAX, PROTO_FRAME_ERR_BAD_CHANNEL);
    hdr.channel = PROTO_CHANNEL_CONTROL; /* voting belongs on the HH channel */
    expect_encode_error(&hdr, &msg, PROTO_FRAME_MAX, PROTO_FRAME_ERR_WRONG_CHANNEL);
    hdr.channel = PROTO_CHANNEL_HH;
    hdr.type = PROTO_TYPE_COUNT;
    expect_encode_error(&hdr, &msg, PROTO_FRAME_MAX, PROTO_FRAME_ERR_UNKNOWN_TYPE);

    /* Telemetry never travels in a frame, on any channel. */
    proto_sample(PROTO_TYPE_ROBOT_POSE, 0, &msg);
    for (uint8_t ch = 0; ch < PROTO_CHANNEL_COUNT; ch++) {
        hdr.type = PROTO_TYPE_ROBOT_POSE;
        hdr.channel = ch;
        expect_encode_error(&hdr, &msg, PROTO_FRAME_MAX, PROTO_FRAME_ERR_WRONG_CHANNEL);
    }

    proto_sample(PROTO_TYPE_VOTING, 0, &msg);
    msg.voting.verdict = 42;
    hdr = proto_frame_header_for(PROTO_TYPE_VOTING, 1, 1);
    expect_encode_error(&hdr, &msg, PROTO_FRAME_MAX, PROTO_FRAME_ERR_FIELD_RANGE);

    uint8_t buf[PROTO_FRAME_MAX];
    size_t len;
    assert_int_equal(proto_frame_encode(NULL, &msg, buf, sizeof buf, &len), PROTO_FRAME_ERR_ARG);
    assert_int_equal(proto_frame_encode(&hdr, NULL, buf, sizeof buf, &len), PROTO_FRAME_ERR_ARG);
    assert_int_equal(proto_frame_encode(&hdr, &msg, NULL, sizeof buf, &len), PROTO_FRAME_ERR_ARG);
    assert_int_equal(proto_frame_encode(&hdr, &msg, buf, sizeof buf, NULL), PROTO_FRAME_ERR_ARG);
}

static void test_encode_needs_exactly_the_frame_length(void **state)
{
    (void)state;
    for (int t = 0; t < (int)PROTO_TYPE_RADIO_COUNT; t++) {
        proto_msg_t msg;
        proto_sample((proto_type_t)t, 0, &msg);
        const proto_frame_header_t hdr = proto_frame_header_for((proto_type_t)t, 1, 2);
        const size_t need = PROTO_FRAME_OVERHEAD + proto_payload_size((proto_type_t)t);
        expect_encode_error(&hdr, &msg, need - 1, PROTO_FRAME_ERR_NO_SPACE);
        uint8_t buf[PROTO_FRAME_MAX];
        size_t len = 0;
        assert_int_equal(proto_frame_encode(&hdr, &msg, buf, need, &len), PROTO_FRAME_OK);
        assert_int_equal(len, need);
    }
}

/* ---- Decode: one test per class of bad frame ---------------------------------- */

static void test_decode_rejects_frames_shorter_than_header_and_crc_as_truncated(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    encode_sample(PROTO_TYPE_VOTING, 0, buf, sizeof buf, NULL);
    for (size_t len = 0; len < PROTO_FRAME_OVERHEAD; len++) {
        expect_decode(buf, len, PROTO_FRAME_ERR_TRUNCATED);
    }
}

static void test_decode_rejects_frames_shorter_than_their_length_field_as_truncated(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    const size_t len = encode_sample(PROTO_TYPE_Q_SCORE, 0, buf, sizeof buf, NULL);
    for (size_t cut = PROTO_FRAME_OVERHEAD; cut < len; cut++) {
        expect_decode(buf, cut, PROTO_FRAME_ERR_TRUNCATED);
    }
}

static void test_decode_rejects_frames_longer_than_max_as_oversized(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    memset(buf, 0, sizeof buf);
    const size_t len = encode_sample(PROTO_TYPE_VOTING, 0, buf, sizeof buf, NULL);
    (void)len;
    expect_decode(buf, PROTO_FRAME_MAX + 1u, PROTO_FRAME_ERR_OVERSIZED);
    expect_decode(buf, ROOM, PROTO_FRAME_ERR_OVERSIZED);
    expect_decode(buf, SIZE_MAX, PROTO_FRAME_ERR_OVERSIZED); /* size checked before any read */
}

static void test_decode_rejects_a_length_field_above_the_payload_max_as_oversized(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    memset(buf, 0, sizeof buf);
    encode_sample(PROTO_TYPE_VOTING, 0, buf, sizeof buf, NULL);
    set_payload_len(buf, PROTO_PAYLOAD_MAX + 1u);
    expect_decode(buf, PROTO_FRAME_MAX, PROTO_FRAME_ERR_OVERSIZED);
    set_payload_len(buf, 0xFFFFu);
    expect_decode(buf, PROTO_FRAME_MAX, PROTO_FRAME_ERR_OVERSIZED);
}

static void test_decode_rejects_trailing_bytes_as_length_mismatch(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    memset(buf, 0, sizeof buf);
    const size_t len = encode_sample(PROTO_TYPE_HEURISTIC_SCORE, 0, buf, sizeof buf, NULL);
    expect_decode(buf, len + 1u, PROTO_FRAME_ERR_LENGTH_MISMATCH);
    /* Even with a CRC that covers the extra byte: the length field rules. */
    fix_crc(buf, len + 1u);
    expect_decode(buf, len + 1u, PROTO_FRAME_ERR_LENGTH_MISMATCH);
}

static void test_decode_rejects_a_crc_mismatch_as_corrupted(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    const size_t len = encode_sample(PROTO_TYPE_Q_SCORE, 1, buf, sizeof buf, NULL);
    buf[len - 1] ^= 0x80u; /* the trailer itself */
    expect_decode(buf, len, PROTO_FRAME_ERR_CORRUPTED);
    buf[len - 1] ^= 0x80u;
    buf[PROTO_FRAME_HEADER_SIZE + 20] ^= 0x01u; /* a payload byte */
    expect_decode(buf, len, PROTO_FRAME_ERR_CORRUPTED);
}

static void test_decode_rejects_a_channel_outside_the_enum_as_bad_channel(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    const size_t len = encode_sample(PROTO_TYPE_VOTING, 0, buf, sizeof buf, NULL);
    /* The channel is byte 2's low nibble (its high nibble is the version, v1: 0). */
    for (unsigned ch = PROTO_CHANNEL_COUNT; ch <= 0x0Fu; ch++) {
        buf[2] = (uint8_t)ch;
        fix_crc(buf, len);
        expect_decode(buf, len, PROTO_FRAME_ERR_BAD_CHANNEL);
    }
}

static void test_decode_rejects_a_type_outside_the_enum_as_unknown_type(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    const size_t len = encode_sample(PROTO_TYPE_VOTING, 0, buf, sizeof buf, NULL);
    for (unsigned type = PROTO_TYPE_COUNT; type <= 0xFFu; type += 0x3Fu) {
        buf[3] = (uint8_t)type;
        fix_crc(buf, len);
        expect_decode(buf, len, PROTO_FRAME_ERR_UNKNOWN_TYPE);
    }
}

static void test_decode_rejects_a_type_on_the_wrong_channel(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    size_t len = encode_sample(PROTO_TYPE_CONTROL, 0, buf, sizeof buf, NULL);
    buf[2] = PROTO_CHANNEL_HH; /* control is a control-channel message */
    fix_crc(buf, len);
    expect_decode(buf, len, PROTO_FRAME_ERR_WRONG_CHANNEL);

    for (int t = 0; t < (int)PROTO_TYPE_CONTROL; t++) { /* HH messages on the control channel */
        len = encode_sample((proto_type_t)t, 0, buf, sizeof buf, NULL);
        buf[2] = PROTO_CHANNEL_CONTROL;
        fix_crc(buf, len);
        expect_decode(buf, len, PROTO_FRAME_ERR_WRONG_CHANNEL);
    }

    /* A telemetry payload framed by hand, on either channel. */
    proto_msg_t pose;
    proto_sample(PROTO_TYPE_ROBOT_POSE, 0, &pose);
    size_t n;
    assert_int_equal(proto_payload_encode(PROTO_TYPE_ROBOT_POSE, &pose, buf + PROTO_FRAME_HEADER_SIZE,
                                          PROTO_PAYLOAD_MAX, &n), PROTO_FRAME_OK);
    len = PROTO_FRAME_OVERHEAD + n;
    for (uint8_t ch = 0; ch < PROTO_CHANNEL_COUNT; ch++) {
        const uint8_t header[PROTO_FRAME_HEADER_SIZE] = {0, 1, ch, PROTO_TYPE_ROBOT_POSE, 0, 0, 0, (uint8_t)n};
        memcpy(buf, header, sizeof header);
        fix_crc(buf, len);
        expect_decode(buf, len, PROTO_FRAME_ERR_WRONG_CHANNEL);
    }
}

static void test_decode_rejects_an_undecodable_payload(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    /* A damaged LCM fingerprint under a valid CRC. */
    size_t len = encode_sample(PROTO_TYPE_HEURISTIC_SCORE, 0, buf, sizeof buf, NULL);
    buf[PROTO_FRAME_HEADER_SIZE] ^= 0x40u;
    fix_crc(buf, len);
    expect_decode(buf, len, PROTO_FRAME_ERR_PAYLOAD);

    /* A consistent frame whose payload is one byte short of the type. */
    len = encode_sample(PROTO_TYPE_VOTING, 0, buf, sizeof buf, NULL);
    const size_t short_payload = proto_payload_size(PROTO_TYPE_VOTING) - 1u;
    set_payload_len(buf, short_payload);
    len = PROTO_FRAME_OVERHEAD + short_payload;
    fix_crc(buf, len);
    expect_decode(buf, len, PROTO_FRAME_ERR_PAYLOAD);

    /* A q_score payload announced as a heuristic_score (same channel). */
    len = encode_sample(PROTO_TYPE_Q_SCORE, 0, buf, sizeof buf, NULL);
    buf[3] = PROTO_TYPE_HEURISTIC_SCORE;
    fix_crc(buf, len);
    expect_decode(buf, len, PROTO_FRAME_ERR_PAYLOAD);
}

static void test_decode_rejects_a_field_out_of_range(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    const size_t len = encode_sample(PROTO_TYPE_VOTING, 0, buf, sizeof buf, NULL);
    /* voting_t after the 8-byte fingerprint: sender_id (2), is_proposing,
     * candidate_heuristic, verdict. */
    buf[PROTO_FRAME_HEADER_SIZE + 8 + 4] = 9; /* no such verdict */
    fix_crc(buf, len);
    expect_decode(buf, len, PROTO_FRAME_ERR_FIELD_RANGE);
}

static void test_decode_rejects_null_arguments(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    const size_t len = encode_sample(PROTO_TYPE_VOTING, 0, buf, sizeof buf, NULL);
    proto_frame_header_t hdr;
    proto_msg_t msg;
    assert_int_equal(proto_frame_decode(NULL, len, &hdr, &msg), PROTO_FRAME_ERR_ARG);
    expect_decode(buf, len, PROTO_FRAME_OK);
    memset(&msg, SENTINEL, sizeof msg);
    const proto_msg_t before = msg;
    assert_int_equal(proto_frame_decode(buf, len, NULL, &msg), PROTO_FRAME_ERR_ARG);
    assert_memory_equal(&msg, &before, sizeof msg);
    assert_int_equal(proto_frame_decode(buf, len, &hdr, NULL), PROTO_FRAME_ERR_ARG);
}

/* ---- Whole-frame properties --------------------------------------------------- */

static void test_a_frame_with_any_single_bit_flipped_is_rejected(void **state)
{
    (void)state;
    for (int t = 0; t < (int)PROTO_TYPE_RADIO_COUNT; t++) {
        uint8_t buf[ROOM];
        const size_t len = encode_sample((proto_type_t)t, 2, buf, sizeof buf, NULL);
        for (size_t bit = 0; bit < 8u * len; bit++) {
            buf[bit / 8u] ^= (uint8_t)(1u << (bit % 8u));
            proto_frame_header_t hdr;
            proto_msg_t msg;
            memset(&hdr, SENTINEL, sizeof hdr);
            memset(&msg, SENTINEL, sizeof msg);
            const proto_frame_header_t hdr_before = hdr;
            const proto_msg_t msg_before = msg;
            assert_int_not_equal(proto_frame_decode(buf, len, &hdr, &msg), PROTO_FRAME_OK);
            assert_memory_equal(&hdr, &hdr_before, sizeof hdr);
            assert_memory_equal(&msg, &msg_before, sizeof msg);
            buf[bit / 8u] ^= (uint8_t)(1u << (bit % 8u));
        }
        expect_decode(buf, len, PROTO_FRAME_OK); /* restored: the flips were the cause */
    }
}

static void test_a_max_size_frame_passes_the_size_checks_and_one_more_byte_does_not(void **state)
{
    (void)state;
    /* No type fills a whole frame, so a PROTO_FRAME_MAX frame with a valid
     * header and CRC gets as far as the payload decoder: the size checks
     * accept it. One byte more is oversized, in the buffer or the field. */
    uint8_t buf[ROOM];
    memset(buf, 0x5A, sizeof buf);
    const uint8_t header[PROTO_FRAME_HEADER_SIZE] = {0, 1, PROTO_CHANNEL_HH, PROTO_TYPE_Q_SCORE, 0, 2, 0, 0};
    memcpy(buf, header, sizeof header);
    set_payload_len(buf, PROTO_PAYLOAD_MAX);
    fix_crc(buf, PROTO_FRAME_MAX);
    expect_decode(buf, PROTO_FRAME_MAX, PROTO_FRAME_ERR_PAYLOAD);

    expect_decode(buf, PROTO_FRAME_MAX + 1u, PROTO_FRAME_ERR_OVERSIZED);
    set_payload_len(buf, PROTO_PAYLOAD_MAX + 1u);
    fix_crc(buf, PROTO_FRAME_MAX + 1u);
    expect_decode(buf, PROTO_FRAME_MAX + 1u, PROTO_FRAME_ERR_OVERSIZED);
    expect_decode(buf, PROTO_FRAME_MAX, PROTO_FRAME_ERR_OVERSIZED);

    /* And the largest real frame is well inside the limit. */
    size_t largest = 0;
    for (int t = 0; t < (int)PROTO_TYPE_RADIO_COUNT; t++) {
        const size_t len = PROTO_FRAME_OVERHEAD + proto_payload_size((proto_type_t)t);
        largest = len > largest ? len : largest;
    }
    assert_true(largest <= PROTO_FRAME_MAX);
}

/* ---- Version 2: the MAC and the replay window ------------------------------------ */

static const proto_frame_key_t test_key = { .bytes = { 0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09,
                                                       0x0a, 0x0b, 0x0c, 0x0d, 0x0e, 0x0f } };

/* Encodes sample `variant` of radio `type` as a v2 frame with `counter`. */
static size_t encode_v2(proto_type_t type, unsigned variant, uint32_t counter, const proto_frame_key_t *key,
                        uint8_t *buf, size_t cap)
{
    proto_msg_t msg;
    proto_sample(type, variant, &msg);
    const proto_frame_header_t hdr = proto_frame_header_for(type, (uint16_t)(0xBEE0u + variant), 0u);
    size_t len = 0;
    assert_int_equal(proto_frame_encode_auth(&hdr, counter, key, &msg, buf, cap, &len), PROTO_FRAME_OK);
    return len;
}

/* proto_frame_open with test_key and `replay`; on failure, that nothing was written. */
static proto_frame_status_t expect_open(const uint8_t *buf, size_t len, const proto_frame_key_t *key,
                                        const proto_replay_t *replay, proto_frame_status_t want)
{
    proto_frame_header_t hdr;
    proto_msg_t msg;
    uint32_t counter = 0xA5A5A5A5u;
    memset(&hdr, SENTINEL, sizeof hdr);
    memset(&msg, SENTINEL, sizeof msg);
    const proto_frame_header_t hdr_before = hdr;
    const proto_msg_t msg_before = msg;
    const proto_frame_status_t got = proto_frame_open(buf, len, key, replay, &hdr, &msg, &counter);
    if (got != want) {
        fail_msg("open: want \"%s\", got \"%s\"", proto_frame_status_str(want), proto_frame_status_str(got));
    }
    if (want != PROTO_FRAME_OK) {
        assert_memory_equal(&hdr, &hdr_before, sizeof hdr);
        assert_memory_equal(&msg, &msg_before, sizeof msg);
        assert_int_equal(counter, 0xA5A5A5A5u);
    }
    return got;
}

static void test_every_radio_type_fits_a_v2_frame(void **state)
{
    (void)state;
    for (int t = 0; t < (int)PROTO_TYPE_RADIO_COUNT; t++) {
        assert_true(proto_payload_size((proto_type_t)t) <= PROTO_FRAME_V2_PAYLOAD_MAX);
    }
}

static void test_v2_frames_round_trip_and_cost_eight_bytes_more(void **state)
{
    (void)state;
    for (int t = 0; t < (int)PROTO_TYPE_RADIO_COUNT; t++) {
        for (unsigned v = 0; v < PROTO_SAMPLE_VARIANTS; v++) {
            uint8_t v1[ROOM], v2[ROOM];
            proto_msg_t sent;
            const size_t len1 = encode_sample((proto_type_t)t, v, v1, sizeof v1, &sent);
            const size_t len2 = encode_v2((proto_type_t)t, v, 0x0102u + v, &test_key, v2, sizeof v2);
            assert_int_equal(len2, len1 + PROTO_FRAME_TAG_SIZE);
            assert_int_equal(v2[2] >> 4, PROTO_FRAME_VERSION_2 - 1u); /* the version nibble */
            proto_frame_header_t hdr;
            proto_msg_t got;
            uint32_t counter = 0u;
            assert_int_equal(proto_frame_open(v2, len2, &test_key, NULL, &hdr, &got, &counter), PROTO_FRAME_OK);
            assert_int_equal(hdr.version, PROTO_FRAME_VERSION_2);
            assert_int_equal(hdr.sequence, 0x0102u + v);
            assert_int_equal(counter, 0x0102u + v);
            assert_int_equal(hdr.channel, proto_type_channel((proto_type_t)t));
            proto_assert_msg_equal((proto_type_t)t, &sent, &got);
        }
    }
}

static void test_v2_counter_high_half_is_inferred_from_the_window(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    proto_replay_t r;
    proto_replay_init(&r);
    const uint16_t sender = 0xBEE0u;
    proto_replay_accept(&r, sender, 0x0001FFFEu);
    const size_t len = encode_v2(PROTO_TYPE_VOTING, 0, 0x00020003u, &test_key, buf, sizeof buf);
    proto_frame_header_t hdr;
    proto_msg_t msg;
    uint32_t counter = 0u;
    assert_int_equal(proto_frame_open(buf, len, &test_key, &r, &hdr, &msg, &counter), PROTO_FRAME_OK);
    assert_int_equal(counter, 0x00020003u);
    /* Without the window the receiver guesses high half 0: the MAC, which
     * covers all 32 bits, refuses the guess. */
    expect_open(buf, len, &test_key, NULL, PROTO_FRAME_ERR_BAD_MAC);
}

static void test_v2_rejects_a_forged_or_foreign_frame_as_bad_mac_before_the_payload(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    const size_t len = encode_v2(PROTO_TYPE_Q_SCORE, 1, 7u, &test_key, buf, sizeof buf);
    expect_open(buf, len, &test_key, NULL, PROTO_FRAME_OK);
    /* Another swarm's key. */
    proto_frame_key_t other = test_key;
    other.bytes[15] ^= 0x80u;
    expect_open(buf, len, &other, NULL, PROTO_FRAME_ERR_BAD_MAC);
    /* Every byte before the CRC changed by a sender without the key, who
     * then fixes the CRC: a tag byte, a header field (sender, sequence),
     * a payload byte, even one that would not decode. */
    const size_t at[] = { 0u, 1u, 4u, 5u, PROTO_FRAME_HEADER_SIZE, PROTO_FRAME_HEADER_SIZE + 20u,
                          len - PROTO_FRAME_CRC_SIZE - PROTO_FRAME_TAG_SIZE,
                          len - PROTO_FRAME_CRC_SIZE - 1u };
    for (size_t i = 0; i < sizeof at / sizeof at[0]; i++) {
        buf[at[i]] ^= 0x01u;
        fix_crc(buf, len);
        expect_open(buf, len, &test_key, NULL, PROTO_FRAME_ERR_BAD_MAC);
        buf[at[i]] ^= 0x01u;
        fix_crc(buf, len);
    }
    /* Noise (CRC not fixed) still reads as noise. */
    buf[PROTO_FRAME_HEADER_SIZE + 3u] ^= 0x10u;
    expect_open(buf, len, &test_key, NULL, PROTO_FRAME_ERR_CORRUPTED);
}

static void test_a_keyed_receiver_refuses_v1_and_a_keyless_one_refuses_v2(void **state)
{
    (void)state;
    uint8_t v1[ROOM], v2[ROOM];
    const size_t len1 = encode_sample(PROTO_TYPE_VOTING, 0, v1, sizeof v1, NULL);
    const size_t len2 = encode_v2(PROTO_TYPE_VOTING, 0, 1u, &test_key, v2, sizeof v2);
    expect_open(v1, len1, &test_key, NULL, PROTO_FRAME_ERR_BAD_MAC); /* an outsider's unauthenticated frame */
    expect_decode(v2, len2, PROTO_FRAME_ERR_BAD_MAC);                /* cannot be verified without the key */
}

static void test_v2_rejects_a_replayed_frame_and_leaves_the_window(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    proto_replay_t r;
    proto_replay_init(&r);
    const size_t len = encode_v2(PROTO_TYPE_BEACON, 0, 42u, &test_key, buf, sizeof buf);
    proto_frame_header_t hdr;
    proto_msg_t msg;
    uint32_t counter = 0u;
    assert_int_equal(proto_frame_open(buf, len, &test_key, &r, &hdr, &msg, &counter), PROTO_FRAME_OK);
    /* Opening checks only: the caller records the counter. */
    expect_open(buf, len, &test_key, &r, PROTO_FRAME_OK);
    proto_replay_accept(&r, hdr.sender_id, counter);
    const proto_replay_t before = r;
    expect_open(buf, len, &test_key, &r, PROTO_FRAME_ERR_REPLAYED);
    assert_memory_equal(&r, &before, sizeof r);
}

static void test_an_unknown_version_is_rejected_as_bad_version(void **state)
{
    (void)state;
    uint8_t buf[ROOM];
    const size_t len = encode_sample(PROTO_TYPE_VOTING, 0, buf, sizeof buf, NULL);
    for (unsigned nibble = PROTO_FRAME_VERSION_2; nibble <= 0x0Fu; nibble++) { /* versions 3 .. 16 */
        buf[2] = (uint8_t)(nibble << 4 | PROTO_CHANNEL_HH);
        fix_crc(buf, len);
        expect_decode(buf, len, PROTO_FRAME_ERR_BAD_VERSION);
        expect_open(buf, len, &test_key, NULL, PROTO_FRAME_ERR_BAD_VERSION);
    }
}

static void test_v2_encode_needs_a_key_and_room_for_the_tag(void **state)
{
    (void)state;
    proto_msg_t msg;
    proto_sample(PROTO_TYPE_VOTING, 0, &msg);
    const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_VOTING, 1u, 0u);
    uint8_t buf[ROOM];
    size_t len = 0u;
    assert_int_equal(proto_frame_encode_auth(&hdr, 0u, NULL, &msg, buf, sizeof buf, &len), PROTO_FRAME_ERR_ARG);
    assert_int_equal(proto_frame_encode_auth(&hdr, 0u, &test_key, &msg, buf, sizeof buf, &len), PROTO_FRAME_OK);
    size_t short_len = 0u;
    assert_int_equal(proto_frame_encode_auth(&hdr, 0u, &test_key, &msg, buf, len - 1u, &short_len),
                     PROTO_FRAME_ERR_NO_SPACE);
    assert_int_equal(short_len, 0u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_radio_type_round_trips),
        cmocka_unit_test(test_header_extremes_round_trip),
        cmocka_unit_test(test_header_for_puts_each_type_on_its_channel),
        cmocka_unit_test(test_wire_layout_is_big_endian_with_a_crc_trailer),
        cmocka_unit_test(test_encode_rejects_bad_headers_and_writes_nothing),
        cmocka_unit_test(test_encode_needs_exactly_the_frame_length),
        cmocka_unit_test(test_decode_rejects_frames_shorter_than_header_and_crc_as_truncated),
        cmocka_unit_test(test_decode_rejects_frames_shorter_than_their_length_field_as_truncated),
        cmocka_unit_test(test_decode_rejects_frames_longer_than_max_as_oversized),
        cmocka_unit_test(test_decode_rejects_a_length_field_above_the_payload_max_as_oversized),
        cmocka_unit_test(test_decode_rejects_trailing_bytes_as_length_mismatch),
        cmocka_unit_test(test_decode_rejects_a_crc_mismatch_as_corrupted),
        cmocka_unit_test(test_decode_rejects_a_channel_outside_the_enum_as_bad_channel),
        cmocka_unit_test(test_decode_rejects_a_type_outside_the_enum_as_unknown_type),
        cmocka_unit_test(test_decode_rejects_a_type_on_the_wrong_channel),
        cmocka_unit_test(test_decode_rejects_an_undecodable_payload),
        cmocka_unit_test(test_decode_rejects_a_field_out_of_range),
        cmocka_unit_test(test_decode_rejects_null_arguments),
        cmocka_unit_test(test_a_frame_with_any_single_bit_flipped_is_rejected),
        cmocka_unit_test(test_a_max_size_frame_passes_the_size_checks_and_one_more_byte_does_not),
        cmocka_unit_test(test_every_radio_type_fits_a_v2_frame),
        cmocka_unit_test(test_v2_frames_round_trip_and_cost_eight_bytes_more),
        cmocka_unit_test(test_v2_counter_high_half_is_inferred_from_the_window),
        cmocka_unit_test(test_v2_rejects_a_forged_or_foreign_frame_as_bad_mac_before_the_payload),
        cmocka_unit_test(test_a_keyed_receiver_refuses_v1_and_a_keyless_one_refuses_v2),
        cmocka_unit_test(test_v2_rejects_a_replayed_frame_and_leaves_the_window),
        cmocka_unit_test(test_an_unknown_version_is_rejected_as_bad_version),
        cmocka_unit_test(test_v2_encode_needs_a_key_and_room_for_the_tag),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
