/* Tests for firmware/hh/hh_policy.c: every field at the offset hh_policy.h
 * documents, the size for Table 7.2's 8 heuristics, bit-exact round trips
 * for k = 1, 8 and 16 (Q, N(s), ε, iterations), a resumed learner that
 * continues exactly as the original, every rejection class from a crafted
 * blob with the destination table unchanged (its struct, Q and N compared
 * byte for byte), and a single flipped bit refused anywhere in a blob.
 * Built against firmware/hh alone (DESIGN.md invariant 1). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <string.h>

#include "hh_policy.h"
#include "rng_for_tests.h"

/* The format's offsets, written out from hh_policy.h's table so that a
 * layout change in the code fails here. */
#define AT_VERSION 8u
#define AT_HEADER_BYTES 10u
#define AT_STATE_BITS 12u
#define AT_VALUE_TYPE 13u
#define AT_K 14u
#define AT_DECAY 15u
#define AT_ALPHA 16u
#define AT_GAMMA 20u
#define AT_EPSILON_DECAY 24u
#define AT_EPSILON_PERIOD 28u
#define AT_EPSILON_MIN 32u
#define AT_EPSILON 36u
#define AT_ITERATIONS 40u
#define AT_ENCODING_LEN 44u
#define AT_RESERVED 45u
#define AT_SET_LEN 46u
#define AT_TEXTS 48u

#define K_MAX HH_QTABLE_HEURISTICS_MAX
#define BLOB_CAP (HH_POLICY_BYTES_MAX(K_MAX) + 16u)

/* Storage for two tables (source and destination), blobs and snapshots:
 * big, so static; the tests are the caller. */
static float g_q_src[HH_QTABLE_VALUES(K_MAX)];
static uint16_t g_n_src[HH_QTABLE_STATES];
static float g_q_dst[HH_QTABLE_VALUES(K_MAX)];
static uint16_t g_n_dst[HH_QTABLE_STATES];
static float g_q_snap[HH_QTABLE_VALUES(K_MAX)];
static uint16_t g_n_snap[HH_QTABLE_STATES];
static uint8_t g_blob[BLOB_CAP];
static uint8_t g_blob2[BLOB_CAP];

/* Texts of 8 + 3 bytes: 59 header bytes before padding, so P = 1. */
static const hh_policy_identity_t ID = { "test.enc", 13u, "a,b" };
static const char TABLE_7_2_SET[] =
    "bridging_h,raster_h,circling,neighbourhood,raster_v,flocking,sweeping,exploring";

static uint32_t rd32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static uint16_t rd16(const uint8_t *p)
{
    return (uint16_t)(p[0] | (p[1] << 8));
}

static void wr32(uint8_t *p, uint32_t v)
{
    for (unsigned i = 0; i < 4u; ++i) {
        p[i] = (uint8_t)(v >> (8u * i));
    }
}

static uint32_t bits(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

static void wr_f32(uint8_t *p, float f)
{
    wr32(p, bits(f));
}

/* Re-seal a hand-edited blob: the CRC of everything before its last 4 bytes. */
static void reseal(uint8_t *b, size_t len)
{
    wr32(b + len - 4u, hh_policy_crc32(b, len - 4u));
}

static void init(hh_qtable_t *t, uint8_t k, float *q, uint16_t *n)
{
    const hh_qtable_config_t c = hh_qtable_default_config();
    assert_true(hh_qtable_init(t, &c, k, q, HH_QTABLE_VALUES(k), n, HH_QTABLE_STATES));
}

/* A learnt-looking table: random Q of both signs with the awkward bit
 * patterns (-0, a subnormal, ±FLT_MAX), random N(s) including 0 and the
 * saturated 65535, and ε and the iteration count of a learner part-way. */
static void fill(hh_qtable_t *t, uint8_t k, float *q, uint16_t *n, uint32_t seed)
{
    init(t, k, q, n);
    uint32_t s = seed;
    for (uint16_t st = 0; st < HH_QTABLE_STATES; ++st) {
        for (uint8_t h = 0; h < k; ++h) {
            assert_true(hh_qtable_set(t, st, h, (float)((unit01(&s) - 0.5) * 200.0)));
        }
        n[st] = (uint16_t)xorshift32(&s);
    }
    const float special[] = { -0.0f, FLT_MIN / 4.0f, FLT_MAX, -FLT_MAX };
    for (size_t i = 0; i < sizeof special / sizeof special[0]; ++i) {
        q[i] = special[i];
    }
    n[0] = 0u;
    n[1] = HH_QTABLE_VISITS_MAX;
    assert_true(hh_qtable_restore_progress(t, 0.2048f, 1000u + seed));
}

static size_t save(const hh_qtable_t *t, const hh_policy_identity_t *id, uint8_t *buf)
{
    size_t len = 0;
    assert_int_equal(hh_policy_save(t, id, buf, BLOB_CAP, &len), HH_POLICY_OK);
    assert_int_equal(len, hh_policy_size(t->k, id));
    return len;
}

static void snapshot(const hh_qtable_t *t, hh_qtable_t *copy)
{
    *copy = *t;
    memcpy(g_q_snap, t->q, HH_QTABLE_VALUES(t->k) * sizeof(float));
    memcpy(g_n_snap, t->visits, sizeof g_n_snap);
}

static void assert_unchanged(const hh_qtable_t *t, const hh_qtable_t *copy)
{
    assert_memory_equal(t, copy, sizeof *t);
    assert_memory_equal(t->q, g_q_snap, HH_QTABLE_VALUES(t->k) * sizeof(float));
    assert_memory_equal(t->visits, g_n_snap, sizeof g_n_snap);
}

/* The destination of the rejection tests: a learnt table of its own (seed
 * 99), so that a partial load would show. */
static void dst_table(hh_qtable_t *t, uint8_t k)
{
    fill(t, k, g_q_dst, g_n_dst, 99u);
}

/* Load `blob` into `t` under `id`: the status must be `want` and t (its
 * struct, Q and N) byte for byte what it was. */
static void expect_rejected_by(hh_qtable_t *t, const hh_policy_identity_t *id, const uint8_t *blob,
                               size_t len, hh_policy_status_t want)
{
    hh_qtable_t before;
    snapshot(t, &before);
    const hh_policy_status_t got = hh_policy_load(t, id, blob, len);
    if (got != want) {
        fail_msg("load gave '%s', expected '%s'", hh_policy_status_str(got), hh_policy_status_str(want));
    }
    assert_unchanged(t, &before);
}

static void expect_rejected(const uint8_t *blob, size_t len, hh_policy_status_t want)
{
    hh_qtable_t t;
    dst_table(&t, 2u);
    expect_rejected_by(&t, &ID, blob, len, want);
}

/* A valid k = 2 blob under ID in g_blob, from seed 7; its length. */
static size_t good_blob(void)
{
    hh_qtable_t src;
    fill(&src, 2u, g_q_src, g_n_src, 7u);
    return save(&src, &ID, g_blob);
}

/* ---- format ------------------------------------------------------------------ */

static void test_crc32_is_zlibs_with_the_check_value(void **state)
{
    (void)state;
    assert_int_equal(hh_policy_crc32((const uint8_t *)"123456789", 9u), 0xCBF43926u);
    assert_int_equal(hh_policy_crc32(NULL, 0u), 0u);
    /* zlib.crc32(b"a") */
    assert_int_equal(hh_policy_crc32((const uint8_t *)"a", 1u), 0xE8B7BE43u);
}

static void test_a_table_7_2_policy_of_8_heuristics_is_278668_bytes(void **state)
{
    (void)state;
    const hh_policy_identity_t id = { "table5.1", 13u, TABLE_7_2_SET };
    assert_int_equal(strlen(TABLE_7_2_SET), 79);
    /* H = 48 + 8 + 79 = 135, padded to 136; 8192·8·4 Q; 8192·2 N; CRC 4. */
    assert_int_equal(hh_policy_size(8u, &id), 136u + 262144u + 16384u + 4u);
    assert_int_equal(hh_policy_size(8u, &id), 278668u);
    assert_true(hh_policy_size(8u, &id) <= HH_POLICY_BYTES_MAX(8));
    assert_int_equal(hh_policy_size(1u, &ID), 60u + 32768u + 16384u + 4u);
    assert_int_equal(hh_policy_size(0u, &id), 0u);
    assert_int_equal(hh_policy_size(17u, &id), 0u);
    const hh_policy_identity_t bad_bits = { "table5.1", 12u, TABLE_7_2_SET };
    assert_int_equal(hh_policy_size(8u, &bad_bits), 0u);
    assert_int_equal(hh_policy_size(8u, NULL), 0u);
}

static void test_every_field_is_at_its_documented_offset(void **state)
{
    (void)state;
    hh_qtable_t t;
    fill(&t, 2u, g_q_src, g_n_src, 3u);
    const size_t len = save(&t, &ID, g_blob);
    const uint8_t *b = g_blob;
    assert_memory_equal(b, "SWHHQPOL", 8u);
    assert_int_equal(rd16(b + AT_VERSION), 1);
    assert_int_equal(rd16(b + AT_HEADER_BYTES), 60);
    assert_int_equal(b[AT_STATE_BITS], 13);
    assert_int_equal(b[AT_VALUE_TYPE], 1);
    assert_int_equal(b[AT_K], 2);
    assert_int_equal(b[AT_DECAY], 0);
    assert_int_equal(rd32(b + AT_ALPHA), bits(0.01f));
    assert_int_equal(rd32(b + AT_GAMMA), bits(0.7f));
    assert_int_equal(rd32(b + AT_EPSILON_DECAY), bits(0.2f));
    assert_int_equal(rd32(b + AT_EPSILON_PERIOD), 200);
    assert_int_equal(rd32(b + AT_EPSILON_MIN), bits(0.0f));
    assert_int_equal(rd32(b + AT_EPSILON), bits(0.2048f));
    assert_int_equal(rd32(b + AT_ITERATIONS), 1003);
    assert_int_equal(b[AT_ENCODING_LEN], 8);
    assert_int_equal(b[AT_RESERVED], 0);
    assert_int_equal(rd16(b + AT_SET_LEN), 3);
    assert_memory_equal(b + AT_TEXTS, "test.enca,b", 11u);
    assert_int_equal(b[59], 0); /* padding */
    const size_t n = HH_QTABLE_STATES;
    for (uint16_t s = 0; s < n; s = (uint16_t)(s + 1021u)) {
        for (uint8_t h = 0; h < 2u; ++h) {
            assert_int_equal(rd32(b + 60u + 4u * ((size_t)s * 2u + h)), bits(hh_qtable_q(&t, s, h)));
        }
        assert_int_equal(rd16(b + 60u + 4u * n * 2u + 2u * s), hh_qtable_visits(&t, s));
    }
    assert_int_equal(len, 60u + 4u * n * 2u + 2u * n + 4u);
    assert_int_equal(rd32(b + len - 4u), hh_policy_crc32(b, len - 4u));
}

static void test_inspect_reads_the_header_alone(void **state)
{
    (void)state;
    hh_qtable_t t;
    fill(&t, 2u, g_q_src, g_n_src, 3u);
    const size_t len = save(&t, &ID, g_blob);
    hh_policy_header_t h;
    /* The first 60 bytes are the header: enough, and the CRC is not read. */
    assert_int_equal(hh_policy_inspect(g_blob, 60u, &h), HH_POLICY_OK);
    assert_int_equal(h.version, 1);
    assert_int_equal(h.header_bytes, 60);
    assert_int_equal(h.state_bits, 13);
    assert_int_equal(h.value_type, HH_POLICY_VALUE_F32);
    assert_int_equal(h.k, 2);
    assert_int_equal(h.decay, HH_QTABLE_DECAY_MULTIPLICATIVE);
    assert_true(h.alpha == 0.01f && h.gamma == 0.7f && h.epsilon_decay == 0.2f);
    assert_int_equal(h.epsilon_period, 200);
    assert_true(h.epsilon_min == 0.0f && h.epsilon == 0.2048f);
    assert_int_equal(h.iterations, 1003);
    assert_int_equal(h.encoding_len, 8);
    assert_memory_equal(h.encoding_id, "test.enc", 8u);
    assert_int_equal(h.set_len, 3);
    assert_memory_equal(h.heuristic_set, "a,b", 3u);
    assert_int_equal(h.total_bytes, len);

    hh_policy_header_t untouched;
    memset(&untouched, 0x5A, sizeof untouched);
    hh_policy_header_t out = untouched;
    assert_int_equal(hh_policy_inspect(g_blob, 59u, &out), HH_POLICY_ERR_TRUNCATED);
    assert_memory_equal(&out, &untouched, sizeof out);
    assert_int_equal(hh_policy_inspect(g_blob, 47u, &out), HH_POLICY_ERR_TRUNCATED);
    g_blob[0] = 'X';
    assert_int_equal(hh_policy_inspect(g_blob, len, &out), HH_POLICY_ERR_BAD_MAGIC);
    assert_memory_equal(&out, &untouched, sizeof out);
    assert_int_equal(hh_policy_inspect(NULL, len, &out), HH_POLICY_ERR_ARG);
    assert_int_equal(hh_policy_inspect(g_blob, len, NULL), HH_POLICY_ERR_ARG);
}

/* ---- round trips ------------------------------------------------------------- */

static void round_trip(uint8_t k, uint32_t seed)
{
    hh_qtable_t src;
    fill(&src, k, g_q_src, g_n_src, seed);
    const size_t len = save(&src, &ID, g_blob);
    hh_qtable_t dst;
    init(&dst, k, g_q_dst, g_n_dst);
    assert_int_equal(hh_policy_load(&dst, &ID, g_blob, len), HH_POLICY_OK);
    assert_memory_equal(g_q_dst, g_q_src, HH_QTABLE_VALUES(k) * sizeof(float));
    assert_memory_equal(g_n_dst, g_n_src, sizeof g_n_src);
    assert_int_equal(bits(hh_qtable_epsilon(&dst)), bits(hh_qtable_epsilon(&src)));
    assert_int_equal(hh_qtable_iterations(&dst), hh_qtable_iterations(&src));
    assert_int_equal(hh_qtable_count(&dst), k);
    /* Canonical: the loaded table saves to the same bytes. */
    size_t len2 = 0;
    assert_int_equal(hh_policy_save(&dst, &ID, g_blob2, BLOB_CAP, &len2), HH_POLICY_OK);
    assert_int_equal(len2, len);
    assert_memory_equal(g_blob2, g_blob, len);
}

static void test_round_trip_is_bit_exact_for_1_heuristic(void **state)
{
    (void)state;
    round_trip(1u, 11u);
}

static void test_round_trip_is_bit_exact_for_8_heuristics(void **state)
{
    (void)state;
    round_trip(8u, 12u);
}

static void test_round_trip_is_bit_exact_for_16_heuristics(void **state)
{
    (void)state;
    round_trip(16u, 13u);
}

static void test_a_resumed_learner_continues_exactly_as_the_original(void **state)
{
    (void)state;
    /* Learn 450 iterations, save; learn 500 more in the original and, from
     * the blob, in a fresh table: the same Q, N, ε and iterations, bit for
     * bit (ε decays at 600 and 800 in both). */
    const uint8_t k = 4u;
    hh_qtable_t a;
    init(&a, k, g_q_src, g_n_src);
    uint32_t s = 5u;
    for (unsigned i = 0; i < 450u; ++i) {
        const uint16_t st = (uint16_t)(xorshift32(&s) % 64u);
        assert_true(hh_qtable_update(&a, st, hh_qtable_select(&a, st, xorshift32(&s)),
                                     (float)unit01(&s), (uint16_t)(xorshift32(&s) % 64u)));
    }
    const size_t len = save(&a, &ID, g_blob);
    hh_qtable_t b;
    init(&b, k, g_q_dst, g_n_dst);
    assert_int_equal(hh_policy_load(&b, &ID, g_blob, len), HH_POLICY_OK);
    for (unsigned i = 0; i < 500u; ++i) {
        const uint16_t st = (uint16_t)(xorshift32(&s) % 64u);
        const uint32_t w = xorshift32(&s);
        const uint8_t ha = hh_qtable_select(&a, st, w);
        assert_int_equal(hh_qtable_select(&b, st, w), ha);
        const float r = (float)unit01(&s);
        const uint16_t next = (uint16_t)(xorshift32(&s) % 64u);
        assert_true(hh_qtable_update(&a, st, ha, r, next));
        assert_true(hh_qtable_update(&b, st, ha, r, next));
    }
    assert_memory_equal(g_q_dst, g_q_src, HH_QTABLE_VALUES(k) * sizeof(float));
    assert_memory_equal(g_n_dst, g_n_src, sizeof g_n_src);
    assert_int_equal(bits(hh_qtable_epsilon(&b)), bits(hh_qtable_epsilon(&a)));
    assert_int_equal(hh_qtable_iterations(&b), 950);
    assert_true(hh_qtable_epsilon(&b) < 0.5f * 0.8f * 0.8f * 0.8f); /* four decays, not three */
}

/* ---- save errors ------------------------------------------------------------- */

static void test_save_refuses_bad_arguments_a_short_buffer_and_unloadable_values(void **state)
{
    (void)state;
    hh_qtable_t t;
    fill(&t, 2u, g_q_src, g_n_src, 3u);
    const size_t need = hh_policy_size(2u, &ID);
    memset(g_blob, 0xEE, need);
    size_t len = 12345u;
    assert_int_equal(hh_policy_save(&t, &ID, g_blob, need - 1u, &len), HH_POLICY_ERR_NO_SPACE);
    assert_int_equal(hh_policy_save(NULL, &ID, g_blob, need, &len), HH_POLICY_ERR_ARG);
    assert_int_equal(hh_policy_save(&t, NULL, g_blob, need, &len), HH_POLICY_ERR_ARG);
    assert_int_equal(hh_policy_save(&t, &ID, NULL, need, &len), HH_POLICY_ERR_ARG);
    assert_int_equal(hh_policy_save(&t, &ID, g_blob, need, NULL), HH_POLICY_ERR_ARG);
    char long_enc[HH_POLICY_ENCODING_MAX + 2u];
    memset(long_enc, 'e', sizeof long_enc - 1u);
    long_enc[sizeof long_enc - 1u] = '\0';
    char long_set[HH_POLICY_SET_MAX + 2u];
    memset(long_set, 's', sizeof long_set - 1u);
    long_set[sizeof long_set - 1u] = '\0';
    const hh_policy_identity_t bad[] = {
        { NULL, 13u, "a,b" }, { "e", 13u, NULL }, { "", 13u, "a,b" }, { "e", 13u, "" },
        { long_enc, 13u, "a,b" }, { "e", 13u, long_set }, { "e", 12u, "a,b" },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        assert_int_equal(hh_policy_save(&t, &bad[i], g_blob, need, &len), HH_POLICY_ERR_ARG);
    }
    /* The longest texts are allowed. */
    long_enc[HH_POLICY_ENCODING_MAX] = '\0';
    long_set[HH_POLICY_SET_MAX] = '\0';
    const hh_policy_identity_t longest = { long_enc, 13u, long_set };
    assert_int_equal(hh_policy_size(2u, &longest), HH_POLICY_BYTES_MAX(2));

    hh_qtable_t dead;
    const hh_qtable_config_t c = hh_qtable_default_config();
    assert_false(hh_qtable_init(&dead, &c, 0u, g_q_dst, HH_QTABLE_VALUES(1), g_n_dst, HH_QTABLE_STATES));
    assert_int_equal(hh_policy_save(&dead, &ID, g_blob, need, &len), HH_POLICY_ERR_ARG);

    g_q_src[77] = (float)NAN; /* written into the storage behind the table's back */
    assert_int_equal(hh_policy_save(&t, &ID, g_blob, need, &len), HH_POLICY_ERR_NON_FINITE);
    g_q_src[77] = 1.0f;
    t.epsilon = 1.5f;
    assert_int_equal(hh_policy_save(&t, &ID, g_blob, need, &len), HH_POLICY_ERR_RANGE);
    assert_int_equal(len, 12345u);
    for (size_t i = 0; i < need; ++i) {
        assert_int_equal(g_blob[i], 0xEE);
    }
}

/* ---- every rejection, the table unchanged ------------------------------------- */

static void test_load_refuses_bad_arguments(void **state)
{
    (void)state;
    const size_t len = good_blob();
    expect_rejected(NULL, len, HH_POLICY_ERR_ARG);
    const hh_policy_identity_t bad[] = {
        { NULL, 13u, "a,b" }, { "test.enc", 13u, NULL }, { "", 13u, "a,b" },
        { "test.enc", 13u, "" }, { "test.enc", 14u, "a,b" },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        hh_qtable_t t;
        dst_table(&t, 2u);
        expect_rejected_by(&t, &bad[i], g_blob, len, HH_POLICY_ERR_ARG);
    }
    hh_qtable_t t;
    dst_table(&t, 2u);
    expect_rejected_by(&t, NULL, g_blob, len, HH_POLICY_ERR_ARG);
    assert_int_equal(hh_policy_load(NULL, &ID, g_blob, len), HH_POLICY_ERR_ARG);
    /* An uninitialised table (init failed: k = 0). */
    hh_qtable_t dead;
    const hh_qtable_config_t c = hh_qtable_default_config();
    assert_false(hh_qtable_init(&dead, &c, 0u, g_q_dst, HH_QTABLE_VALUES(2), g_n_dst, HH_QTABLE_STATES));
    hh_qtable_t dead_before = dead;
    assert_int_equal(hh_policy_load(&dead, &ID, g_blob, len), HH_POLICY_ERR_ARG);
    assert_memory_equal(&dead, &dead_before, sizeof dead);
}

static void test_load_refuses_truncated_blobs(void **state)
{
    (void)state;
    const size_t len = good_blob();
    const size_t cuts[] = { 0u, 1u, 47u, 48u, 59u, 60u, 61u, len / 2u, len - 4u, len - 1u };
    for (size_t i = 0; i < sizeof cuts / sizeof cuts[0]; ++i) {
        expect_rejected(g_blob, cuts[i], HH_POLICY_ERR_TRUNCATED);
    }
}

static void test_load_refuses_a_bad_magic_and_other_versions(void **state)
{
    (void)state;
    const size_t len = good_blob();
    memcpy(g_blob2, g_blob, len);
    g_blob2[7] = 'X';
    reseal(g_blob2, len);
    expect_rejected(g_blob2, len, HH_POLICY_ERR_BAD_MAGIC);
    const uint16_t versions[] = { 0u, 2u, 0x0100u };
    for (size_t i = 0; i < sizeof versions / sizeof versions[0]; ++i) {
        memcpy(g_blob2, g_blob, len);
        g_blob2[AT_VERSION] = (uint8_t)versions[i];
        g_blob2[AT_VERSION + 1u] = (uint8_t)(versions[i] >> 8);
        reseal(g_blob2, len);
        expect_rejected(g_blob2, len, HH_POLICY_ERR_VERSION);
    }
}

static void test_load_refuses_bad_text_lengths_header_lengths_and_reserved_bytes(void **state)
{
    (void)state;
    const size_t len = good_blob();
    const struct { size_t at; uint8_t value; hh_policy_status_t want; } edits[] = {
        { AT_ENCODING_LEN, 0u, HH_POLICY_ERR_HEADER_FIELD },
        { AT_ENCODING_LEN, 33u, HH_POLICY_ERR_HEADER_FIELD },
        { AT_SET_LEN, 0u, HH_POLICY_ERR_HEADER_FIELD },                /* S = 0 */
        { AT_SET_LEN + 1u, 2u, HH_POLICY_ERR_HEADER_FIELD },           /* S = 515 */
        { AT_HEADER_BYTES, 64u, HH_POLICY_ERR_HEADER_LENGTH },
        { AT_HEADER_BYTES, 59u, HH_POLICY_ERR_HEADER_LENGTH },
        { AT_HEADER_BYTES + 1u, 1u, HH_POLICY_ERR_HEADER_LENGTH },
        { AT_ENCODING_LEN, 1u, HH_POLICY_ERR_HEADER_LENGTH },          /* H would be 52 */
        { AT_RESERVED, 1u, HH_POLICY_ERR_RESERVED },
        { 59u, 0x80u, HH_POLICY_ERR_RESERVED },                        /* the padding byte */
    };
    for (size_t i = 0; i < sizeof edits / sizeof edits[0]; ++i) {
        memcpy(g_blob2, g_blob, len);
        g_blob2[edits[i].at] = edits[i].value;
        reseal(g_blob2, len);
        expect_rejected(g_blob2, len, edits[i].want);
    }
    /* E = 9: 48 + 9 + 3 = 60 needs no padding, so the header length still
     * agrees and the padding byte becomes text; the texts then differ from
     * the identity's. */
    memcpy(g_blob2, g_blob, len);
    g_blob2[AT_ENCODING_LEN] = 9u;
    reseal(g_blob2, len);
    expect_rejected(g_blob2, len, HH_POLICY_ERR_ENCODING);
}

static void test_load_refuses_another_state_encoding(void **state)
{
    (void)state;
    const size_t len = good_blob();
    /* Bit count. */
    memcpy(g_blob2, g_blob, len);
    g_blob2[AT_STATE_BITS] = 12u;
    reseal(g_blob2, len);
    expect_rejected(g_blob2, len, HH_POLICY_ERR_ENCODING);
    /* Identifier, same length. */
    memcpy(g_blob2, g_blob, len);
    g_blob2[AT_TEXTS + 7u] = 'd';
    reseal(g_blob2, len);
    expect_rejected(g_blob2, len, HH_POLICY_ERR_ENCODING);
    /* Identifier, the caller's differs. */
    hh_qtable_t t;
    dst_table(&t, 2u);
    const hh_policy_identity_t other = { "table5.1", 13u, "a,b" };
    expect_rejected_by(&t, &other, g_blob, len, HH_POLICY_ERR_ENCODING);
    const hh_policy_identity_t prefix = { "test.en", 13u, "a,b" };
    expect_rejected_by(&t, &prefix, g_blob, len, HH_POLICY_ERR_ENCODING);
}

static void test_load_refuses_another_value_type(void **state)
{
    (void)state;
    const size_t len = good_blob();
    const uint8_t types[] = { 0u, 2u, 255u };
    for (size_t i = 0; i < sizeof types / sizeof types[0]; ++i) {
        memcpy(g_blob2, g_blob, len);
        g_blob2[AT_VALUE_TYPE] = types[i];
        reseal(g_blob2, len);
        expect_rejected(g_blob2, len, HH_POLICY_ERR_VALUE_TYPE);
    }
}

static void test_load_refuses_another_heuristic_count(void **state)
{
    (void)state;
    size_t len = good_blob();
    const uint8_t ks[] = { 0u, 17u };
    for (size_t i = 0; i < sizeof ks / sizeof ks[0]; ++i) {
        memcpy(g_blob2, g_blob, len);
        g_blob2[AT_K] = ks[i];
        reseal(g_blob2, len);
        expect_rejected(g_blob2, len, HH_POLICY_ERR_HEURISTIC_COUNT);
    }
    /* A whole, valid blob of 3 heuristics under the same texts, into a
     * 2-heuristic table. */
    hh_qtable_t src3;
    fill(&src3, 3u, g_q_src, g_n_src, 8u);
    len = save(&src3, &ID, g_blob2);
    expect_rejected(g_blob2, len, HH_POLICY_ERR_HEURISTIC_COUNT);
    /* Its k field alone set to 2: the length no longer agrees. */
    g_blob2[AT_K] = 2u;
    reseal(g_blob2, len);
    expect_rejected(g_blob2, len, HH_POLICY_ERR_LENGTH);
}

static void test_load_refuses_trailing_bytes(void **state)
{
    (void)state;
    const size_t len = good_blob();
    g_blob[len] = 0u;
    expect_rejected(g_blob, len + 1u, HH_POLICY_ERR_LENGTH);
    /* Even when the extra bytes carry a CRC of all before them. */
    memcpy(g_blob2, g_blob, len);
    reseal(g_blob2, len + 4u);
    expect_rejected(g_blob2, len + 4u, HH_POLICY_ERR_LENGTH);
}

static void test_load_refuses_a_bad_crc(void **state)
{
    (void)state;
    const size_t len = good_blob();
    const size_t at[] = { 60u, len / 2u, len - 5u, len - 4u, len - 1u };
    for (size_t i = 0; i < sizeof at / sizeof at[0]; ++i) {
        memcpy(g_blob2, g_blob, len);
        g_blob2[at[i]] ^= 0x10u;
        expect_rejected(g_blob2, len, HH_POLICY_ERR_CRC);
    }
}

static void test_load_refuses_another_heuristic_set(void **state)
{
    (void)state;
    const size_t len = good_blob();
    memcpy(g_blob2, g_blob, len);
    g_blob2[AT_TEXTS + 8u + 2u] = 'c'; /* "a,c" */
    reseal(g_blob2, len);
    expect_rejected(g_blob2, len, HH_POLICY_ERR_HEURISTIC_SET);
    hh_qtable_t t;
    dst_table(&t, 2u);
    const hh_policy_identity_t reordered = { "test.enc", 13u, "b,a" };
    expect_rejected_by(&t, &reordered, g_blob, len, HH_POLICY_ERR_HEURISTIC_SET);
    const hh_policy_identity_t longer = { "test.enc", 13u, "a,b,c" };
    expect_rejected_by(&t, &longer, g_blob, len, HH_POLICY_ERR_HEURISTIC_SET);
    const hh_policy_identity_t case_differs = { "test.enc", 13u, "A,b" };
    expect_rejected_by(&t, &case_differs, g_blob, len, HH_POLICY_ERR_HEURISTIC_SET);
}

static void test_load_refuses_non_finite_values(void **state)
{
    (void)state;
    const size_t len = good_blob();
    const size_t q_last = 60u + 4u * (HH_QTABLE_VALUES(2) - 1u);
    const struct { size_t at; float value; } edits[] = {
        { 60u, (float)NAN },      { q_last, (float)INFINITY }, { 64u, -(float)INFINITY },
        { AT_ALPHA, (float)NAN }, { AT_GAMMA, (float)INFINITY }, { AT_EPSILON, (float)NAN },
        { AT_EPSILON_DECAY, (float)NAN }, { AT_EPSILON_MIN, (float)INFINITY },
    };
    for (size_t i = 0; i < sizeof edits / sizeof edits[0]; ++i) {
        memcpy(g_blob2, g_blob, len);
        wr_f32(g_blob2 + edits[i].at, edits[i].value);
        reseal(g_blob2, len);
        expect_rejected(g_blob2, len, HH_POLICY_ERR_NON_FINITE);
    }
    /* A NaN with a payload, not the default one. */
    memcpy(g_blob2, g_blob, len);
    wr32(g_blob2 + 68u, 0x7F800001u);
    reseal(g_blob2, len);
    expect_rejected(g_blob2, len, HH_POLICY_ERR_NON_FINITE);
}

static void test_load_refuses_other_learner_parameters(void **state)
{
    (void)state;
    const size_t len = good_blob();
    const struct { size_t at; uint32_t value; } edits[] = {
        { AT_ALPHA, 0 },   { AT_GAMMA, 0 },       { AT_EPSILON_DECAY, 0 },
        { AT_EPSILON_PERIOD, 100u }, { AT_EPSILON_MIN, 0 },
    };
    const float floats[] = { 0.1f, 0.9f, 0.1f, 0.0f, -0.0f }; /* -0 is not 0, bit for bit */
    for (size_t i = 0; i < sizeof edits / sizeof edits[0]; ++i) {
        memcpy(g_blob2, g_blob, len);
        wr32(g_blob2 + edits[i].at, edits[i].at == AT_EPSILON_PERIOD ? edits[i].value : bits(floats[i]));
        reseal(g_blob2, len);
        expect_rejected(g_blob2, len, HH_POLICY_ERR_PARAMS);
    }
    memcpy(g_blob2, g_blob, len);
    g_blob2[AT_DECAY] = (uint8_t)HH_QTABLE_DECAY_SUBTRACTIVE;
    reseal(g_blob2, len);
    expect_rejected(g_blob2, len, HH_POLICY_ERR_PARAMS);
    memcpy(g_blob2, g_blob, len);
    g_blob2[AT_DECAY] = 7u;
    reseal(g_blob2, len);
    expect_rejected(g_blob2, len, HH_POLICY_ERR_PARAMS);
    /* The blob untouched, the table configured otherwise. */
    hh_qtable_config_t c = hh_qtable_default_config();
    c.gamma = 0.9f;
    hh_qtable_t t;
    assert_true(hh_qtable_init(&t, &c, 2u, g_q_dst, HH_QTABLE_VALUES(2), g_n_dst, HH_QTABLE_STATES));
    expect_rejected_by(&t, &ID, g_blob, len, HH_POLICY_ERR_PARAMS);
}

static void test_load_refuses_an_epsilon_out_of_range(void **state)
{
    (void)state;
    const size_t len = good_blob();
    const float eps[] = { 1.0000001f, 2.0f, -0.25f };
    for (size_t i = 0; i < sizeof eps / sizeof eps[0]; ++i) {
        memcpy(g_blob2, g_blob, len);
        wr_f32(g_blob2 + AT_EPSILON, eps[i]);
        reseal(g_blob2, len);
        expect_rejected(g_blob2, len, HH_POLICY_ERR_RANGE);
    }
    /* Below a floor: a table (and a blob) with epsilon_min 0.1. */
    hh_qtable_config_t c = hh_qtable_default_config();
    c.epsilon_min = 0.1f;
    hh_qtable_t src;
    assert_true(hh_qtable_init(&src, &c, 2u, g_q_src, HH_QTABLE_VALUES(2), g_n_src, HH_QTABLE_STATES));
    const size_t len2 = save(&src, &ID, g_blob2);
    wr_f32(g_blob2 + AT_EPSILON, 0.05f);
    reseal(g_blob2, len2);
    hh_qtable_t t;
    assert_true(hh_qtable_init(&t, &c, 2u, g_q_dst, HH_QTABLE_VALUES(2), g_n_dst, HH_QTABLE_STATES));
    expect_rejected_by(&t, &ID, g_blob2, len2, HH_POLICY_ERR_RANGE);
    /* ε = 1 and ε = the floor load. */
    wr_f32(g_blob2 + AT_EPSILON, 0.1f);
    reseal(g_blob2, len2);
    assert_int_equal(hh_policy_load(&t, &ID, g_blob2, len2), HH_POLICY_OK);
    wr_f32(g_blob2 + AT_EPSILON, 1.0f);
    reseal(g_blob2, len2);
    assert_int_equal(hh_policy_load(&t, &ID, g_blob2, len2), HH_POLICY_OK);
    assert_true(hh_qtable_epsilon(&t) == 1.0f);
}

static void test_a_single_flipped_bit_anywhere_is_refused(void **state)
{
    (void)state;
    /* Every bit of the header and of the CRC, and one bit (at random) of
     * every 29th byte of the Q table and visit counts. CRC-32 detects every
     * single-bit error at any length; this proves the loader consults it
     * over the whole blob and that no header bit escapes the checks. */
    hh_qtable_t src;
    fill(&src, 1u, g_q_src, g_n_src, 21u);
    const size_t len = save(&src, &ID, g_blob);
    const size_t header = 60u;
    hh_qtable_t t;
    fill(&t, 1u, g_q_dst, g_n_dst, 99u);
    hh_qtable_t before;
    snapshot(&t, &before);
    uint32_t rng = 77u;
    unsigned flips = 0;
    for (size_t at = 0; at < len; ++at) {
        const bool every_bit = at < header || at >= len - 4u;
        if (!every_bit && at % 29u != 0u) {
            continue;
        }
        for (unsigned bit = 0; bit < 8u; ++bit) {
            const unsigned b = every_bit ? bit : xorshift32(&rng) % 8u;
            g_blob[at] ^= (uint8_t)(1u << b);
            const hh_policy_status_t got = hh_policy_load(&t, &ID, g_blob, len);
            g_blob[at] ^= (uint8_t)(1u << b);
            if (got == HH_POLICY_OK) {
                fail_msg("byte %zu bit %u flipped was accepted", at, b);
            }
            flips++;
            if (!every_bit) {
                break;
            }
        }
    }
    assert_unchanged(&t, &before);
    assert_true(flips > 2000u); /* 512 + 1695 */
    assert_int_equal(hh_policy_load(&t, &ID, g_blob, len), HH_POLICY_OK); /* restored: loads */
}

static void test_every_status_has_its_own_text(void **state)
{
    (void)state;
    for (int a = 0; a < (int)HH_POLICY_STATUS_COUNT; ++a) {
        const char *sa = hh_policy_status_str((hh_policy_status_t)a);
        assert_non_null(sa);
        assert_true(strlen(sa) > 0u);
        assert_string_not_equal(sa, "unknown status");
        for (int b = 0; b < a; ++b) {
            assert_string_not_equal(sa, hh_policy_status_str((hh_policy_status_t)b));
        }
    }
    assert_string_equal(hh_policy_status_str(HH_POLICY_STATUS_COUNT), "unknown status");
    assert_string_equal(hh_policy_status_str(HH_POLICY_OK), "ok");
    assert_string_equal(hh_policy_status_str(HH_POLICY_ERR_HEURISTIC_SET), "heuristic set mismatch");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc32_is_zlibs_with_the_check_value),
        cmocka_unit_test(test_a_table_7_2_policy_of_8_heuristics_is_278668_bytes),
        cmocka_unit_test(test_every_field_is_at_its_documented_offset),
        cmocka_unit_test(test_inspect_reads_the_header_alone),
        cmocka_unit_test(test_round_trip_is_bit_exact_for_1_heuristic),
        cmocka_unit_test(test_round_trip_is_bit_exact_for_8_heuristics),
        cmocka_unit_test(test_round_trip_is_bit_exact_for_16_heuristics),
        cmocka_unit_test(test_a_resumed_learner_continues_exactly_as_the_original),
        cmocka_unit_test(test_save_refuses_bad_arguments_a_short_buffer_and_unloadable_values),
        cmocka_unit_test(test_load_refuses_bad_arguments),
        cmocka_unit_test(test_load_refuses_truncated_blobs),
        cmocka_unit_test(test_load_refuses_a_bad_magic_and_other_versions),
        cmocka_unit_test(test_load_refuses_bad_text_lengths_header_lengths_and_reserved_bytes),
        cmocka_unit_test(test_load_refuses_another_state_encoding),
        cmocka_unit_test(test_load_refuses_another_value_type),
        cmocka_unit_test(test_load_refuses_another_heuristic_count),
        cmocka_unit_test(test_load_refuses_trailing_bytes),
        cmocka_unit_test(test_load_refuses_a_bad_crc),
        cmocka_unit_test(test_load_refuses_another_heuristic_set),
        cmocka_unit_test(test_load_refuses_non_finite_values),
        cmocka_unit_test(test_load_refuses_other_learner_parameters),
        cmocka_unit_test(test_load_refuses_an_epsilon_out_of_range),
        cmocka_unit_test(test_a_single_flipped_bit_anywhere_is_refused),
        cmocka_unit_test(test_every_status_has_its_own_text),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
