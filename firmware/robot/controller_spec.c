/* The controller-spec grammar (controller_spec.h): parsing a spec into the
 * robot's configuration and writing a configuration back as its spec.
 *
 * The error texts are the simulator's (its CLI, the campaign tools and their
 * tests quote them). γ is read by a decimal reader of our own, not strtof:
 * newlib's strtof allocates, and the board image has no heap (DESIGN.md
 * invariant 5). It rounds correctly, as glibc's strtof does, so a spec gives
 * the same γ bit for bit on the host and on the board. */
#include "robot/controller_spec.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

_Static_assert(2u + 18u + 18u + 20u + 16u + 10u + 6u + 7u >= 4u + 3u + 7u + 19u + 8u + 12u + 16u + 14u + 6u,
               "q's longest options are longer than mab's");

/* ---- Bounded text ------------------------------------------------------- */

/* Text written into a caller's buffer, truncated to fit and always
 * NUL-terminated (when cap > 0); `overflow` says something was cut. */
typedef struct spec_text {
    char *buf;
    size_t cap;
    size_t len;
    bool overflow;
} spec_text_t;

static void text_init(spec_text_t *t, char *buf, size_t cap)
{
    t->buf = buf;
    t->cap = buf != NULL ? cap : 0u;
    t->len = 0u;
    t->overflow = false;
    if (t->cap > 0u) {
        t->buf[0] = '\0';
    }
}

static void text_mem(spec_text_t *t, const char *s, size_t n)
{
    for (size_t i = 0; i < n; ++i) {
        if (t->len + 1u < t->cap) {
            t->buf[t->len++] = s[i];
        } else {
            t->overflow = true;
        }
    }
    if (t->cap > 0u) {
        t->buf[t->len] = '\0';
    }
}

static void text_str(spec_text_t *t, const char *s) { text_mem(t, s, strlen(s)); }

/* ---- Words of the grammar ----------------------------------------------- */

static const char *const select_words[HH_SELECT_COUNT] = {
    [HH_SELECT_SR] = "sr",
    [HH_SELECT_GR] = "gr",
    [HH_SELECT_RW] = "rw",
};

static const char *const decide_words[HH_DECIDE_COUNT] = {
    [HH_DECIDE_VOTE] = "vote",
    [HH_DECIDE_MAXSUM] = "maxsum",
    [HH_DECIDE_MAXMIN] = "maxmin",
};

/* The reward option every controller takes (controller_spec.h). */
#define SPEC_REWARD "reward="
static const char *const reward_words[REWARD_MOTION_COUNT] = {
    [REWARD_MOTION_GPS_STEP] = "gps",
    [REWARD_MOTION_ODOMETRY] = "odometry",
    [REWARD_MOTION_ODOMETRY_GPS] = "odometry_gps",
};

#define SPEC_UCB_ALL "ucb=all"
#define SPEC_UCB_RAN "ucb=ran"
#define SPEC_READINGS "readings="
#define SPEC_GAMMA "gamma="
#define SPEC_H0 "h0="               /* every heuristic's initial score, [0, SPEC_GAMMA_MAX] */
#define SPEC_ROUNDS "rounds="
#define SPEC_SHARE "share"          /* mab: team reward averaging (§5.5.3, controller/mab.h) */
#define SPEC_ROUNDS_MAX 65535u /* hh_decision_config_t.max_rounds is a uint16_t */
#define SPEC_GAMMA_MAX 10.0f        /* γ's range is [0, SPEC_GAMMA_MAX] */
#define SPEC_Q0_MAX 1000.0f         /* q0's range: Q ≤ r_max / (1 − γ) = 50 / 0.3 ≈ 167 at Table 5.2's γ */
#define SPEC_DECIMALS_MAX 9u        /* digits after a decimal point */
#define SPEC_MANTISSA_MAX 100000000000ull /* 10^11: above it, any decimal exceeds SPEC_GAMMA_MAX */

static const char *const readings_words[CTRL_MAB_READINGS_COUNT] = {
    [CTRL_MAB_READINGS_V1] = "v1",
    [CTRL_MAB_READINGS_V2] = "v2",
    [CTRL_MAB_READINGS_V3] = "v3",
};

/* The message of a SET that is none of the set forms, shared by random and mab. */
#define SPEC_SET_FORMS "9, 8, 5 or a comma list of names"

/* Does the n bytes at p spell `word` exactly? */
static bool token_is(const char *p, size_t n, const char *word)
{
    return strlen(word) == n && memcmp(p, word, n) == 0;
}

static bool starts_with(const char *s, const char *prefix)
{
    return strncmp(s, prefix, strlen(prefix)) == 0;
}

/* Index of the n bytes at p in words[0..count-1], or -1. */
static int word_index(const char *const *words, int count, const char *p, size_t n)
{
    for (int i = 0; i < count; ++i) {
        if (token_is(p, n, words[i])) {
            return i;
        }
    }
    return -1;
}

/* ---- Names a user can discover ----------------------------------------- */

/* Edit distance (Levenshtein) between the n bytes at a and the name b, both
 * read to at most CONTROLLER_SPEC_NAME_MAX - 1 bytes: one bounded row on the
 * stack, no heap. */
static size_t edit_distance(const char *a, size_t na, const char *b)
{
    size_t nb = strlen(b);
    if (na >= CONTROLLER_SPEC_NAME_MAX) {
        na = CONTROLLER_SPEC_NAME_MAX - 1u;
    }
    if (nb >= CONTROLLER_SPEC_NAME_MAX) {
        nb = CONTROLLER_SPEC_NAME_MAX - 1u;
    }
    size_t row[CONTROLLER_SPEC_NAME_MAX];
    for (size_t j = 0; j <= nb; ++j) {
        row[j] = j;
    }
    for (size_t i = 1; i <= na; ++i) {
        size_t diag = row[0]; /* row[i-1][j-1] */
        row[0] = i;
        for (size_t j = 1; j <= nb; ++j) {
            const size_t up = row[j];
            const size_t sub = diag + (a[i - 1u] == b[j - 1u] ? 0u : 1u);
            const size_t del = up + 1u, ins = row[j - 1u] + 1u;
            size_t best = sub < del ? sub : del;
            best = best < ins ? best : ins;
            row[j] = best;
            diag = up;
        }
    }
    return row[nb];
}

/* Bytes the n bytes at p share with the start of name. */
static size_t common_prefix(const char *p, size_t n, const char *name)
{
    size_t k = 0u;
    while (k < n && name[k] != '\0' && name[k] == p[k]) {
        ++k;
    }
    return k;
}

/* A name is close to a word when it is within a third of the word's length
 * in edits (at least one), or starts with most of the word (two thirds, at
 * least SPEC_HINT_PREFIX_MIN bytes): "circlng" → "circling", "raster" →
 * "raster_h", "explore" → "exploring"; "teleporting" and "foo" are close to
 * nothing. */
#define SPEC_HINT_PREFIX_MIN 4u

/* The implemented heuristic nearest to the n bytes at p (fewest edits,
 * ties the first in id order), or NULL when none is close. */
static const char *closest_heuristic(const char *p, size_t n)
{
    const size_t limit = n / 3u > 1u ? n / 3u : 1u;
    const size_t prefix = 2u * n / 3u > SPEC_HINT_PREFIX_MIN ? 2u * n / 3u : SPEC_HINT_PREFIX_MIN;
    const char *best = NULL;
    size_t best_d = (size_t)-1;
    for (int i = 0; i < (int)BHV_COUNT; ++i) {
        const char *name = bhv_name((bhv_id_t)i);
        if (name == NULL || !bhv_heuristic((bhv_id_t)i)) {
            continue;
        }
        const size_t d = edit_distance(p, n, name);
        const bool close = d <= limit || common_prefix(p, n, name) >= prefix;
        if (close && d < best_d) {
            best_d = d;
            best = name;
        }
    }
    return best;
}

/* "no heuristic named 'X' (did you mean 'Y'?); heuristic names: A, B, ..."
 * for the n bytes at p (quoted cut to CONTROLLER_SPEC_NAME_MAX - 1). */
static void text_unknown_heuristic(spec_text_t *why, const char *p, size_t n)
{
    text_str(why, "no heuristic named '");
    text_mem(why, p, n < CONTROLLER_SPEC_NAME_MAX ? n : CONTROLLER_SPEC_NAME_MAX - 1u);
    text_str(why, "'");
    const char *close = closest_heuristic(p, n);
    if (close != NULL) {
        text_str(why, " (did you mean '");
        text_str(why, close);
        text_str(why, "'?)");
    }
    text_str(why, "; heuristic names:");
    bool first = true;
    for (int i = 0; i < (int)BHV_COUNT; ++i) {
        const char *name = bhv_name((bhv_id_t)i);
        if (name != NULL && bhv_heuristic((bhv_id_t)i)) {
            text_str(why, first ? " " : ", ");
            text_str(why, name);
            first = false;
        }
    }
}

/* "'action' is no heuristic: ..." for a primitive named as a heuristic. */
static void text_primitive(spec_text_t *why, bhv_id_t id)
{
    text_str(why, "'");
    text_str(why, bhv_name(id));
    text_str(why, "' is no heuristic: it runs the action a q:actions controller chooses (use q:actions)");
}

/* ": 'action' is no heuristic: ..." when the n bytes at p name a
 * primitive; returns whether they did. */
static bool text_if_primitive(spec_text_t *why, const char *p, size_t n)
{
    char name[CONTROLLER_SPEC_NAME_MAX];
    if (n == 0u || n >= sizeof name) {
        return false;
    }
    memcpy(name, p, n);
    name[n] = '\0';
    const bhv_id_t id = bhv_from_name(name);
    if (!bhv_implemented(id) || bhv_heuristic(id)) {
        return false;
    }
    text_str(why, ": ");
    text_primitive(why, id);
    return true;
}

static void text_uint(spec_text_t *t, unsigned v)
{
    char digits[12];
    size_t n = 0u;
    do {
        digits[n++] = (char)('0' + (char)(v % 10u));
        v /= 10u;
    } while (v != 0u && n < sizeof digits);
    while (n > 0u) {
        text_mem(t, &digits[--n], 1u);
    }
}

/* Does the n bytes at p read as a comma list of names (a letter, '_' or a
 * comma in it), rather than a table number such as "7"? */
static bool looks_like_name_list(const char *p, size_t n)
{
    for (size_t i = 0; i < n; ++i) {
        const char c = p[i];
        if (c == ',' || c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) {
            return true;
        }
    }
    return false;
}

/* Why the comma list at p (n bytes) is not a set, as bhv_set_parse reads
 * it: ": " and the first problem, naming the item. Writes nothing when it
 * finds none. */
static void text_set_problem(spec_text_t *why, const char *p, size_t n)
{
    bhv_id_t seen[BHV_SET_MAX];
    unsigned count = 0u;
    size_t at = 0u;
    for (;;) {
        size_t len = 0u;
        while (at + len < n && p[at + len] != ',') {
            ++len;
        }
        const char *item = p + at;
        if (len == 0u) {
            text_str(why, ": an empty name (a comma too many?)");
            return;
        }
        if (count >= BHV_SET_MAX) {
            text_str(why, ": more than ");
            text_uint(why, BHV_SET_MAX);
            text_str(why, " names");
            return;
        }
        bhv_id_t id = BHV_COUNT;
        if (len < CONTROLLER_SPEC_NAME_MAX) {
            char name[CONTROLLER_SPEC_NAME_MAX];
            memcpy(name, item, len);
            name[len] = '\0';
            id = bhv_from_name(name);
        }
        if (id == BHV_COUNT) {
            text_str(why, ": ");
            text_unknown_heuristic(why, item, len);
            return;
        }
        if (bhv_implemented(id) && !bhv_heuristic(id)) {
            text_str(why, ": ");
            text_primitive(why, id);
            return;
        }
        for (unsigned k = 0u; k < count; ++k) {
            if (seen[k] == id) {
                text_str(why, ": '");
                text_mem(why, item, len);
                text_str(why, "' is named twice");
                return;
            }
        }
        seen[count++] = id;
        at += len;
        if (at >= n) {
            return;
        }
        ++at; /* the comma */
    }
}

/* ---- Decimals ----------------------------------------------------------- */

static uint64_t pow10_u64(unsigned e)
{
    uint64_t p = 1u;
    for (unsigned i = 0; i < e; ++i) {
        p *= 10u;
    }
    return p;
}

/* m / 10^e as the nearest float (ties to even), for m < 2^41 and e <= 9:
 * a 26-bit quotient of m·2^k by 10^e, then IEEE rounding by hand. */
static float decimal_to_float(uint64_t m, unsigned e)
{
    if (m == 0u) {
        return 0.0f;
    }
    uint64_t num = m;
    uint64_t den = pow10_u64(e);
    int exp2 = 0;
    while (num < (den << 25)) { /* num < 2^56: den < 2^30 */
        num <<= 1;
        exp2--;
    }
    while (num >= (den << 26)) {
        den <<= 1;
        exp2++;
    }
    const uint64_t q = num / den; /* in [2^25, 2^26) */
    const bool inexact = num % den != 0u;
    uint64_t mant = q >> 2;       /* 24 bits */
    const bool round_bit = (q & 2u) != 0u;
    const bool sticky = (q & 1u) != 0u || inexact;
    if (round_bit && (sticky || (mant & 1u) != 0u)) {
        mant++;
    }
    return ldexpf((float)mant, exp2 + 2);
}

/* A decimal "D", "D.D", ".D" or "D." with at most SPEC_DECIMALS_MAX digits
 * after the point, in the n bytes at p. */
static bool parse_decimal(const char *p, size_t n, float *out)
{
    uint64_t m = 0u;
    unsigned decimals = 0u;
    bool point = false, digit = false;
    for (size_t i = 0; i < n; ++i) {
        const char c = p[i];
        if (c == '.' && !point) {
            point = true;
            continue;
        }
        if (c < '0' || c > '9' || m > SPEC_MANTISSA_MAX) {
            return false;
        }
        if (point && ++decimals > SPEC_DECIMALS_MAX) {
            return false;
        }
        m = m * 10u + (uint64_t)(c - '0');
        digit = true;
    }
    if (!digit) {
        return false;
    }
    *out = decimal_to_float(m, decimals);
    return true;
}

/* The shortest decimal, at most SPEC_DECIMALS_MAX digits after the point,
 * that parse_decimal reads back as g, for g in [0, max] (max ≤ SPEC_Q0_MAX:
 * g·10^9 < 2^41 keeps decimal_to_float exact). */
static bool format_decimal_upto(spec_text_t *t, float g, float max)
{
    if (!(g >= 0.0f && g <= max)) {
        return false;
    }
    int ex = 0;
    const float fraction = frexpf(g, &ex);                    /* g = fraction · 2^ex */
    const uint64_t mant = (uint64_t)ldexpf(fraction, 24);     /* exact: 24 bits */
    const int e2 = ex - 24;                                   /* g = mant · 2^e2, e2 < 0 for g <= 10 */
    for (unsigned p = 0; p <= SPEC_DECIMALS_MAX; ++p) {
        const uint64_t scaled = mant * pow10_u64(p);          /* < 2^54 */
        uint64_t n = 0u;
        if (e2 >= 0) {
            n = scaled << (unsigned)e2;
        } else if (-e2 < 64) {
            const unsigned s = (unsigned)(-e2);
            const uint64_t rem = scaled & ((1ull << s) - 1u);
            const uint64_t half = 1ull << (s - 1u);
            n = scaled >> s;
            if (rem > half || (rem == half && (n & 1u) != 0u)) {
                n++;
            }
        }
        if (decimal_to_float(n, p) != g) {
            continue;
        }
        char digits[24];
        unsigned len = 0u;
        do {
            digits[len++] = (char)('0' + (int)(n % 10u));
            n /= 10u;
        } while (n != 0u || len <= p); /* at least one digit before the point */
        while (len > 0u) {
            if (len == p) {
                text_str(t, ".");
            }
            len--;
            text_mem(t, &digits[len], 1u);
        }
        return true;
    }
    return false;
}

static bool format_decimal(spec_text_t *t, float g) { return format_decimal_upto(t, g, SPEC_GAMMA_MAX); }

/* ---- Sets --------------------------------------------------------------- */

static bool set_equal(const bhv_set_t *a, const bhv_set_t *b)
{
    if (a->count != b->count) {
        return false;
    }
    for (uint8_t i = 0; i < a->count; ++i) {
        if (a->ids[i] != b->ids[i]) {
            return false;
        }
    }
    return true;
}

static bool set_implemented(const bhv_set_t *set, const char *who, spec_text_t *why)
{
    for (uint8_t i = 0; i < set->count; ++i) {
        if (!bhv_heuristic(set->ids[i])) {
            const char *name = bhv_name(set->ids[i]);
            text_str(why, who);
            text_str(why, ": heuristic '");
            text_str(why, name != NULL ? name : "?");
            text_str(why, "' of the set is not implemented yet");
            return false;
        }
    }
    return true;
}

static bool format_set(spec_text_t *t, const bhv_set_t *set)
{
    const bhv_set_t t71 = bhv_set_table_7_1(), t72 = bhv_set_table_7_2(), r5 = bhv_set_repository_5();
    if (set_equal(set, &t71)) {
        text_str(t, "9");
        return true;
    }
    if (set_equal(set, &t72)) {
        text_str(t, "8");
        return true;
    }
    if (set_equal(set, &r5)) {
        text_str(t, "5");
        return true;
    }
    if (set->count == 0u || set->count > BHV_SET_MAX) {
        return false;
    }
    for (uint8_t i = 0; i < set->count; ++i) {
        const char *name = bhv_name(set->ids[i]);
        if (name == NULL || !bhv_heuristic(set->ids[i])) {
            return false; /* a set with the action primitive has no spec */
        }
        if (i > 0u) {
            text_str(t, ",");
        }
        text_str(t, name);
    }
    return true;
}

/* ---- Parsing ------------------------------------------------------------ */

/* The controller fields of robot_config_t, filled before any is committed. */
typedef struct spec_fields {
    robot_controller_t controller;
    bhv_id_t heuristic;
    bhv_set_t set;
    ctrl_mab_config_t mab;
    int readings; /* a ctrl_mab_readings_t, or -1: not given */
    int ucb_all;  /* 1 ucb=all, 0 ucb=ran, -1 not given: applied over readings */
    uint32_t rounds; /* rounds=N: voting's cap, 1..SPEC_ROUNDS_MAX; 0 not given */
    float h0;        /* h0=X: every initial score X, no jitter; < 0 not given */
    ctrl_q_config_t q;
} spec_fields_t;

static bool parse_fixed(const char *name, spec_fields_t *f, spec_text_t *why)
{
    f->controller = ROBOT_CTRL_FIXED;
    f->heuristic = bhv_from_name(name);
    if (f->heuristic == BHV_COUNT) {
        text_unknown_heuristic(why, name, strlen(name));
        return false;
    }
    if (!bhv_implemented(f->heuristic)) {
        text_str(why, "heuristic '");
        text_str(why, name);
        text_str(why, "' is not implemented yet");
        return false;
    }
    if (!bhv_heuristic(f->heuristic)) {
        text_str(why, "fixed: ");
        text_primitive(why, f->heuristic);
        return false;
    }
    return true;
}

static bool parse_random(const char *set, spec_fields_t *f, spec_text_t *why)
{
    f->controller = ROBOT_CTRL_RANDOM;
    if (!bhv_set_parse(set, &f->set)) {
        text_str(why, "'");
        text_str(why, set);
        text_str(why, "' is not a heuristic set (" SPEC_SET_FORMS ")");
        if (looks_like_name_list(set, strlen(set))) {
            text_set_problem(why, set, strlen(set));
        }
        return false;
    }
    return set_implemented(&f->set, "random", why);
}

/* Each kind of mab option at most once: false, with the message, for a
 * second one. */
static bool once(bool *have, const char *kind, const char *opt, size_t n, spec_text_t *why)
{
    if (*have) {
        text_str(why, "mab: two ");
        text_str(why, kind);
        text_str(why, "s given ('");
        text_mem(why, opt, n);
        text_str(why, "')");
        return false;
    }
    *have = true;
    return true;
}

/* One mab option, the n bytes at opt. */
static bool parse_mab_option(const char *opt, size_t n, spec_fields_t *f, bool have[8], spec_text_t *why)
{
    enum { HAVE_SELECT, HAVE_DECIDE, HAVE_SET, HAVE_GAMMA, HAVE_UCB, HAVE_READINGS, HAVE_H0, HAVE_SHARE };
    const size_t h0_len = strlen(SPEC_H0);
    const size_t readings_len = strlen(SPEC_READINGS);
    const int select = word_index(select_words, HH_SELECT_COUNT, opt, n);
    const int decide = word_index(decide_words, HH_DECIDE_COUNT, opt, n);
    const size_t gamma_len = strlen(SPEC_GAMMA);
    if (select >= 0) {
        if (!once(&have[HAVE_SELECT], "selection method", opt, n, why)) {
            return false;
        }
        f->mab.decision.select = (hh_select_t)select;
    } else if (decide >= 0) {
        if (!once(&have[HAVE_DECIDE], "decision method", opt, n, why)) {
            return false;
        }
        f->mab.decision.decide = (hh_decide_t)decide;
    } else if (token_is(opt, n, SPEC_SHARE)) {
        if (!once(&have[HAVE_SHARE], "share option", opt, n, why)) {
            return false;
        }
        f->mab.teaming = true;
    } else if (token_is(opt, n, SPEC_UCB_ALL) || token_is(opt, n, SPEC_UCB_RAN)) {
        if (!once(&have[HAVE_UCB], "ucb reading", opt, n, why)) {
            return false;
        }
        f->ucb_all = token_is(opt, n, SPEC_UCB_ALL) ? 1 : 0;
    } else if (n >= readings_len && memcmp(opt, SPEC_READINGS, readings_len) == 0) {
        if (!once(&have[HAVE_READINGS], "readings bundle", opt, n, why)) {
            return false;
        }
        f->readings = word_index(readings_words, CTRL_MAB_READINGS_COUNT, opt + readings_len, n - readings_len);
        if (f->readings < 0) {
            text_str(why, "mab: '");
            text_mem(why, opt, n);
            text_str(why, "': readings must be v1, v2 or v3");
            return false;
        }
    } else if (n >= strlen(SPEC_ROUNDS) && memcmp(opt, SPEC_ROUNDS, strlen(SPEC_ROUNDS)) == 0) {
        bool had = f->rounds != 0u;
        if (!once(&had, "rounds cap", opt, n, why)) {
            return false;
        }
        /* Digits only, no sign or spaces; the value bounds the digits read. */
        uint32_t r = 0u;
        size_t i = strlen(SPEC_ROUNDS);
        bool ok = i < n;
        for (; ok && i < n; ++i) {
            ok = opt[i] >= '0' && opt[i] <= '9';
            r = ok ? r * 10u + (uint32_t)(opt[i] - '0') : r;
            ok = ok && r <= SPEC_ROUNDS_MAX;
        }
        if (!ok || r < 1u) {
            text_str(why, "mab: '");
            text_mem(why, opt, n);
            text_str(why, "': rounds (voting's cap on rejected rounds before the candidate is forced) "
                          "must be a whole number in [1, 65535]");
            return false;
        }
        f->rounds = r;
    } else if (n >= h0_len && memcmp(opt, SPEC_H0, h0_len) == 0) {
        if (!once(&have[HAVE_H0], "initial score", opt, n, why)) {
            return false;
        }
        float h = 0.0f;
        if (!parse_decimal(opt + h0_len, n - h0_len, &h) || !(h >= 0.0f && h <= SPEC_GAMMA_MAX)) {
            text_str(why, "mab: '");
            text_mem(why, opt, n);
            text_str(why, "': h0 (every heuristic's initial score, in the reward's unit) must be a number in "
                          "[0, 10]");
            return false;
        }
        f->h0 = h;
    } else if (n >= gamma_len && memcmp(opt, SPEC_GAMMA, gamma_len) == 0) {
        if (!once(&have[HAVE_GAMMA], "gamma", opt, n, why)) {
            return false;
        }
        float g = 0.0f;
        if (!parse_decimal(opt + gamma_len, n - gamma_len, &g) || !(g >= 0.0f && g <= SPEC_GAMMA_MAX)) {
            text_str(why, "mab: '");
            text_mem(why, opt, n);
            text_str(why, "': gamma must be a number in [0, 10]");
            return false;
        }
        f->mab.bandit.gamma = g;
    } else {
        if (!once(&have[HAVE_SET], "heuristic set", opt, n, why)) {
            return false;
        }
        /* The longest set text (BHV_SET_MAX names and commas) fits here. */
        char set[BHV_SET_MAX * CONTROLLER_SPEC_NAME_MAX];
        bool ok = n > 0u && n < sizeof set;
        if (ok) {
            memcpy(set, opt, n);
            set[n] = '\0';
            ok = bhv_set_parse(set, &f->set);
        }
        if (!ok && memchr(opt, ',', n) != NULL) { /* a comma list: a set, say what is wrong in it */
            text_str(why, "mab: '");
            text_mem(why, opt, n);
            text_str(why, "' is not a heuristic set (" SPEC_SET_FORMS ")");
            text_set_problem(why, opt, n);
            return false;
        }
        if (!ok) {
            text_str(why, "mab: '");
            text_mem(why, opt, n);
            text_str(why, "' is not a selection (sr, gr, rw), a decision (vote, maxsum, maxmin), a "
                          "heuristic set (" SPEC_SET_FORMS "), gamma=G, h0=X, rounds=N, ucb=ran|all, readings=v1|v2|v3 or share");
            const char *close = closest_heuristic(opt, n);
            if (text_if_primitive(why, opt, n)) {
                close = NULL; /* a one-name set of the action primitive */
            }
            if (close != NULL) { /* a one-name set mistyped */
                text_str(why, " (did you mean the heuristic '");
                text_str(why, close);
                text_str(why, "'?)");
            }
            return false;
        }
    }
    return true;
}

/* `options` is "" or ":OPT[:OPT...]". */
static bool parse_mab(const char *options, spec_fields_t *f, spec_text_t *why)
{
    f->controller = ROBOT_CTRL_MAB;
    f->set = bhv_set_table_7_1();
    f->mab.decision.select = HH_SELECT_RW;
    f->mab.decision.decide = HH_DECIDE_VOTE;
    bool have[8] = { false, false, false, false, false, false, false, false };
    const char *at = options;
    while (*at != '\0') { /* at a ':' */
        const char *opt = at + 1;
        const char *colon = strchr(opt, ':');
        const size_t n = colon != NULL ? (size_t)(colon - opt) : strlen(opt);
        at = opt + n;
        if (!parse_mab_option(opt, n, f, have, why)) {
            return false;
        }
    }
    if (f->readings >= 0) { /* the bundle first, then an explicit ucb= over it */
        ctrl_mab_apply_readings(&f->mab, (ctrl_mab_readings_t)f->readings);
    }
    if (f->ucb_all >= 0) {
        f->mab.bandit.ucb_every_arm = f->ucb_all == 1;
    }
    if (f->h0 >= 0.0f) { /* over the bundle's initial scores, v2's random ones too */
        f->mab.bandit.initial_score = f->h0;
        f->mab.bandit.initial_jitter = 0.0f;
    }
    if (f->rounds != 0u) { /* only voting has rounds (§4.2.4); score exchange has one window */
        if (f->mab.decision.decide != HH_DECIDE_VOTE) {
            text_str(why, "mab: rounds=N caps voting's rounds; maxsum and maxmin decide in one window");
            return false;
        }
        f->mab.decision.max_rounds = (uint16_t)f->rounds;
    }
    if (f->set.count > HH_BANDIT_ARMS_MAX) {
        text_str(why, "mab: a set of more than 16 heuristics");
        return false;
    }
    return set_implemented(&f->set, "mab", why);
}

/* ---- q ------------------------------------------------------------------ */

#define SPEC_Q_ACTIONS "actions"   /* q:actions: the learner over actions (Alg. 10) */
#define SPEC_Q_ADVISE "advise"
#define SPEC_Q_ALONE "alone"
#define SPEC_Q_ALPHA "alpha="
#define SPEC_Q_GAMMA "gamma="
#define SPEC_Q_EPSILON "epsilon="
#define SPEC_Q_Q0 "q0="
#define SPEC_Q_DECAY_SUB "decay=sub"
#define SPEC_Q_DECAY_MUL "decay=mul"
#define SPEC_Q_HOLD "hold="
#define SPEC_Q_HOLD_MAX_S 1000.0f  /* longer than any line's assembly and crossing; within format_decimal_upto's range */

/* "q: 'OPT': WHAT must be a number in [LO, HI]" style messages. */
static void text_q_bad(spec_text_t *why, const char *opt, size_t n, const char *what)
{
    text_str(why, "q: '");
    text_mem(why, opt, n);
    text_str(why, "': ");
    text_str(why, what);
}

/* A decimal option "NAME=X" (NAME= is `prefix`) into *out when it lies in
 * [lo, hi] (open at hi when hi_open); false with the message otherwise. */
static bool q_decimal(const char *opt, size_t n, const char *prefix, float lo, float hi, bool hi_open,
                      const char *what, float *out, spec_text_t *why)
{
    const size_t k = strlen(prefix);
    float v = 0.0f;
    if (!parse_decimal(opt + k, n - k, &v) || !(v >= lo && (hi_open ? v < hi : v <= hi))) {
        text_q_bad(why, opt, n, what);
        return false;
    }
    *out = v;
    return true;
}

static bool has_prefix(const char *opt, size_t n, const char *prefix)
{
    const size_t k = strlen(prefix);
    return n >= k && memcmp(opt, prefix, k) == 0;
}

/* The kinds of q option, each given at most once. */
enum {
    Q_HAVE_ACTIONS,
    Q_HAVE_ADVISE,
    Q_HAVE_ALONE,
    Q_HAVE_ALPHA,
    Q_HAVE_GAMMA,
    Q_HAVE_EPSILON,
    Q_HAVE_Q0,
    Q_HAVE_DECAY,
    Q_HAVE_HOLD,
    Q_HAVE_SET,
    Q_HAVE_COUNT
};

/* One q option, the n bytes at opt; have[] as parse_mab_option's. */
static bool parse_q_option(const char *opt, size_t n, spec_fields_t *f, bool have[Q_HAVE_COUNT], spec_text_t *why)
{
    hh_qtable_config_t *t = &f->q.table;
    int kind = Q_HAVE_SET;
    if (token_is(opt, n, SPEC_Q_ACTIONS)) {
        kind = Q_HAVE_ACTIONS;
    } else if (token_is(opt, n, SPEC_Q_ADVISE)) {
        kind = Q_HAVE_ADVISE;
    } else if (token_is(opt, n, SPEC_Q_ALONE)) {
        kind = Q_HAVE_ALONE;
    } else if (has_prefix(opt, n, SPEC_Q_ALPHA)) {
        kind = Q_HAVE_ALPHA;
    } else if (has_prefix(opt, n, SPEC_Q_GAMMA)) {
        kind = Q_HAVE_GAMMA;
    } else if (has_prefix(opt, n, SPEC_Q_EPSILON)) {
        kind = Q_HAVE_EPSILON;
    } else if (has_prefix(opt, n, SPEC_Q_Q0)) {
        kind = Q_HAVE_Q0;
    } else if (token_is(opt, n, SPEC_Q_DECAY_SUB) || token_is(opt, n, SPEC_Q_DECAY_MUL)) {
        kind = Q_HAVE_DECAY;
    } else if (has_prefix(opt, n, SPEC_Q_HOLD)) {
        kind = Q_HAVE_HOLD;
    }
    if (have[kind]) {
        text_str(why, "q: '");
        text_mem(why, opt, n);
        text_str(why, "' is given twice (or a second heuristic set)");
        return false;
    }
    have[kind] = true;
    switch (kind) {
    case Q_HAVE_ACTIONS:
        return true; /* parse_q reads it with the rest */
    case Q_HAVE_ADVISE:
        f->q.advising = true;
        return true;
    case Q_HAVE_ALONE:
        f->q.teaming = false;
        return true;
    case Q_HAVE_ALPHA:
        if (!q_decimal(opt, n, SPEC_Q_ALPHA, 0.0f, 1.0f, false, "alpha (the learning rate) must be a number in (0, 1]",
                       &t->alpha, why)) {
            return false;
        }
        if (t->alpha <= 0.0f) {
            text_q_bad(why, opt, n, "alpha (the learning rate) must be a number in (0, 1]");
            return false;
        }
        return true;
    case Q_HAVE_GAMMA:
        return q_decimal(opt, n, SPEC_Q_GAMMA, 0.0f, 1.0f, true, "gamma (the discount factor) must be a number in [0, 1)",
                         &t->gamma, why);
    case Q_HAVE_EPSILON:
        if (!q_decimal(opt, n, SPEC_Q_EPSILON, 0.0f, 1.0f, false,
                       "epsilon (the initial exploration factor) must be a number in [0, 1]", &t->epsilon0, why)) {
            return false;
        }
        t->epsilon_min = t->epsilon_min > t->epsilon0 ? t->epsilon0 : t->epsilon_min;
        return true;
    case Q_HAVE_Q0:
        return q_decimal(opt, n, SPEC_Q_Q0, 0.0f, SPEC_Q0_MAX, false,
                         "q0 (every Q's initial value, in the reward's unit) must be a number in [0, 1000]",
                         &t->q_initial, why);
    case Q_HAVE_DECAY:
        t->decay = token_is(opt, n, SPEC_Q_DECAY_SUB) ? HH_QTABLE_DECAY_SUBTRACTIVE : HH_QTABLE_DECAY_MULTIPLICATIVE;
        return true;
    case Q_HAVE_HOLD: {
        float s = 0.0f;
        if (!q_decimal(opt, n, SPEC_Q_HOLD, 0.0f, SPEC_Q_HOLD_MAX_S, false,
                       "hold (the longest hold of an engaged heuristic, in seconds; 0: none) must be a whole "
                       "number in [0, 1000]",
                       &s, why)) {
            return false;
        }
        if (s != (float)(uint32_t)s) {
            text_q_bad(why, opt, n,
                       "hold (the longest hold of an engaged heuristic, in seconds; 0: none) must be a whole "
                       "number in [0, 1000]");
            return false;
        }
        f->q.hold_max_ms = (uint32_t)s * 1000u;
        return true;
    }
    default:
        break;
    }
    char set[BHV_SET_MAX * CONTROLLER_SPEC_NAME_MAX];
    bool ok = n > 0u && n < sizeof set;
    if (ok) {
        memcpy(set, opt, n);
        set[n] = '\0';
        ok = bhv_set_parse(set, &f->set);
    }
    if (!ok) {
        text_str(why, "q: '");
        text_mem(why, opt, n);
        text_str(why, "' is not actions, advise, alone, alpha=A, gamma=G, epsilon=E, q0=X, decay=mul|sub, hold=S or a "
                      "heuristic set (" SPEC_SET_FORMS ")");
        if (memchr(opt, ',', n) != NULL) {
            text_set_problem(why, opt, n);
        } else if (!text_if_primitive(why, opt, n)) {
            const char *close = closest_heuristic(opt, n);
            if (close != NULL) {
                text_str(why, " (did you mean the heuristic '");
                text_str(why, close);
                text_str(why, "'?)");
            }
        }
        return false;
    }
    return true;
}

/* q:actions's options: the learner's (alpha, gamma, epsilon, q0, decay);
 * no set, teams or advice (controller/q_actions.h). The set stays the
 * caller's: the controller does not read it. */
static bool finish_q_actions(const bool have[Q_HAVE_COUNT], const bhv_set_t *callers_set, spec_fields_t *f,
                             spec_text_t *why)
{
    if (have[Q_HAVE_SET]) {
        text_str(why, "q:actions: a heuristic set is given, but the learner over actions chooses among the "
                      "action bins of Eq. 5.2 (firmware/behaviours/action.h), not heuristics");
        return false;
    }
    if (have[Q_HAVE_ADVISE]) {
        text_str(why, "q:actions: advise is importance advising over heuristics (§5.3); the learner over actions "
                      "(Alg. 10) has none");
        return false;
    }
    if (have[Q_HAVE_HOLD]) {
        text_str(why, "q:actions: hold keeps an engaged heuristic (a bridging line); the learner over actions "
                      "runs no heuristic to hold");
        return false;
    }
    if (have[Q_HAVE_ALONE]) {
        text_str(why, "q:actions: alone is implied: the learner over actions has no teams (teams form over "
                      "cooperative heuristics, §5.2)");
        return false;
    }
    f->controller = ROBOT_CTRL_Q_ACTIONS;
    f->set = *callers_set;
    f->q.teaming = false;
    f->q.advising = false;
    return true;
}

/* `options` is "" or ":OPT[:OPT...]"; the defaults are Table 5.2's and
 * Table 7.2's eight heuristics, teaming on, advising off; with `actions`
 * among them, the learner over actions (finish_q_actions). */
/* Every ":OPT" of `options` through parse_q_option. */
static bool parse_q_options(const char *options, spec_fields_t *f, bool have[Q_HAVE_COUNT], spec_text_t *why)
{
    const char *at = options;
    while (*at != '\0') { /* at a ':' */
        const char *opt = at + 1;
        const char *colon = strchr(opt, ':');
        const size_t n = colon != NULL ? (size_t)(colon - opt) : strlen(opt);
        at = opt + n;
        if (!parse_q_option(opt, n, f, have, why)) {
            return false;
        }
    }
    return true;
}

static bool parse_q(const char *options, spec_fields_t *f, spec_text_t *why)
{
    const bhv_set_t callers_set = f->set;
    f->controller = ROBOT_CTRL_Q;
    f->set = bhv_set_table_7_2();
    f->q = ctrl_q_default_config();
    bool have[Q_HAVE_COUNT] = { false };
    if (!parse_q_options(options, f, have, why)) {
        return false;
    }
    if (have[Q_HAVE_ACTIONS]) {
        return finish_q_actions(have, &callers_set, f, why);
    }
    if (f->set.count > HH_QTABLE_HEURISTICS_MAX) {
        text_str(why, "q: a set of more than 16 heuristics");
        return false;
    }
    return set_implemented(&f->set, "q", why);
}

/* host[:SET] (default Table 7.2's eight, as q) or host:actions: the choice
 * comes from a host agent through the HAL (controller/host.h). */
static bool parse_host(const char *rest, spec_fields_t *f, spec_text_t *why)
{
    if (strcmp(rest, "") == 0) {
        rest = ":8";
    }
    if (strcmp(rest, ":" SPEC_Q_ACTIONS) == 0) {
        f->controller = ROBOT_CTRL_HOST_ACTIONS;
        return true;
    }
    f->controller = ROBOT_CTRL_HOST;
    const char *set = rest + 1;
    if (!bhv_set_parse(set, &f->set)) {
        text_str(why, "host: '");
        text_str(why, set);
        text_str(why, "' is not actions or a heuristic set (" SPEC_SET_FORMS ")");
        if (looks_like_name_list(set, strlen(set))) {
            text_set_problem(why, set, strlen(set));
        }
        return false;
    }
    return set_implemented(&f->set, "host", why);
}

/* ---- dqn ----------------------------------------------------------------- */

/* `options` as for q; the options that are the Q table's (its learning
 * rate, discount, initial value: the trainer has Table 6.1's own) and
 * advising (over a Q table, §5.3) are refused; with `actions`, dqn:actions
 * (the set, hold and alone refused as for q:actions). */
static bool parse_dqn(const char *options, spec_fields_t *f, spec_text_t *why)
{
    spec_text_t attempt = *why;
    if (!parse_q(options, f, &attempt)) {
        /* parse_q's messages name "q" or "q:actions": say which spec it was. */
        text_str(why, "dqn (its options are q's): ");
        spec_text_t again = *why;
        spec_fields_t discard = *f;
        (void)parse_q(options, &discard, &again);
        *why = again;
        return false;
    }
    bool have[Q_HAVE_COUNT] = { false };
    spec_fields_t probe = *f;
    spec_text_t none;
    text_init(&none, NULL, 0u);
    (void)parse_q_options(options, &probe, have, &none);
    static const struct {
        int kind;
        const char *msg;
    } refused[] = {
        { Q_HAVE_ADVISE, "dqn: advise is importance advising over a Q table (§5.3); the DQN controllers have none" },
        { Q_HAVE_ALPHA, "dqn: alpha is the Q table's learning rate; the trainer's is Adam's (Table 6.1, tools/train)" },
        { Q_HAVE_GAMMA, "dqn: gamma is the Q table's discount; the trainer's is Table 6.1's 0.99 (tools/train)" },
        { Q_HAVE_Q0, "dqn: q0 is the Q table's initial value; a DQN robot has no table" },
    };
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; ++i) {
        if (have[refused[i].kind]) {
            text_str(why, refused[i].msg);
            return false;
        }
    }
    f->controller = f->controller == ROBOT_CTRL_Q_ACTIONS ? ROBOT_CTRL_DQN_ACTIONS : ROBOT_CTRL_DQN;
    if (f->controller == ROBOT_CTRL_DQN && f->set.count > CTRL_DQN_OUTPUTS_MAX) {
        text_str(why, "dqn: a set of more than 16 heuristics");
        return false;
    }
    return true;
}

controller_spec_result_t controller_spec_parse(const char *spec, robot_config_t *cfg,
                                               char *why, size_t why_cap)
{
    spec_text_t msg;
    text_init(&msg, why, why_cap);
    if (spec == NULL) {
        text_str(&msg, "no controller given");
        return CONTROLLER_SPEC_INVALID;
    }
    /* A trailing ":reward=R" belongs to no controller kind: read it, and
     * parse the rest as the controller. */
    reward_motion_t motion = cfg->reward.motion;
    char head[CONTROLLER_SPEC_TEXT_MAX];
    const char *last_colon = strrchr(spec, ':');
    if (last_colon != NULL && starts_with(last_colon + 1, SPEC_REWARD)) {
        const char *word = last_colon + 1 + strlen(SPEC_REWARD);
        const int m = word_index(reward_words, REWARD_MOTION_COUNT, word, strlen(word));
        if (m < 0) {
            text_str(&msg, "'");
            text_str(&msg, last_colon + 1);
            text_str(&msg, "': the reward reading is one of gps, odometry, odometry_gps");
            return CONTROLLER_SPEC_INVALID;
        }
        const size_t n = (size_t)(last_colon - spec);
        if (n >= sizeof head) {
            text_str(&msg, "the controller spec is too long");
            return CONTROLLER_SPEC_INVALID;
        }
        memcpy(head, spec, n);
        head[n] = '\0';
        spec = head;
        motion = (reward_motion_t)m;
    }
    if (strcmp(spec, "none") == 0) {
        return CONTROLLER_SPEC_NONE;
    }
    spec_fields_t f = {
        .controller = cfg->controller,
        .heuristic = cfg->heuristic,
        .set = cfg->set,
        .mab = cfg->mab,
        .readings = -1,
        .ucb_all = -1,
        .h0 = -1.0f,
        .q = cfg->q,
    };
    bool ok = false;
    if (starts_with(spec, "fixed:")) {
        ok = parse_fixed(spec + strlen("fixed:"), &f, &msg);
    } else if (strcmp(spec, "random") == 0) {
        ok = parse_random("9", &f, &msg);
    } else if (starts_with(spec, "random:")) {
        ok = parse_random(spec + strlen("random:"), &f, &msg);
    } else if (strcmp(spec, "mab") == 0 || starts_with(spec, "mab:")) {
        ok = parse_mab(spec + strlen("mab"), &f, &msg);
    } else if (strcmp(spec, "q") == 0 || starts_with(spec, "q:")) {
        ok = parse_q(spec + strlen("q"), &f, &msg);
    } else if (strcmp(spec, "dqn") == 0 || starts_with(spec, "dqn:")) {
        ok = parse_dqn(spec + strlen("dqn"), &f, &msg);
    } else if (strcmp(spec, "host") == 0 || starts_with(spec, "host:")) {
        ok = parse_host(spec + strlen("host"), &f, &msg);
    } else {
        text_str(&msg, "'");
        text_str(&msg, spec);
        text_str(&msg, "' is not one of: fixed:NAME, random[:SET], mab[:OPTIONS], q[:OPTIONS], q:actions[:OPTIONS], "
                       "dqn[:OPTIONS], dqn:actions[:OPTIONS], host[:SET], host:actions, none");
    }
    if (!ok) {
        return CONTROLLER_SPEC_INVALID;
    }
    cfg->controller = f.controller;
    cfg->heuristic = f.heuristic;
    cfg->set = f.set;
    cfg->mab = f.mab;
    cfg->q = f.q;
    cfg->reward.motion = motion;
    return CONTROLLER_SPEC_OK;
}

/* ---- Formatting --------------------------------------------------------- */

/* "q:SET:alpha=A:gamma=G:epsilon=E", then ":q0=X", ":decay=sub", ":alone",
 * ":advise" when they are not the defaults; over actions "q:actions:alpha=
 * A:gamma=G:epsilon=E", then ":q0=X", ":decay=sub" (teaming is not read;
 * advising cannot run). Thresholds, windows and the ε schedule's period
 * and rate have no spec words: they must be the defaults. */
static bool format_q(spec_text_t *t, const robot_config_t *cfg, bool actions, bool dqn)
{
    const ctrl_q_config_t *q = &cfg->q;
    const ctrl_q_config_t d = ctrl_q_default_config();
    const hh_qtable_config_t *qt = &q->table;
    if (qt->epsilon_decay != d.table.epsilon_decay || qt->epsilon_period != d.table.epsilon_period ||
        qt->epsilon_min != (qt->epsilon0 < d.table.epsilon_min ? qt->epsilon0 : d.table.epsilon_min) ||
        (unsigned)qt->decay >= HH_QTABLE_DECAY_COUNT ||
        !(qt->q_initial >= 0.0f && qt->q_initial <= SPEC_Q0_MAX)) {
        return false;
    }
    if ((actions || dqn) && q->advising) {
        return false;
    }
    if (dqn && (qt->alpha != d.table.alpha || qt->gamma != d.table.gamma || qt->q_initial != d.table.q_initial)) {
        return false; /* a DQN spec has no words for the Q table's parameters */
    }
    text_str(t, dqn ? "dqn:" : "q:");
    bool ok = true;
    if (actions) {
        text_str(t, SPEC_Q_ACTIONS);
    } else {
        ok = format_set(t, &cfg->set);
    }
    if (ok && !dqn) {
        text_str(t, ":" SPEC_Q_ALPHA);
        ok = format_decimal(t, qt->alpha);
    }
    if (ok && !dqn) {
        text_str(t, ":" SPEC_Q_GAMMA);
        ok = format_decimal(t, qt->gamma);
    }
    if (ok) {
        text_str(t, ":" SPEC_Q_EPSILON);
        ok = format_decimal(t, qt->epsilon0);
    }
    if (ok && qt->q_initial != d.table.q_initial) {
        text_str(t, ":" SPEC_Q_Q0);
        ok = format_decimal_upto(t, qt->q_initial, SPEC_Q0_MAX);
    }
    if (ok && qt->decay == HH_QTABLE_DECAY_SUBTRACTIVE) {
        text_str(t, ":" SPEC_Q_DECAY_SUB);
    }
    if (ok && !actions && q->hold_max_ms != d.hold_max_ms) {
        if (q->hold_max_ms % 1000u != 0u || q->hold_max_ms > (uint32_t)SPEC_Q_HOLD_MAX_S * 1000u) {
            return false;
        }
        text_str(t, ":" SPEC_Q_HOLD);
        ok = format_decimal_upto(t, (float)(q->hold_max_ms / 1000u), SPEC_Q_HOLD_MAX_S);
    }
    if (ok && !actions && !q->teaming) {
        text_str(t, ":" SPEC_Q_ALONE);
    }
    if (ok && q->advising) {
        text_str(t, ":" SPEC_Q_ADVISE);
    }
    return ok;
}

bool controller_spec_format(const robot_config_t *cfg, char *out, size_t cap)
{
    spec_text_t t;
    text_init(&t, out, cap);
    bool ok = false;
    if (cfg->controller == ROBOT_CTRL_FIXED) {
        const char *name = bhv_name(cfg->heuristic);
        ok = name != NULL && bhv_heuristic(cfg->heuristic);
        if (ok) {
            text_str(&t, "fixed:");
            text_str(&t, name);
        }
    } else if (cfg->controller == ROBOT_CTRL_RANDOM) {
        text_str(&t, "random:");
        ok = format_set(&t, &cfg->set);
    } else if (cfg->controller == ROBOT_CTRL_HOST) {
        text_str(&t, "host:");
        ok = format_set(&t, &cfg->set);
    } else if (cfg->controller == ROBOT_CTRL_HOST_ACTIONS) {
        text_str(&t, "host:" SPEC_Q_ACTIONS);
        ok = true;
    } else if (cfg->controller == ROBOT_CTRL_MAB) {
        const hh_decision_config_t *d = &cfg->mab.decision;
        ok = (unsigned)d->select < HH_SELECT_COUNT && (unsigned)d->decide < HH_DECIDE_COUNT;
        if (ok) {
            text_str(&t, "mab:");
            text_str(&t, select_words[d->select]);
            text_str(&t, ":");
            text_str(&t, decide_words[d->decide]);
            text_str(&t, ":");
            ok = format_set(&t, &cfg->set);
        }
        if (ok) {
            text_str(&t, ":" SPEC_GAMMA);
            ok = format_decimal(&t, cfg->mab.bandit.gamma);
        }
        if (ok) {
            text_str(&t, ":");
            text_str(&t, cfg->mab.bandit.ucb_every_arm ? SPEC_UCB_ALL : SPEC_UCB_RAN);
            const ctrl_mab_readings_t r = ctrl_mab_readings_of(&cfg->mab);
            ok = r < CTRL_MAB_READINGS_COUNT;
            if (ok) {
                text_str(&t, ":" SPEC_READINGS);
                text_str(&t, readings_words[r]);
            }
            /* Initial scores other than the bundle's: h0=X (equal, no jitter). */
            ctrl_mab_config_t bundle = cfg->mab;
            if (ok) {
                ctrl_mab_apply_readings(&bundle, r);
            }
            if (ok && (cfg->mab.bandit.initial_score != bundle.bandit.initial_score ||
                       cfg->mab.bandit.initial_jitter != bundle.bandit.initial_jitter)) {
                ok = cfg->mab.bandit.initial_jitter == 0.0f;
                if (ok) {
                    text_str(&t, ":" SPEC_H0);
                    ok = format_decimal(&t, cfg->mab.bandit.initial_score);
                }
            }
        }
        /* Voting's rounds cap, when it is not the default. */
        if (ok && d->decide == HH_DECIDE_VOTE && d->max_rounds != hh_decision_default_config().max_rounds) {
            char digits[8];
            size_t k = sizeof digits;
            uint32_t v = d->max_rounds;
            ok = v >= 1u;
            do {
                digits[--k] = (char)('0' + v % 10u);
                v /= 10u;
            } while (v > 0u && k > 0u);
            if (ok) {
                text_str(&t, ":" SPEC_ROUNDS);
                text_mem(&t, digits + k, sizeof digits - k);
            }
        }
        if (ok && cfg->mab.teaming) {
            text_str(&t, ":" SPEC_SHARE);
        }
    }
    if (cfg->controller == ROBOT_CTRL_Q || cfg->controller == ROBOT_CTRL_Q_ACTIONS) {
        ok = format_q(&t, cfg, cfg->controller == ROBOT_CTRL_Q_ACTIONS, false);
    }
    if (cfg->controller == ROBOT_CTRL_DQN || cfg->controller == ROBOT_CTRL_DQN_ACTIONS) {
        ok = format_q(&t, cfg, cfg->controller == ROBOT_CTRL_DQN_ACTIONS, true);
    }
    /* The reward reading, when it is not the default one. */
    if (ok && cfg->reward.motion != reward_default_config().motion) {
        ok = (unsigned)cfg->reward.motion < REWARD_MOTION_COUNT;
        if (ok) {
            text_str(&t, ":" SPEC_REWARD);
            text_str(&t, reward_words[cfg->reward.motion]);
        }
    }
    if (!ok || t.overflow) {
        text_init(&t, out, cap);
        return false;
    }
    return true;
}
