/* The board's side of swarmhh-policy to-c, on the host: the generated C
 * array (test_policy, compiled in beside this file) must be byte for byte
 * the file it came from, and load through hh_policy_load, under the
 * caller's identity, into exactly the table the file loads into.
 *   load_embedded_policy FILE ENCODING SET
 * Exit 0 and "identical" on success, 1 with the reason otherwise. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hh_policy.h"

extern const uint8_t test_policy[];
extern const size_t test_policy_len;

static float g_q_embedded[HH_QTABLE_VALUES(HH_QTABLE_HEURISTICS_MAX)];
static uint16_t g_n_embedded[HH_QTABLE_STATES];
static float g_q_file[HH_QTABLE_VALUES(HH_QTABLE_HEURISTICS_MAX)];
static uint16_t g_n_file[HH_QTABLE_STATES];
static uint8_t g_file[HH_POLICY_BYTES_MAX(HH_QTABLE_HEURISTICS_MAX) + 1u];

static int fail(const char *what)
{
    fprintf(stderr, "load_embedded_policy: %s\n", what);
    return 1;
}

/* Init t for the policy described by h (its k and parameters). */
static int init_for(hh_qtable_t *t, const hh_policy_header_t *h, float *q, uint16_t *n)
{
    hh_qtable_config_t c = hh_qtable_default_config();
    c.alpha = h->alpha;
    c.gamma = h->gamma;
    c.epsilon_decay = h->epsilon_decay;
    c.epsilon_period = h->epsilon_period;
    c.decay = h->decay == (uint8_t)HH_QTABLE_DECAY_SUBTRACTIVE ? HH_QTABLE_DECAY_SUBTRACTIVE
                                                               : HH_QTABLE_DECAY_MULTIPLICATIVE;
    c.epsilon_min = h->epsilon_min;
    return hh_qtable_init(t, &c, h->k, q, HH_QTABLE_VALUES(h->k), n, HH_QTABLE_STATES) ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        return fail("usage: load_embedded_policy FILE ENCODING SET");
    }
    FILE *f = fopen(argv[1], "rb");
    if (f == NULL) {
        return fail("cannot open the file");
    }
    const size_t len = fread(g_file, 1, sizeof g_file, f);
    fclose(f);
    if (len != test_policy_len || memcmp(g_file, test_policy, len) != 0) {
        return fail("the array differs from the file");
    }
    const hh_policy_identity_t id = { argv[2], HH_QTABLE_STATE_BITS, argv[3] };
    hh_policy_header_t h;
    if (hh_policy_inspect(test_policy, test_policy_len, &h) != HH_POLICY_OK) {
        return fail("the array's header is rejected");
    }
    hh_qtable_t embedded;
    hh_qtable_t file;
    if (init_for(&embedded, &h, g_q_embedded, g_n_embedded) != 0 || init_for(&file, &h, g_q_file, g_n_file) != 0) {
        return fail("the header's parameters make no table");
    }
    hh_policy_status_t s = hh_policy_load(&embedded, &id, test_policy, test_policy_len);
    if (s != HH_POLICY_OK) {
        return fail(hh_policy_status_str(s));
    }
    s = hh_policy_load(&file, &id, g_file, len);
    if (s != HH_POLICY_OK) {
        return fail(hh_policy_status_str(s));
    }
    if (memcmp(g_q_embedded, g_q_file, HH_QTABLE_VALUES(h.k) * sizeof(float)) != 0 ||
        memcmp(g_n_embedded, g_n_file, sizeof g_n_file) != 0 ||
        hh_qtable_iterations(&embedded) != hh_qtable_iterations(&file) ||
        memcmp(&embedded.epsilon, &file.epsilon, sizeof embedded.epsilon) != 0) {
        return fail("the tables differ");
    }
    printf("identical: %zu bytes, %u heuristics, %u iterations\n", test_policy_len, (unsigned)h.k,
           (unsigned)hh_qtable_iterations(&embedded));
    return 0;
}
