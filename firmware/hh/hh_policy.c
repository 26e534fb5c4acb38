/* Persistent Q-learning policies: the version-1 blob of hh_policy.h, its
 * writer, its validate-then-write loader, and the CRC-32 it is sealed with.
 *
 * The CRC is the radio frame's (proto/frame/crc32.c, the same nibble table)
 * written out again here rather than linked: hh/ is a library whose only
 * include directory is itself and which includes only hh/ and C standard
 * headers (DESIGN.md invariant 1, checked by
 * behaviours_use_no_hal_and_hh_is_domain_free), and swarmhh_proto drags in
 * the LCM message types. test_hh_policy.c pins it to the check value. */
#include "hh_policy.h"

#include <float.h>
#include <string.h>

_Static_assert(sizeof(float) == 4u && FLT_RADIX == 2 && FLT_MANT_DIG == 24 && FLT_MAX_EXP == 128,
               "the format's f32 is IEEE-754 binary32, and so must float be");

/* Field offsets, hh_policy.h's table. */
#define OFF_MAGIC 0u
#define OFF_VERSION 8u
#define OFF_HEADER_BYTES 10u
#define OFF_STATE_BITS 12u
#define OFF_VALUE_TYPE 13u
#define OFF_K 14u
#define OFF_DECAY 15u
#define OFF_ALPHA 16u
#define OFF_GAMMA 20u
#define OFF_EPSILON_DECAY 24u
#define OFF_EPSILON_PERIOD 28u
#define OFF_EPSILON_MIN 32u
#define OFF_EPSILON 36u
#define OFF_ITERATIONS 40u
#define OFF_ENCODING_LEN 44u
#define OFF_RESERVED 45u
#define OFF_SET_LEN 46u
#define OFF_TEXTS 48u
_Static_assert(OFF_TEXTS == HH_POLICY_FIXED_HEADER_BYTES, "the texts follow the fixed header");

_Static_assert(HH_POLICY_HEADER_BYTES_MAX % HH_POLICY_ALIGN == 0u, "the longest header needs no padding");
_Static_assert(HH_POLICY_HEADER_BYTES_MAX <= UINT16_MAX, "header_bytes is a u16");
_Static_assert(HH_POLICY_SET_MAX <= UINT16_MAX && HH_POLICY_ENCODING_MAX <= UINT8_MAX,
               "the text lengths fit their fields");

#define Q_VALUE_BYTES HH_POLICY_Q_VALUE_BYTES
#define VISIT_BYTES HH_POLICY_VISIT_BYTES
#define BYTE_BITS 8u
#define BYTE_MASK 0xFFu
#define F32_EXPONENT_MASK 0x7F800000u /* all ones: NaN or ±inf */

/* ---- little-endian fields ------------------------------------------------ */

static uint16_t rd16(const uint8_t *p)
{
    return (uint16_t)((unsigned)p[0] | ((unsigned)p[1] << BYTE_BITS));
}

static uint32_t rd32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << BYTE_BITS) | ((uint32_t)p[2] << (2u * BYTE_BITS)) |
           ((uint32_t)p[3] << (3u * BYTE_BITS));
}

static void wr16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)(v & BYTE_MASK);
    p[1] = (uint8_t)(v >> BYTE_BITS);
}

static void wr32(uint8_t *p, uint32_t v)
{
    for (unsigned i = 0; i < 4u; ++i) {
        p[i] = (uint8_t)((v >> (i * BYTE_BITS)) & BYTE_MASK);
    }
}

/* Floats travel as their bit patterns: -0, subnormals and every payload
 * survive a round trip, and no FPU mode can alter them. */
static uint32_t f32_bits(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

static float f32_from(uint32_t b)
{
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

static bool bits_finite(uint32_t b)
{
    return (b & F32_EXPONENT_MASK) != F32_EXPONENT_MASK;
}

/* ---- CRC-32/ISO-HDLC (proto/frame/crc32.c's nibble table) ----------------- */

/* crc_nibble_table[n] = the register after shifting nibble n through the
 * reflected polynomial 0xEDB88320 four times. */
static const uint32_t crc_nibble_table[16] = {
    0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu, 0x76DC4190u, 0x6B6B51F4u,
    0x4DB26158u, 0x5005713Cu, 0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu,
    0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu,
};
#define CRC_NIBBLE_MASK 0x0Fu
#define CRC_NIBBLE_BITS 4u

uint32_t hh_policy_crc32(const uint8_t *data, size_t len)
{
    uint32_t crc = ~0u; /* initial value 0xFFFFFFFF */
    for (size_t i = 0; i < len; ++i) {
        crc ^= (uint32_t)data[i];
        crc = (crc >> CRC_NIBBLE_BITS) ^ crc_nibble_table[crc & CRC_NIBBLE_MASK]; /* low nibble first */
        crc = (crc >> CRC_NIBBLE_BITS) ^ crc_nibble_table[crc & CRC_NIBBLE_MASK];
    }
    return ~crc; /* final XOR 0xFFFFFFFF */
}

/* ---- sizes and the identity ----------------------------------------------- */

/* strlen bounded by max + 1: a text longer than max reads as max + 1. */
static size_t text_len(const char *s, size_t max)
{
    size_t n = 0;
    while (n <= max && s[n] != '\0') {
        ++n;
    }
    return n;
}

static size_t header_bytes_for(size_t encoding_len, size_t set_len)
{
    const size_t unpadded = HH_POLICY_FIXED_HEADER_BYTES + encoding_len + set_len;
    return (unpadded + HH_POLICY_ALIGN - 1u) / HH_POLICY_ALIGN * HH_POLICY_ALIGN;
}

static size_t q_offset(size_t header_bytes)
{
    return header_bytes;
}

static size_t visits_offset(size_t header_bytes, uint8_t k)
{
    return header_bytes + HH_QTABLE_VALUES(k) * Q_VALUE_BYTES;
}

static size_t total_for(size_t header_bytes, uint8_t k)
{
    return header_bytes + HH_POLICY_BODY_BYTES(k);
}

/* The identity's text lengths, if it is valid (hh_policy.h, ARG). */
static bool identity_lengths(const hh_policy_identity_t *id, size_t *encoding_len, size_t *set_len)
{
    if (id == NULL || id->encoding_id == NULL || id->heuristic_set == NULL ||
        id->state_bits != HH_QTABLE_STATE_BITS) {
        return false;
    }
    *encoding_len = text_len(id->encoding_id, HH_POLICY_ENCODING_MAX);
    *set_len = text_len(id->heuristic_set, HH_POLICY_SET_MAX);
    return *encoding_len >= 1u && *encoding_len <= HH_POLICY_ENCODING_MAX && *set_len >= 1u &&
           *set_len <= HH_POLICY_SET_MAX;
}

size_t hh_policy_size(uint8_t k, const hh_policy_identity_t *id)
{
    size_t encoding_len = 0;
    size_t set_len = 0;
    if (k < 1u || k > HH_QTABLE_HEURISTICS_MAX || !identity_lengths(id, &encoding_len, &set_len)) {
        return 0u;
    }
    return total_for(header_bytes_for(encoding_len, set_len), k);
}

/* ---- save ------------------------------------------------------------------ */

static bool epsilon_in_range(float epsilon, float epsilon_min)
{
    return epsilon >= epsilon_min && epsilon <= 1.0f; /* false for NaN */
}

hh_policy_status_t hh_policy_save(const hh_qtable_t *t, const hh_policy_identity_t *id,
                                  uint8_t *buf, size_t cap, size_t *len_out)
{
    size_t encoding_len = 0;
    size_t set_len = 0;
    if (t == NULL || buf == NULL || len_out == NULL || t->k == 0u ||
        !identity_lengths(id, &encoding_len, &set_len)) {
        return HH_POLICY_ERR_ARG;
    }
    const uint8_t k = t->k;
    const size_t header_bytes = header_bytes_for(encoding_len, set_len);
    const size_t total = total_for(header_bytes, k);
    if (cap < total) {
        return HH_POLICY_ERR_NO_SPACE;
    }
    /* What the loader would refuse is not written (hh_qtable_init keeps the
     * configuration in range; Q and ε are checked here). */
    if (!bits_finite(f32_bits(t->epsilon))) {
        return HH_POLICY_ERR_NON_FINITE;
    }
    for (size_t i = 0; i < HH_QTABLE_VALUES(k); ++i) {
        if (!bits_finite(f32_bits(t->q[i]))) {
            return HH_POLICY_ERR_NON_FINITE;
        }
    }
    if (!epsilon_in_range(t->epsilon, t->cfg.epsilon_min)) {
        return HH_POLICY_ERR_RANGE;
    }

    memset(buf, 0, header_bytes); /* reserved byte and padding */
    memcpy(buf + OFF_MAGIC, HH_POLICY_MAGIC, HH_POLICY_MAGIC_BYTES);
    wr16(buf + OFF_VERSION, (uint16_t)HH_POLICY_VERSION);
    wr16(buf + OFF_HEADER_BYTES, (uint16_t)header_bytes);
    buf[OFF_STATE_BITS] = (uint8_t)HH_QTABLE_STATE_BITS;
    buf[OFF_VALUE_TYPE] = (uint8_t)HH_POLICY_VALUE_F32;
    buf[OFF_K] = k;
    buf[OFF_DECAY] = (uint8_t)t->cfg.decay;
    wr32(buf + OFF_ALPHA, f32_bits(t->cfg.alpha));
    wr32(buf + OFF_GAMMA, f32_bits(t->cfg.gamma));
    wr32(buf + OFF_EPSILON_DECAY, f32_bits(t->cfg.epsilon_decay));
    wr32(buf + OFF_EPSILON_PERIOD, t->cfg.epsilon_period);
    wr32(buf + OFF_EPSILON_MIN, f32_bits(t->cfg.epsilon_min));
    wr32(buf + OFF_EPSILON, f32_bits(t->epsilon));
    wr32(buf + OFF_ITERATIONS, t->iterations);
    buf[OFF_ENCODING_LEN] = (uint8_t)encoding_len;
    wr16(buf + OFF_SET_LEN, (uint16_t)set_len);
    memcpy(buf + OFF_TEXTS, id->encoding_id, encoding_len);
    memcpy(buf + OFF_TEXTS + encoding_len, id->heuristic_set, set_len);

    uint8_t *q = buf + q_offset(header_bytes);
    for (size_t i = 0; i < HH_QTABLE_VALUES(k); ++i) {
        wr32(q + i * Q_VALUE_BYTES, f32_bits(t->q[i]));
    }
    uint8_t *visits = buf + visits_offset(header_bytes, k);
    for (size_t s = 0; s < HH_QTABLE_STATES; ++s) {
        wr16(visits + s * VISIT_BYTES, t->visits[s]);
    }
    const size_t crc_at = total - HH_POLICY_CRC_BYTES;
    wr32(buf + crc_at, hh_policy_crc32(buf, crc_at));
    *len_out = total;
    return HH_POLICY_OK;
}

/* ---- header ------------------------------------------------------------------ */

/* The structural checks shared by inspect and load, in hh_policy.h's order
 * up to k's range; *h is filled on HH_POLICY_OK. */
static hh_policy_status_t parse_header(const uint8_t *blob, size_t len, hh_policy_header_t *h)
{
    if (len < HH_POLICY_FIXED_HEADER_BYTES) {
        return HH_POLICY_ERR_TRUNCATED;
    }
    if (memcmp(blob + OFF_MAGIC, HH_POLICY_MAGIC, HH_POLICY_MAGIC_BYTES) != 0) {
        return HH_POLICY_ERR_BAD_MAGIC;
    }
    if (rd16(blob + OFF_VERSION) != HH_POLICY_VERSION) {
        return HH_POLICY_ERR_VERSION;
    }
    const uint8_t encoding_len = blob[OFF_ENCODING_LEN];
    const uint16_t set_len = rd16(blob + OFF_SET_LEN);
    if (encoding_len < 1u || encoding_len > HH_POLICY_ENCODING_MAX || set_len < 1u ||
        set_len > HH_POLICY_SET_MAX) {
        return HH_POLICY_ERR_HEADER_FIELD;
    }
    const size_t header_bytes = header_bytes_for(encoding_len, set_len);
    if (rd16(blob + OFF_HEADER_BYTES) != header_bytes) {
        return HH_POLICY_ERR_HEADER_LENGTH;
    }
    if (len < header_bytes) {
        return HH_POLICY_ERR_TRUNCATED;
    }
    if (blob[OFF_RESERVED] != 0u) {
        return HH_POLICY_ERR_RESERVED;
    }
    for (size_t i = OFF_TEXTS + encoding_len + set_len; i < header_bytes; ++i) {
        if (blob[i] != 0u) {
            return HH_POLICY_ERR_RESERVED;
        }
    }
    if (blob[OFF_STATE_BITS] != HH_QTABLE_STATE_BITS) {
        return HH_POLICY_ERR_ENCODING;
    }
    if (blob[OFF_VALUE_TYPE] != (uint8_t)HH_POLICY_VALUE_F32) {
        return HH_POLICY_ERR_VALUE_TYPE;
    }
    const uint8_t k = blob[OFF_K];
    if (k < 1u || k > HH_QTABLE_HEURISTICS_MAX) {
        return HH_POLICY_ERR_HEURISTIC_COUNT;
    }
    *h = (hh_policy_header_t){
        .version = (uint16_t)HH_POLICY_VERSION,
        .header_bytes = (uint16_t)header_bytes,
        .state_bits = blob[OFF_STATE_BITS],
        .value_type = blob[OFF_VALUE_TYPE],
        .k = k,
        .decay = blob[OFF_DECAY],
        .alpha = f32_from(rd32(blob + OFF_ALPHA)),
        .gamma = f32_from(rd32(blob + OFF_GAMMA)),
        .epsilon_decay = f32_from(rd32(blob + OFF_EPSILON_DECAY)),
        .epsilon_period = rd32(blob + OFF_EPSILON_PERIOD),
        .epsilon_min = f32_from(rd32(blob + OFF_EPSILON_MIN)),
        .epsilon = f32_from(rd32(blob + OFF_EPSILON)),
        .iterations = rd32(blob + OFF_ITERATIONS),
        .encoding_id = (const char *)(blob + OFF_TEXTS),
        .encoding_len = encoding_len,
        .heuristic_set = (const char *)(blob + OFF_TEXTS + encoding_len),
        .set_len = set_len,
        .total_bytes = total_for(header_bytes, k),
    };
    return HH_POLICY_OK;
}

hh_policy_status_t hh_policy_inspect(const uint8_t *blob, size_t len, hh_policy_header_t *out)
{
    if (blob == NULL || out == NULL) {
        return HH_POLICY_ERR_ARG;
    }
    hh_policy_header_t h;
    const hh_policy_status_t status = parse_header(blob, len, &h);
    if (status == HH_POLICY_OK) {
        *out = h;
    }
    return status;
}

/* ---- load ------------------------------------------------------------------- */

static bool text_equal(const char *stored, size_t stored_len, const char *expected, size_t expected_len)
{
    return stored_len == expected_len && memcmp(stored, expected, stored_len) == 0;
}

/* Every stored parameter equal to the table's configuration, bit for bit
 * (so that the re-saved blob is the same bytes; -0 is not 0 here). */
static bool params_equal(const uint8_t *blob, const hh_qtable_config_t *c)
{
    return blob[OFF_DECAY] == (uint8_t)c->decay && rd32(blob + OFF_ALPHA) == f32_bits(c->alpha) &&
           rd32(blob + OFF_GAMMA) == f32_bits(c->gamma) &&
           rd32(blob + OFF_EPSILON_DECAY) == f32_bits(c->epsilon_decay) &&
           rd32(blob + OFF_EPSILON_PERIOD) == c->epsilon_period &&
           rd32(blob + OFF_EPSILON_MIN) == f32_bits(c->epsilon_min);
}

static bool stored_floats_finite(const uint8_t *blob, size_t header_bytes, uint8_t k)
{
    static const size_t float_fields[] = { OFF_ALPHA, OFF_GAMMA, OFF_EPSILON_DECAY, OFF_EPSILON_MIN,
                                           OFF_EPSILON };
    for (size_t i = 0; i < sizeof float_fields / sizeof float_fields[0]; ++i) {
        if (!bits_finite(rd32(blob + float_fields[i]))) {
            return false;
        }
    }
    const uint8_t *q = blob + q_offset(header_bytes);
    for (size_t i = 0; i < HH_QTABLE_VALUES(k); ++i) {
        if (!bits_finite(rd32(q + i * Q_VALUE_BYTES))) {
            return false;
        }
    }
    return true;
}

hh_policy_status_t hh_policy_load(hh_qtable_t *t, const hh_policy_identity_t *id,
                                  const uint8_t *blob, size_t len)
{
    size_t encoding_len = 0;
    size_t set_len = 0;
    if (t == NULL || blob == NULL || t->k == 0u || !identity_lengths(id, &encoding_len, &set_len)) {
        return HH_POLICY_ERR_ARG;
    }
    hh_policy_header_t h;
    const hh_policy_status_t status = parse_header(blob, len, &h);
    if (status != HH_POLICY_OK) {
        return status;
    }
    if (len < h.total_bytes) {
        return HH_POLICY_ERR_TRUNCATED;
    }
    if (len > h.total_bytes) {
        return HH_POLICY_ERR_LENGTH;
    }
    const size_t crc_at = h.total_bytes - HH_POLICY_CRC_BYTES;
    if (rd32(blob + crc_at) != hh_policy_crc32(blob, crc_at)) {
        return HH_POLICY_ERR_CRC;
    }
    if (!text_equal(h.encoding_id, h.encoding_len, id->encoding_id, encoding_len)) {
        return HH_POLICY_ERR_ENCODING;
    }
    if (!text_equal(h.heuristic_set, h.set_len, id->heuristic_set, set_len)) {
        return HH_POLICY_ERR_HEURISTIC_SET;
    }
    if (h.k != t->k) {
        return HH_POLICY_ERR_HEURISTIC_COUNT;
    }
    if (!stored_floats_finite(blob, h.header_bytes, h.k)) {
        return HH_POLICY_ERR_NON_FINITE;
    }
    if (!params_equal(blob, &t->cfg)) {
        return HH_POLICY_ERR_PARAMS;
    }
    if (!epsilon_in_range(h.epsilon, t->cfg.epsilon_min)) {
        return HH_POLICY_ERR_RANGE;
    }

    /* Everything checked: only now is the table written. */
    const uint8_t *q = blob + q_offset(h.header_bytes);
    for (size_t i = 0; i < HH_QTABLE_VALUES(h.k); ++i) {
        t->q[i] = f32_from(rd32(q + i * Q_VALUE_BYTES));
    }
    const uint8_t *visits = blob + visits_offset(h.header_bytes, h.k);
    for (size_t s = 0; s < HH_QTABLE_STATES; ++s) {
        t->visits[s] = rd16(visits + s * VISIT_BYTES);
    }
    (void)hh_qtable_restore_progress(t, h.epsilon, h.iterations); /* its checks passed above */
    return HH_POLICY_OK;
}

/* ---- status text ------------------------------------------------------------- */

static const char *const status_text[HH_POLICY_STATUS_COUNT] = {
    [HH_POLICY_OK] = "ok",
    [HH_POLICY_ERR_ARG] = "bad argument",
    [HH_POLICY_ERR_NO_SPACE] = "buffer too small",
    [HH_POLICY_ERR_TRUNCATED] = "truncated",
    [HH_POLICY_ERR_BAD_MAGIC] = "not a policy (bad magic)",
    [HH_POLICY_ERR_VERSION] = "unsupported format version",
    [HH_POLICY_ERR_HEADER_FIELD] = "header text length out of range",
    [HH_POLICY_ERR_HEADER_LENGTH] = "wrong header length",
    [HH_POLICY_ERR_RESERVED] = "reserved or padding byte not zero",
    [HH_POLICY_ERR_ENCODING] = "state encoding mismatch",
    [HH_POLICY_ERR_VALUE_TYPE] = "value type mismatch",
    [HH_POLICY_ERR_HEURISTIC_COUNT] = "heuristic count mismatch",
    [HH_POLICY_ERR_LENGTH] = "trailing bytes (length mismatch)",
    [HH_POLICY_ERR_CRC] = "bad CRC (corrupted)",
    [HH_POLICY_ERR_HEURISTIC_SET] = "heuristic set mismatch",
    [HH_POLICY_ERR_NON_FINITE] = "non-finite value",
    [HH_POLICY_ERR_PARAMS] = "learner parameters mismatch",
    [HH_POLICY_ERR_RANGE] = "epsilon out of range",
};

const char *hh_policy_status_str(hh_policy_status_t status)
{
    if ((unsigned)status >= (unsigned)HH_POLICY_STATUS_COUNT || status_text[status] == NULL) {
        return "unknown status";
    }
    return status_text[status];
}
