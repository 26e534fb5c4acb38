/* DQN model blobs: an int8 MLP (nn_net.h) as a versioned, self-describing,
 * CRC-checked byte blob, validated before anything uses it (DESIGN.md
 * invariant 10), in the style of the Q-policy blob (hh/hh_policy.h), whose
 * CRC it shares. Domain-free (invariant 1): what the network was trained
 * for is a kind code and a text the caller supplies (a heuristic set's
 * canonical text, or the name of an action binning), compared byte for
 * byte and never read. No heap: the parsed network points into the blob.
 *
 * Format version 1. Multi-byte fields little-endian; f32 is IEEE-754
 * binary32. L layers; n_0 .. n_L the layer sizes (n_0 inputs, n_L
 * outputs); T the target text's length, P its padding; H = 64 + T + P.
 *
 *   offset  size  field
 *   0       8     magic          "SWHHNNMB" (ASCII, no terminator)
 *   8       2     version        u16, NN_BLOB_VERSION = 1
 *   10      2     header_bytes   u16, H: where layer 0 starts
 *   12      4     total_bytes    u32, the whole blob, CRC included
 *   16      4     sequence       u32, the trainer's model number (newer = larger)
 *   20      1     layers         u8, L, 1 .. NN_LAYERS_MAX (8)
 *   21      1     target_kind    u8, nn_blob_target_kind_t: 1 heuristics, 2 action bins
 *   22      1     quant          u8, nn_blob_quant_t: 1 per layer, 2 per output channel
 *   23      1     activation     u8, nn_blob_activation_t: 1 = ReLU on every layer but the last
 *   24      18    sizes          u16[9]: n_0 .. n_L, each 1 .. NN_WIDTH_MAX (256); entries after n_L are 0
 *   42      2     target_len     u16, T, 1 .. NN_BLOB_TARGET_MAX (512)
 *   44      4     input_scale    f32, s_x of the input: the real value of input code 1 (> 0)
 *   48      4     output_scale   f32, s_y of the output: the real value of output code 1 (> 0)
 *   52      12    reserved       zero
 *   64      T     target         the heuristic set's canonical text or the action bins' name
 *   64+T    P     padding        0 .. 3 zero bytes: H is a multiple of 4
 *   H       ...   layer 0, then layer 1, ... each, with I = n_l, O = n_{l+1},
 *                 S = NN_STRIDE(I) (I rounded up to 4), m = O (per channel) or 1:
 *             O·S   weights      int8 q_w in nn_dense.h's layout: rows in blocks of 4
 *                                  interleaved word by word, the last O mod 4 rows
 *                                  row by row; a row's bytes I .. S−1 are zero
 *             4·O   bias         int32 q_b, |q_b| ≤ 2^30
 *             4·m   multiplier   int32 M, 1 .. 2^31 − 1
 *             m     shift        u8 n, 1 .. 62
 *             pad   zero bytes to a multiple of 4
 *   total−4 4     crc32          CRC-32/ISO-HDLC (hh_policy_crc32) of every byte before it
 *
 * nn_dense.h gives the arithmetic the fields feed. For Fig. 6.1's
 * 13-64-64-64-64-8, per channel, with the 32-byte text
 * "exploring,circling,neighbourhood": H = 96, the layers take 1600, 4672,
 * 4672, 4672 and 584 B, and the blob is 16 300 B (nn_blob_size).
 *
 * Validation (nn_blob_parse) reads every byte before it trusts any; the
 * first failing check is reported, in this order:
 *   ARG            a NULL pointer, a blob not 4-byte aligned (the network
 *                  points at its int32 fields), or an identity whose kind
 *                  is unknown or whose text is empty or too long
 *   TRUNCATED      fewer than 64 bytes
 *   BAD_MAGIC      bytes 0 .. 7 are not "SWHHNNMB"
 *   VERSION        version is not 1
 *   HEADER_FIELD   layers, target_kind, quant or activation unknown or out
 *                  of range, or T out of range
 *   HEADER_LENGTH  header_bytes is not 64 + T + P
 *   TRUNCATED      fewer than H bytes
 *   RESERVED       a reserved byte, a header padding byte or a size after n_L not 0
 *   SHAPE          a size n_0 .. n_L is 0 or over NN_WIDTH_MAX
 *   LENGTH         total_bytes is not the size the shape gives
 *   TRUNCATED      fewer bytes than that
 *   LENGTH         more bytes than that (trailing bytes)
 *   CRC            the CRC-32 does not match
 *   RESERVED       a weight row's or a layer's padding byte is not 0
 *   QUANT          a multiplier, shift or bias out of its range, or a scale
 *                  not finite and positive
 *   KIND           target_kind is not the identity's
 *   TARGET         the target text is not the identity's
 *   IO_SHAPE       n_0 or n_L is not the identity's
 * As in the Q-policy blob, the structural checks come before the CRC (a
 * short file is reported as short), and the comparisons with what the
 * caller expects after it (a corrupted blob is reported as corrupted, not
 * as a foreign model). The model holder (nn_model.h) adds NO_SPACE and
 * STALE. */
#ifndef SWARMHH_FIRMWARE_NN_NN_BLOB_H
#define SWARMHH_FIRMWARE_NN_NN_BLOB_H

#include <stddef.h>
#include <stdint.h>

#include "nn_net.h"

#define NN_BLOB_MAGIC "SWHHNNMB"
#define NN_BLOB_MAGIC_BYTES 8u
#define NN_BLOB_VERSION 1u
#define NN_BLOB_FIXED_HEADER_BYTES 64u
#define NN_BLOB_SIZES 9u                 /* n_0 .. n_8: room for NN_LAYERS_MAX layers */
#define NN_BLOB_TARGET_MAX 512u          /* [bytes] the target text */
#define NN_BLOB_ALIGN 4u
#define NN_BLOB_CRC_BYTES 4u

typedef enum nn_blob_target_kind {
    NN_BLOB_TARGET_HEURISTICS = 1, /* outputs rank the heuristics of a set (DQN over heuristics) */
    NN_BLOB_TARGET_ACTIONS,        /* outputs rank action bins (DQN over actions) */
    NN_BLOB_TARGET_KIND_COUNT
} nn_blob_target_kind_t;

typedef enum nn_blob_quant {
    NN_BLOB_QUANT_PER_LAYER = 1,   /* one M, n per layer */
    NN_BLOB_QUANT_PER_CHANNEL,     /* one M, n per output */
    NN_BLOB_QUANT_COUNT
} nn_blob_quant_t;

typedef enum nn_blob_activation {
    NN_BLOB_ACT_RELU_HIDDEN = 1,   /* ReLU after every layer but the last */
    NN_BLOB_ACT_COUNT
} nn_blob_activation_t;

typedef enum nn_blob_status {
    NN_BLOB_OK = 0,
    NN_BLOB_ERR_ARG,           /* a caller bug (see the order above) */
    NN_BLOB_ERR_TRUNCATED,     /* fewer bytes than the header or the total needs */
    NN_BLOB_ERR_BAD_MAGIC,     /* not a model blob */
    NN_BLOB_ERR_VERSION,       /* a format version this code does not read */
    NN_BLOB_ERR_HEADER_FIELD,  /* a header code or count out of range */
    NN_BLOB_ERR_HEADER_LENGTH, /* header_bytes disagrees with the text length */
    NN_BLOB_ERR_RESERVED,      /* a reserved or padding byte is not zero */
    NN_BLOB_ERR_SHAPE,         /* a layer size is 0 or too large */
    NN_BLOB_ERR_LENGTH,        /* total_bytes or the length disagrees with the shape */
    NN_BLOB_ERR_CRC,           /* CRC-32 mismatch: the blob is corrupted */
    NN_BLOB_ERR_QUANT,         /* a multiplier, shift, bias or scale out of range */
    NN_BLOB_ERR_KIND,          /* trained for heuristics when actions are expected, or back */
    NN_BLOB_ERR_TARGET,        /* another heuristic set or action binning (text differs) */
    NN_BLOB_ERR_IO_SHAPE,      /* inputs or outputs differ from the caller's */
    NN_BLOB_ERR_NO_SPACE,      /* nn_model: larger than a model buffer */
    NN_BLOB_ERR_STALE,         /* nn_model: sequence not newer than the current model's */
    NN_BLOB_STATUS_COUNT
} nn_blob_status_t;

/* What the caller expects a model to be. target is NUL-terminated, 1 ..
 * NN_BLOB_TARGET_MAX bytes (the terminator is not stored); n_in and n_out
 * are the network's inputs (the state's bits) and outputs (the heuristics
 * or bins). */
typedef struct nn_blob_identity {
    uint8_t target_kind;    /* nn_blob_target_kind_t */
    const char *target;
    uint16_t n_in;
    uint16_t n_out;
} nn_blob_identity_t;

/* A blob's header, as stored (host order); target points into the blob. */
typedef struct nn_blob_header {
    uint16_t header_bytes;
    uint32_t total_bytes;
    uint32_t sequence;
    uint8_t layers;
    uint8_t target_kind;
    uint8_t quant;
    uint8_t activation;
    uint16_t sizes[NN_BLOB_SIZES];
    const char *target;     /* target_len bytes, no terminator */
    uint16_t target_len;
    float input_scale;
    float output_scale;
} nn_blob_header_t;

/* The size a blob of this shape has: layers sizes[0 .. layers], target
 * text target_len bytes, quant mode; 0 if any is out of range. */
size_t nn_blob_size(uint8_t layers, const uint16_t *sizes, uint16_t target_len, uint8_t quant);

/* Validate blob[0 .. len−1] against `id` (the order above) and, on
 * NN_BLOB_OK, fill *net with pointers into the blob and *header with its
 * fields (header may be NULL). On any other status neither is written. */
nn_blob_status_t nn_blob_parse(const uint8_t *blob, size_t len, const nn_blob_identity_t *id,
                               nn_net_t *net, nn_blob_header_t *header);

/* A short constant English description of `status`; "unknown status"
 * outside the enum. Never NULL. */
const char *nn_blob_status_str(nn_blob_status_t status);

#endif /* SWARMHH_FIRMWARE_NN_NN_BLOB_H */
