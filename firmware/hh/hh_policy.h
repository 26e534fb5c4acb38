/* Persistent Q-learning policies: an hh_qtable_t (hh_qtable.h, §5.2) as a
 * versioned, self-describing, CRC-checked byte blob, and back (DESIGN.md
 * invariant 10: a learned artefact carries its shape, state encoding and
 * heuristic set and is validated before use). Domain-free (invariant 1):
 * the state encoding and the heuristic set are texts the caller supplies;
 * this layer stores them and compares them byte for byte, and never reads
 * them. No heap, no globals: the caller owns the blob buffer and the table.
 *
 * Format version 1. Every multi-byte field little-endian; f32 is IEEE-754
 * binary32, u16/u32 unsigned integers. E, S and P are the lengths of the
 * two texts and of the padding after them; H = 48 + E + S + P; n = 2^b
 * states (b = state_bits, 13); k heuristics.
 *
 *   offset      size    field
 *   0           8       magic           "SWHHQPOL" (ASCII, no terminator)
 *   8           2       version         u16, HH_POLICY_VERSION = 1
 *   10          2       header_bytes    u16, H: where the Q table starts
 *   12          1       state_bits      u8, b: bits of the packed state (13)
 *   13          1       value_type      u8, hh_policy_value_type_t: 1 = f32
 *   14          1       k               u8, heuristics, 1 .. 16
 *   15          1       decay           u8, hh_qtable_decay_t: 0 multiplicative, 1 subtractive
 *   16          4       alpha           f32, learning rate α (Eq. 5.6)
 *   20          4       gamma           f32, discount factor γ (Eq. 5.6)
 *   24          4       epsilon_decay   f32, d of the ε schedule (Table 5.2)
 *   28          4       epsilon_period  u32, iterations between decays (Table 5.2)
 *   32          4       epsilon_min     f32, ε's floor
 *   36          4       epsilon         f32, ε for the next selection
 *   40          4       iterations      u32, updates applied so far
 *   44          1       encoding_len    u8, E, 1 .. HH_POLICY_ENCODING_MAX (32)
 *   45          1       reserved        0
 *   46          2       set_len         u16, S, 1 .. HH_POLICY_SET_MAX (512)
 *   48          E       encoding_id     the state encoding's name, e.g. "table5.1"
 *   48+E        S       heuristic_set   the heuristic set's canonical text,
 *                                       e.g. "exploring,circling,flocking"
 *   48+E+S      P       padding         0 .. 3 zero bytes: H is a multiple of 4
 *   H           4·n·k   q               f32 Q(s, h) at H + 4·(s·k + h): row s,
 *                                       heuristic h (hh_qtable.h's layout)
 *   H+4·n·k     2·n     visits          u16 N(s) at H + 4·n·k + 2·s
 *   H+4·n·k+2·n 4       crc32           CRC-32/ISO-HDLC (zlib's crc32) of every
 *                                       byte before it, stored little-endian
 *
 * Total: H + 4·n·k + 2·n + 4 bytes (hh_policy_size); for k = 8 with the
 * texts "table5.1" and Table 7.2's "bridging_h,raster_h,circling,
 * neighbourhood,raster_v,flocking,sweeping,exploring", H = 136 and the
 * blob is 278668 B. The texts carry no terminator and are compared
 * exactly: the caller's canonical form is the contract.
 *
 * Which learner parameters are stored, and why. A blob holds what a learner
 * needs to continue where it stopped and what gives its Q values their
 * meaning: α and γ (Eq. 5.6: Q estimates the γ-discounted return, so a Q
 * learnt under one γ is not a Q under another, and α is the step the
 * estimates were averaged with); ε, the iteration count and the schedule
 * that moves ε from there (decay mode, d, period, floor). Not stored: ε0
 * and q_initial, which matter only at initialisation and which the stored
 * ε and Q replace. The loader requires the stored parameters to equal the
 * destination table's configuration bit for bit (HH_POLICY_ERR_PARAMS): a
 * resumed learner continues the run's schedule rather than silently taking
 * another. A tool that wants a blob's own parameters reads them with
 * hh_policy_inspect and initialises its table from them.
 *
 * Value types. value_type 1 is f32, the type hh_qtable_t holds (hh_qtable.h
 * says why a float). The code leaves room for a later fixed-point type
 * (a new code, its own element size); a version-1 loader rejects every
 * code but 1 (HH_POLICY_ERR_VALUE_TYPE).
 *
 * Validation. hh_policy_load checks all of the blob before it writes
 * anything: on any status but HH_POLICY_OK the destination table, its Q
 * array and its visit counts are untouched. The checks run in this order
 * and the first failing one is reported:
 *   ARG             a NULL pointer, an uninitialised table (k = 0), an
 *                   identity text empty or too long, or identity state
 *                   bits other than the table's (HH_QTABLE_STATE_BITS)
 *   TRUNCATED       fewer than 48 bytes
 *   BAD_MAGIC       bytes 0 .. 7 are not "SWHHQPOL"
 *   VERSION         version is not 1
 *   HEADER_FIELD    E or S out of range
 *   HEADER_LENGTH   header_bytes is not 48 + E + S + P
 *   TRUNCATED       fewer than H bytes
 *   RESERVED        the reserved byte or a padding byte is not 0
 *   ENCODING        state_bits differs from the identity's
 *   VALUE_TYPE      value_type is not f32
 *   HEURISTIC_COUNT k is not in 1 .. HH_QTABLE_HEURISTICS_MAX
 *   TRUNCATED       fewer bytes than the total the header gives
 *   LENGTH          more bytes than that total (trailing bytes)
 *   CRC             the CRC-32 does not match
 *   ENCODING        encoding_id differs from the identity's
 *   HEURISTIC_SET   heuristic_set differs from the identity's
 *   HEURISTIC_COUNT k differs from the table's
 *   NON_FINITE      a stored f32 (a parameter, ε or a Q value) is NaN or ±inf
 *   PARAMS          a stored parameter differs from the table's configuration
 *   RANGE           ε outside [epsilon_min, 1]
 * The structural checks come before the CRC so that a short or overlong
 * file is reported as such, not as a bad CRC; the comparisons with the
 * caller's identity come after it, so that a corrupted header is reported
 * as corruption rather than as a foreign policy (except state bits, value
 * type and a k out of range, which the total length depends on).
 *
 * Canonical form: every byte of an accepted blob is determined by the
 * table and the identity (padding and reserved bytes are 0, floats are
 * copied as bit patterns), so saving a just-loaded table with the same
 * identity gives back the identical bytes. The fuzzer checks this. */
#ifndef SWARMHH_FIRMWARE_HH_HH_POLICY_H
#define SWARMHH_FIRMWARE_HH_HH_POLICY_H

#include <stddef.h>
#include <stdint.h>

#include "hh_qtable.h"

#define HH_POLICY_MAGIC "SWHHQPOL"
#define HH_POLICY_MAGIC_BYTES 8u
#define HH_POLICY_VERSION 1u
#define HH_POLICY_FIXED_HEADER_BYTES 48u   /* offsets 0 .. 47 */
#define HH_POLICY_ENCODING_MAX 32u         /* [bytes] encoding_id */
#define HH_POLICY_SET_MAX 512u             /* [bytes] heuristic_set: 16 names and commas */
#define HH_POLICY_ALIGN 4u                 /* H is a multiple of this */
#define HH_POLICY_Q_VALUE_BYTES 4u         /* an f32 Q(s, h) */
#define HH_POLICY_VISIT_BYTES 2u           /* a u16 N(s) */
#define HH_POLICY_CRC_BYTES 4u

/* Longest header, and the bytes after it, for k heuristics. */
#define HH_POLICY_HEADER_BYTES_MAX \
    (HH_POLICY_FIXED_HEADER_BYTES + HH_POLICY_ENCODING_MAX + HH_POLICY_SET_MAX)
#define HH_POLICY_BODY_BYTES(k)                                                  \
    (HH_QTABLE_VALUES(k) * HH_POLICY_Q_VALUE_BYTES +                             \
     (size_t)HH_QTABLE_STATES * HH_POLICY_VISIT_BYTES + HH_POLICY_CRC_BYTES)
/* A buffer of this size holds the blob of any k-heuristic table and identity
 * (a static buffer's size; hh_policy_size gives the exact one). */
#define HH_POLICY_BYTES_MAX(k) ((size_t)HH_POLICY_HEADER_BYTES_MAX + HH_POLICY_BODY_BYTES(k))

/* value_type codes. 0 is never written, so a zeroed header is invalid. */
typedef enum hh_policy_value_type {
    HH_POLICY_VALUE_F32 = 1, /* IEEE-754 binary32, 4 bytes */
    HH_POLICY_VALUE_TYPE_COUNT
} hh_policy_value_type_t;

typedef enum hh_policy_status {
    HH_POLICY_OK = 0,
    HH_POLICY_ERR_ARG,             /* a caller bug (see the order above) */
    HH_POLICY_ERR_NO_SPACE,        /* save: the buffer is smaller than the blob */
    HH_POLICY_ERR_TRUNCATED,       /* fewer bytes than the header or the total needs */
    HH_POLICY_ERR_BAD_MAGIC,       /* not a policy blob */
    HH_POLICY_ERR_VERSION,         /* a format version this code does not read */
    HH_POLICY_ERR_HEADER_FIELD,    /* a text length out of range */
    HH_POLICY_ERR_HEADER_LENGTH,   /* header_bytes disagrees with the text lengths */
    HH_POLICY_ERR_RESERVED,        /* the reserved byte or a padding byte is not zero */
    HH_POLICY_ERR_ENCODING,        /* state encoding id or bit count differs */
    HH_POLICY_ERR_VALUE_TYPE,      /* not the value type the table holds */
    HH_POLICY_ERR_HEURISTIC_COUNT, /* k out of range, or not the table's */
    HH_POLICY_ERR_LENGTH,          /* bytes after the CRC: the length disagrees with the header */
    HH_POLICY_ERR_CRC,             /* CRC-32 mismatch: the blob is corrupted */
    HH_POLICY_ERR_HEURISTIC_SET,   /* another heuristic set (text differs) */
    HH_POLICY_ERR_NON_FINITE,      /* a stored float is NaN or infinite */
    HH_POLICY_ERR_PARAMS,          /* learner parameters differ from the table's */
    HH_POLICY_ERR_RANGE,           /* ε outside [epsilon_min, 1] */
    HH_POLICY_STATUS_COUNT
} hh_policy_status_t;

/* What the caller says the policy is of. Both texts are NUL-terminated
 * (the terminator is not stored): encoding_id 1 .. HH_POLICY_ENCODING_MAX
 * bytes naming the state encoding (e.g. "table5.1"), heuristic_set 1 ..
 * HH_POLICY_SET_MAX bytes, the set's canonical text (e.g. the comma list of
 * its heuristics' names in set order). state_bits is the encoding's bit
 * count and must be HH_QTABLE_STATE_BITS, the only size hh_qtable_t has. */
typedef struct hh_policy_identity {
    const char *encoding_id;
    uint8_t state_bits;
    const char *heuristic_set;
} hh_policy_identity_t;

/* A blob's header fields, as stored (host order). The texts point into the
 * blob and are not NUL-terminated. */
typedef struct hh_policy_header {
    uint16_t version;
    uint16_t header_bytes;     /* H */
    uint8_t state_bits;
    uint8_t value_type;        /* hh_policy_value_type_t */
    uint8_t k;
    uint8_t decay;             /* hh_qtable_decay_t, as stored (not checked) */
    float alpha;
    float gamma;
    float epsilon_decay;
    uint32_t epsilon_period;
    float epsilon_min;
    float epsilon;
    uint32_t iterations;
    const char *encoding_id;   /* encoding_len bytes */
    uint8_t encoding_len;
    const char *heuristic_set; /* set_len bytes */
    uint16_t set_len;
    size_t total_bytes;        /* the whole blob, CRC included */
} hh_policy_header_t;

/* Exact blob size for a k-heuristic table under `id`; 0 if k is not in
 * 1 .. HH_QTABLE_HEURISTICS_MAX or the identity is invalid (ARG above). */
size_t hh_policy_size(uint8_t k, const hh_policy_identity_t *id);

/* Serialise table `t` under `id` into buf[0 .. cap-1]; *len_out = the blob's
 * length (hh_policy_size). On failure neither buf nor *len_out is touched.
 * Errors: ARG; NO_SPACE; NON_FINITE (a Q value written into the storage
 * directly) and RANGE (ε), so that everything saved loads. */
hh_policy_status_t hh_policy_save(const hh_qtable_t *t, const hh_policy_identity_t *id,
                                  uint8_t *buf, size_t cap, size_t *len_out);

/* Load blob[0 .. len-1] into `t`, a table the caller initialised
 * (hh_qtable_init) with k heuristics and the configuration the policy was
 * learnt with: on HH_POLICY_OK its Q values, visit counts, ε and iteration
 * count are the blob's (bit for bit); on any other status nothing in `t` or
 * its storage has changed. Checks and their order: the comment above. */
hh_policy_status_t hh_policy_load(hh_qtable_t *t, const hh_policy_identity_t *id,
                                  const uint8_t *blob, size_t len);

/* Parse the header of blob[0 .. len-1] into *out, for tools: len may stop
 * anywhere after the header (the Q table and CRC are not read). Runs the
 * load's checks up to the first HEURISTIC_COUNT (k in range), without an
 * identity or table: TRUNCATED, BAD_MAGIC, VERSION, HEADER_FIELD,
 * HEADER_LENGTH, RESERVED, ENCODING for state_bits other than
 * HH_QTABLE_STATE_BITS, VALUE_TYPE, HEURISTIC_COUNT; ARG for NULL. *out is written only on HH_POLICY_OK. */
hh_policy_status_t hh_policy_inspect(const uint8_t *blob, size_t len, hh_policy_header_t *out);

/* A short constant English description of `status` ("ok", "truncated",
 * ...); "unknown status" outside the enum. Never NULL. */
const char *hh_policy_status_str(hh_policy_status_t status);

/* CRC-32/ISO-HDLC of data[0 .. len-1] (data may be NULL when len is 0):
 * polynomial 0xEDB88320 reflected, initial value and final XOR 0xFFFFFFFF;
 * zlib's and Python's zlib.crc32, and the same function as the radio
 * frame's proto_crc32. Check value: "123456789" → 0xCBF43926. */
uint32_t hh_policy_crc32(const uint8_t *data, size_t len);

#endif /* SWARMHH_FIRMWARE_HH_HH_POLICY_H */
