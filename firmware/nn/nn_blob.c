/* DQN model blobs: the version-1 format of nn_blob.h and its validator.
 *
 * The CRC is the Q-policy blob's (hh_policy_crc32, the radio frame's
 * CRC-32): nn/ links the domain-free hh library for it rather than keeping
 * a third copy. The parsed network points at the blob's int32 fields
 * directly, which needs a little-endian core (the host and the Cortex-M4)
 * and a 4-byte aligned blob (checked: ARG). */
#include "nn_blob.h"

#include <float.h>
#include <string.h>

#include "hh_policy.h"

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "nn_blob points at the blob's little-endian int32 fields: a little-endian core is required"
#endif
_Static_assert(sizeof(float) == 4u && FLT_RADIX == 2 && FLT_MANT_DIG == 24 && FLT_MAX_EXP == 128,
               "the format's f32 is IEEE-754 binary32, and so must float be");

/* Field offsets, nn_blob.h's table. */
#define OFF_MAGIC 0u
#define OFF_VERSION 8u
#define OFF_HEADER_BYTES 10u
#define OFF_TOTAL_BYTES 12u
#define OFF_SEQUENCE 16u
#define OFF_LAYERS 20u
#define OFF_TARGET_KIND 21u
#define OFF_QUANT 22u
#define OFF_ACTIVATION 23u
#define OFF_SIZES 24u
#define OFF_TARGET_LEN 42u
#define OFF_INPUT_SCALE 44u
#define OFF_OUTPUT_SCALE 48u
#define OFF_RESERVED 52u
#define OFF_TARGET 64u
_Static_assert(OFF_SIZES + 2u * NN_BLOB_SIZES == OFF_TARGET_LEN, "sizes fill 24 .. 41");
_Static_assert(OFF_TARGET == NN_BLOB_FIXED_HEADER_BYTES, "the text follows the fixed header");
_Static_assert(NN_BLOB_SIZES == NN_LAYERS_MAX + 1u, "one size per layer boundary");

#define BYTE_BITS 8u
#define F32_EXPONENT_MASK 0x7F800000u /* all ones: NaN or ±inf */
#define F32_SIGN_MASK 0x80000000u
#define I32_BYTES 4u

static uint16_t rd16(const uint8_t *p)
{
    return (uint16_t)((unsigned)p[0] | ((unsigned)p[1] << BYTE_BITS));
}

static uint32_t rd32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << BYTE_BITS) | ((uint32_t)p[2] << (2u * BYTE_BITS)) |
           ((uint32_t)p[3] << (3u * BYTE_BITS));
}

static float f32_from(uint32_t b)
{
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

static size_t align_up(size_t n)
{
    return (n + NN_BLOB_ALIGN - 1u) / NN_BLOB_ALIGN * NN_BLOB_ALIGN;
}

/* One layer's bytes and where its fields start, from its start. */
typedef struct layer_layout {
    size_t weights;
    size_t bias;
    size_t multiplier;
    size_t shift;
    size_t pad;        /* first padding byte */
    size_t bytes;      /* the whole layer, padding included */
    size_t m;          /* multipliers and shifts */
} layer_layout_t;

static layer_layout_t layout_of(uint16_t n_in, uint16_t n_out, uint8_t quant)
{
    layer_layout_t l;
    l.m = quant == (uint8_t)NN_BLOB_QUANT_PER_CHANNEL ? n_out : 1u;
    l.weights = 0u;
    l.bias = (size_t)n_out * NN_STRIDE(n_in);
    l.multiplier = l.bias + I32_BYTES * (size_t)n_out;
    l.shift = l.multiplier + I32_BYTES * l.m;
    l.pad = l.shift + l.m;
    l.bytes = align_up(l.pad);
    return l;
}

static bool size_ok(uint16_t n)
{
    return n >= 1u && n <= NN_WIDTH_MAX;
}

size_t nn_blob_size(uint8_t layers, const uint16_t *sizes, uint16_t target_len, uint8_t quant)
{
    if (sizes == NULL || layers < 1u || layers > NN_LAYERS_MAX || target_len < 1u ||
        target_len > NN_BLOB_TARGET_MAX ||
        (quant != (uint8_t)NN_BLOB_QUANT_PER_LAYER && quant != (uint8_t)NN_BLOB_QUANT_PER_CHANNEL)) {
        return 0u;
    }
    size_t total = align_up(NN_BLOB_FIXED_HEADER_BYTES + (size_t)target_len);
    for (uint8_t l = 0; l <= layers; ++l) {
        if (!size_ok(sizes[l])) {
            return 0u;
        }
    }
    for (uint8_t l = 0; l < layers; ++l) {
        total += layout_of(sizes[l], sizes[l + 1u], quant).bytes;
    }
    return total + NN_BLOB_CRC_BYTES;
}

static bool all_zero(const uint8_t *p, size_t n)
{
    for (size_t i = 0; i < n; ++i) {
        if (p[i] != 0u) {
            return false;
        }
    }
    return true;
}

static size_t text_len(const char *s, size_t max)
{
    size_t n = 0;
    while (n <= max && s[n] != '\0') {
        ++n;
    }
    return n;
}

static bool scale_ok(uint32_t bits)
{
    /* finite, positive and not zero (a zero or subnormal scale names no range) */
    return (bits & F32_SIGN_MASK) == 0u && (bits & F32_EXPONENT_MASK) != F32_EXPONENT_MASK &&
           (bits & F32_EXPONENT_MASK) != 0u;
}

/* The header's structural checks, up to SHAPE; *h filled on OK. */
static nn_blob_status_t parse_header(const uint8_t *blob, size_t len, nn_blob_header_t *h)
{
    if (len < NN_BLOB_FIXED_HEADER_BYTES) {
        return NN_BLOB_ERR_TRUNCATED;
    }
    if (memcmp(blob + OFF_MAGIC, NN_BLOB_MAGIC, NN_BLOB_MAGIC_BYTES) != 0) {
        return NN_BLOB_ERR_BAD_MAGIC;
    }
    if (rd16(blob + OFF_VERSION) != NN_BLOB_VERSION) {
        return NN_BLOB_ERR_VERSION;
    }
    const uint8_t layers = blob[OFF_LAYERS];
    const uint8_t kind = blob[OFF_TARGET_KIND];
    const uint8_t quant = blob[OFF_QUANT];
    const uint8_t activation = blob[OFF_ACTIVATION];
    const uint16_t target_len = rd16(blob + OFF_TARGET_LEN);
    if (layers < 1u || layers > NN_LAYERS_MAX || kind < 1u || kind >= (uint8_t)NN_BLOB_TARGET_KIND_COUNT ||
        quant < 1u || quant >= (uint8_t)NN_BLOB_QUANT_COUNT || activation < 1u ||
        activation >= (uint8_t)NN_BLOB_ACT_COUNT || target_len < 1u || target_len > NN_BLOB_TARGET_MAX) {
        return NN_BLOB_ERR_HEADER_FIELD;
    }
    const size_t header_bytes = align_up(NN_BLOB_FIXED_HEADER_BYTES + (size_t)target_len);
    if (rd16(blob + OFF_HEADER_BYTES) != header_bytes) {
        return NN_BLOB_ERR_HEADER_LENGTH;
    }
    if (len < header_bytes) {
        return NN_BLOB_ERR_TRUNCATED;
    }
    uint16_t sizes[NN_BLOB_SIZES];
    for (unsigned i = 0; i < NN_BLOB_SIZES; ++i) {
        sizes[i] = rd16(blob + OFF_SIZES + 2u * i);
    }
    bool reserved_clear = all_zero(blob + OFF_RESERVED, OFF_TARGET - OFF_RESERVED) &&
                          all_zero(blob + OFF_TARGET + target_len,
                                   header_bytes - OFF_TARGET - (size_t)target_len);
    for (unsigned i = layers + 1u; i < NN_BLOB_SIZES; ++i) {
        reserved_clear = reserved_clear && sizes[i] == 0u;
    }
    if (!reserved_clear) {
        return NN_BLOB_ERR_RESERVED;
    }
    for (unsigned i = 0; i <= layers; ++i) {
        if (!size_ok(sizes[i])) {
            return NN_BLOB_ERR_SHAPE;
        }
    }
    *h = (nn_blob_header_t){
        .header_bytes = (uint16_t)header_bytes,
        .total_bytes = rd32(blob + OFF_TOTAL_BYTES),
        .sequence = rd32(blob + OFF_SEQUENCE),
        .layers = layers,
        .target_kind = kind,
        .quant = quant,
        .activation = activation,
        .target = (const char *)(blob + OFF_TARGET),
        .target_len = target_len,
        .input_scale = f32_from(rd32(blob + OFF_INPUT_SCALE)),
        .output_scale = f32_from(rd32(blob + OFF_OUTPUT_SCALE)),
    };
    memcpy(h->sizes, sizes, sizeof sizes);
    return NN_BLOB_OK;
}

/* The body checks after the CRC: padding and quantisation ranges. */
static nn_blob_status_t check_layer(const uint8_t *at, uint16_t n_in, uint16_t n_out, const layer_layout_t *lay,
                                    bool *reserved_ok)
{
    const size_t stride = NN_STRIDE(n_in);
    for (size_t o = 0; o < n_out; ++o) {
        for (size_t i = n_in; i < stride; ++i) {
            if (at[lay->weights + nn_dense_weight_offset(stride, n_out, o, i)] != 0u) {
                *reserved_ok = false;
            }
        }
    }
    if (!all_zero(at + lay->pad, lay->bytes - lay->pad)) {
        *reserved_ok = false;
    }
    bool quant_ok = true;
    for (size_t o = 0; o < n_out; ++o) {
        const int32_t b = (int32_t)rd32(at + lay->bias + I32_BYTES * o);
        quant_ok = quant_ok && b >= -NN_BIAS_MAX && b <= NN_BIAS_MAX;
    }
    for (size_t c = 0; c < lay->m; ++c) {
        const int32_t mult = (int32_t)rd32(at + lay->multiplier + I32_BYTES * c);
        const uint8_t shift = at[lay->shift + c];
        quant_ok = quant_ok && mult >= 1 && shift >= NN_SHIFT_MIN && shift <= NN_SHIFT_MAX;
    }
    return quant_ok ? NN_BLOB_OK : NN_BLOB_ERR_QUANT;
}

nn_blob_status_t nn_blob_parse(const uint8_t *blob, size_t len, const nn_blob_identity_t *id,
                               nn_net_t *net, nn_blob_header_t *header)
{
    if (blob == NULL || net == NULL || id == NULL || id->target == NULL ||
        ((uintptr_t)blob % NN_BLOB_ALIGN) != 0u || id->target_kind < 1u ||
        id->target_kind >= (uint8_t)NN_BLOB_TARGET_KIND_COUNT) {
        return NN_BLOB_ERR_ARG;
    }
    const size_t id_len = text_len(id->target, NN_BLOB_TARGET_MAX);
    if (id_len < 1u || id_len > NN_BLOB_TARGET_MAX) {
        return NN_BLOB_ERR_ARG;
    }
    nn_blob_header_t h;
    const nn_blob_status_t status = parse_header(blob, len, &h);
    if (status != NN_BLOB_OK) {
        return status;
    }
    const size_t total = nn_blob_size(h.layers, h.sizes, h.target_len, h.quant);
    if (h.total_bytes != total) {
        return NN_BLOB_ERR_LENGTH;
    }
    if (len < total) {
        return NN_BLOB_ERR_TRUNCATED;
    }
    if (len > total) {
        return NN_BLOB_ERR_LENGTH;
    }
    const size_t crc_at = total - NN_BLOB_CRC_BYTES;
    if (rd32(blob + crc_at) != hh_policy_crc32(blob, crc_at)) {
        return NN_BLOB_ERR_CRC;
    }

    bool reserved_ok = true;
    bool quant_ok = scale_ok(rd32(blob + OFF_INPUT_SCALE)) && scale_ok(rd32(blob + OFF_OUTPUT_SCALE));
    size_t at = h.header_bytes;
    for (uint8_t l = 0; l < h.layers; ++l) {
        const layer_layout_t lay = layout_of(h.sizes[l], h.sizes[l + 1u], h.quant);
        quant_ok = check_layer(blob + at, h.sizes[l], h.sizes[l + 1u], &lay, &reserved_ok) == NN_BLOB_OK &&
                   quant_ok;
        at += lay.bytes;
    }
    if (!reserved_ok) {
        return NN_BLOB_ERR_RESERVED;
    }
    if (!quant_ok) {
        return NN_BLOB_ERR_QUANT;
    }
    if (h.target_kind != id->target_kind) {
        return NN_BLOB_ERR_KIND;
    }
    if (h.target_len != id_len || memcmp(h.target, id->target, id_len) != 0) {
        return NN_BLOB_ERR_TARGET;
    }
    if (h.sizes[0] != id->n_in || h.sizes[h.layers] != id->n_out) {
        return NN_BLOB_ERR_IO_SHAPE;
    }

    /* Everything checked: only now is the caller's network written. */
    nn_net_t parsed;
    memset(&parsed, 0, sizeof parsed);
    parsed.layers = h.layers;
    at = h.header_bytes;
    for (uint8_t l = 0; l < h.layers; ++l) {
        const layer_layout_t lay = layout_of(h.sizes[l], h.sizes[l + 1u], h.quant);
        const uint8_t *p = blob + at;
        parsed.layer[l] = (nn_dense_t){
            .n_in = h.sizes[l],
            .n_out = h.sizes[l + 1u],
            .stride = (uint16_t)NN_STRIDE(h.sizes[l]),
            .per_channel = h.quant == (uint8_t)NN_BLOB_QUANT_PER_CHANNEL,
            .relu = l + 1u < h.layers, /* NN_BLOB_ACT_RELU_HIDDEN, the only activation code */
            .weights = (const int8_t *)(const void *)(p + lay.weights),
            .bias = (const int32_t *)(const void *)(p + lay.bias),
            .multiplier = (const int32_t *)(const void *)(p + lay.multiplier),
            .shift = p + lay.shift,
        };
        at += lay.bytes;
    }
    *net = parsed;
    if (header != NULL) {
        *header = h;
    }
    return NN_BLOB_OK;
}

static const char *const status_text[NN_BLOB_STATUS_COUNT] = {
    [NN_BLOB_OK] = "ok",
    [NN_BLOB_ERR_ARG] = "bad argument",
    [NN_BLOB_ERR_TRUNCATED] = "truncated",
    [NN_BLOB_ERR_BAD_MAGIC] = "not a model blob (bad magic)",
    [NN_BLOB_ERR_VERSION] = "unsupported format version",
    [NN_BLOB_ERR_HEADER_FIELD] = "header field out of range",
    [NN_BLOB_ERR_HEADER_LENGTH] = "wrong header length",
    [NN_BLOB_ERR_RESERVED] = "reserved or padding byte not zero",
    [NN_BLOB_ERR_SHAPE] = "layer size out of range",
    [NN_BLOB_ERR_LENGTH] = "length disagrees with the shape",
    [NN_BLOB_ERR_CRC] = "bad CRC (corrupted)",
    [NN_BLOB_ERR_QUANT] = "quantisation parameter out of range",
    [NN_BLOB_ERR_KIND] = "target kind mismatch",
    [NN_BLOB_ERR_TARGET] = "target (heuristic set or action bins) mismatch",
    [NN_BLOB_ERR_IO_SHAPE] = "input or output count mismatch",
    [NN_BLOB_ERR_NO_SPACE] = "larger than a model buffer",
    [NN_BLOB_ERR_STALE] = "sequence not newer than the current model",
};

const char *nn_blob_status_str(nn_blob_status_t status)
{
    if ((unsigned)status >= (unsigned)NN_BLOB_STATUS_COUNT || status_text[status] == NULL) {
        return "unknown status";
    }
    return status_text[status];
}
