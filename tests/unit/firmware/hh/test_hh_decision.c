/* Tests for firmware/hh/hh_decision.c: the voting (Fig. 4.2) and score-
 * exchange (Fig. 4.12) protocols run by N robots over an in-test radio that
 * can drop, duplicate and delay. Built against firmware/hh alone (the domain
 * barrier, DESIGN.md invariant 1). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "hh_decision.h"
#include "rng_for_tests.h"

#define ROBOTS_MAX 8
#define TICK_MS 50u
#define NET_MAX 2048

typedef struct net_item {
    hh_msg_t m;
    int receiver;
    uint32_t due_ms;
} net_item_t;

/* N robots, each a bandit (scores only) and a decision machine, and a radio:
 * every message is broadcast, arrives one tick later (plus an optional
 * random delay), lost per receiver with probability `loss`, and carries no
 * recipient (to = HH_BROADCAST), as voting_t and heuristic_score_t do. */
typedef struct swarm {
    int n;
    uint32_t now_ms;
    uint32_t rng;
    hh_bandit_t bandit[ROBOTS_MAX];
    hh_decision_t dec[ROBOTS_MAX];
    bool present[ROBOTS_MAX];
    float weight[ROBOTS_MAX];
    bool fixed_word[ROBOTS_MAX]; /* a robot whose random words are all word[i] */
    uint32_t word[ROBOTS_MAX];
    double loss;
    int copies_from[ROBOTS_MAX];   /* deliveries per message from robot i (default 1) */
    uint32_t max_delay_ticks;
    int drop_kind, drop_from, drop_to; /* always lose this (kind, sender, receiver) */
    net_item_t net[NET_MAX];
    int net_len;
    /* What happened */
    int results[ROBOTS_MAX];
    uint8_t result[ROBOTS_MAX];
    uint32_t consensus_ms[ROBOTS_MAX];
    hh_result_how_t how[ROBOTS_MAX];
    uint16_t rounds[ROBOTS_MAX];
    uint32_t result_at_ms[ROBOTS_MAX];
    int sent[HH_MSG_KIND_COUNT][ROBOTS_MAX];
    uint8_t proposed[ROBOTS_MAX][64]; /* candidates of each PROPOSE, in order */
} swarm_t;

static swarm_t sw; /* one at a time; too big for the stack */

static void swarm_init(int n, hh_decide_t decide, hh_select_t select, uint32_t seed)
{
    memset(&sw, 0, sizeof sw);
    sw.n = n;
    sw.rng = seed;
    sw.now_ms = 1000u;
    sw.drop_kind = -1;
    hh_decision_config_t dc = hh_decision_default_config();
    dc.decide = decide;
    dc.select = select;
    const hh_bandit_config_t bc = hh_bandit_legacy_config();
    for (int i = 0; i < n; ++i) {
        hh_bandit_init(&sw.bandit[i], &bc, 4, 0u);
        hh_decision_init(&sw.dec[i], &dc, (uint16_t)(i + 1)); /* ids 1..n */
        sw.present[i] = true;
        sw.weight[i] = (float)(i + 1);
        sw.copies_from[i] = 1;
    }
}

static void swarm_config(hh_decision_config_t dc)
{
    for (int i = 0; i < sw.n; ++i) {
        hh_decision_init(&sw.dec[i], &dc, (uint16_t)(i + 1));
    }
}

static void set_scores(int i, float s0, float s1, float s2, float s3)
{
    const float s[4] = { s0, s1, s2, s3 };
    for (uint8_t h = 0; h < 4; ++h) {
        hh_bandit_set_score(&sw.bandit[i], h, s[h]);
    }
}

static uint32_t word_for(int i)
{
    return sw.fixed_word[i] ? sw.word[i] : xorshift32(&sw.rng);
}

static bool lost(void)
{
    return sw.loss > 0.0 && (double)xorshift32(&sw.rng) / 4294967296.0 < sw.loss;
}

/* Take every robot's outbox onto the air. */
static void swarm_collect(void)
{
    for (int s = 0; s < sw.n; ++s) {
        hh_msg_t m;
        while (sw.present[s] && hh_decision_pop(&sw.dec[s], &m)) {
            sw.sent[m.kind][s]++;
            if (m.kind == HH_MSG_PROPOSE && sw.sent[m.kind][s] <= 64) {
                sw.proposed[s][sw.sent[m.kind][s] - 1] = m.heuristic;
            }
            m.to = HH_BROADCAST; /* the radio carries no recipient */
            for (int r = 0; r < sw.n; ++r) {
                if (r == s || lost() ||
                    ((int)m.kind == sw.drop_kind && s == sw.drop_from && r == sw.drop_to)) {
                    continue;
                }
                for (int c = 0; c < sw.copies_from[s]; ++c) {
                    uint32_t delay = TICK_MS;
                    if (sw.max_delay_ticks > 0u) {
                        delay += TICK_MS * (xorshift32(&sw.rng) % (sw.max_delay_ticks + 1u));
                    }
                    assert_true(sw.net_len < NET_MAX);
                    sw.net[sw.net_len++] = (net_item_t){ m, r, sw.now_ms + delay };
                }
            }
        }
    }
}

static void swarm_start(int i)
{
    hh_decision_start(&sw.dec[i], &sw.bandit[i], sw.weight[i], sw.now_ms, word_for(i));
}

static void swarm_start_all(void)
{
    for (int i = 0; i < sw.n; ++i) {
        swarm_start(i);
    }
    swarm_collect();
}

/* One 50 ms tick: deliver what is due, run timers, transmit, take results. */
static void swarm_step(void)
{
    sw.now_ms += TICK_MS;
    int kept = 0;
    for (int i = 0; i < sw.net_len; ++i) {
        const net_item_t it = sw.net[i];
        if ((int32_t)(sw.now_ms - it.due_ms) >= 0) {
            if (sw.present[it.receiver]) {
                hh_decision_receive(&sw.dec[it.receiver], &sw.bandit[it.receiver], &it.m,
                                    sw.now_ms, word_for(it.receiver));
            }
        } else {
            sw.net[kept++] = it;
        }
    }
    sw.net_len = kept;
    for (int i = 0; i < sw.n; ++i) {
        if (sw.present[i]) {
            hh_decision_tick(&sw.dec[i], &sw.bandit[i], sw.now_ms, word_for(i));
        }
    }
    swarm_collect();
    for (int i = 0; i < sw.n; ++i) {
        hh_decision_result_t r;
        if (sw.present[i] && hh_decision_take(&sw.dec[i], &r)) {
            sw.results[i]++;
            sw.result[i] = r.heuristic;
            sw.consensus_ms[i] = r.consensus_ms;
            sw.how[i] = r.how;
            sw.rounds[i] = r.rounds;
            sw.result_at_ms[i] = sw.now_ms;
        }
    }
}

static void swarm_run_ms(uint32_t ms)
{
    for (uint32_t t = 0; t < ms; t += TICK_MS) {
        swarm_step();
    }
}

/* Every present robot has a result and they are all the same. */
static bool swarm_agrees(void)
{
    int first = -1;
    for (int i = 0; i < sw.n; ++i) {
        if (!sw.present[i]) {
            continue;
        }
        if (sw.results[i] == 0 || (first >= 0 && sw.result[i] != sw.result[first])) {
            return false;
        }
        first = first < 0 ? i : first;
    }
    return first >= 0;
}

static void test_voting_reaches_one_heuristic_adopted_by_all(void **state)
{
    (void)state;
    swarm_init(5, HH_DECIDE_VOTE, HH_SELECT_RW, 42u);
    for (int i = 0; i < 5; ++i) { /* different learners, one favourite: arm 2 */
        set_scores(i, 0.2f + 0.1f * (float)i, 0.3f, 3.0f, 0.1f);
    }
    swarm_start_all();
    swarm_run_ms(10000u);
    assert_true(swarm_agrees());
    /* The leader is robot 4 (weight 5): the only FINAL sender; all took one
     * result (repeated FINALs give no second), and its consensus covers at
     * least one reply window. */
    for (int i = 0; i < 4; ++i) {
        assert_int_equal(sw.sent[HH_MSG_FINAL][i], 0);
        assert_int_equal(sw.results[i], 1);
    }
    assert_int_equal(sw.sent[HH_MSG_FINAL][4], 3); /* final_repeats */
    assert_int_equal(sw.results[4], 1);
    assert_true(sw.consensus_ms[4] >= 256u);
    assert_true(sw.consensus_ms[4] <= 32u * 300u);
    /* How each came to it: robot 4 led (and says how many rounds), the
     * others adopted its FINAL. */
    assert_int_equal(sw.how[4], HH_RESULT_LED);
    assert_true(sw.rounds[4] >= 1u);
    for (int i = 0; i < 4; ++i) {
        assert_int_equal(sw.how[i], HH_RESULT_ADOPTED);
        assert_int_equal(sw.rounds[i], 0u);
    }
}

static void test_colliding_proposals_resolve_to_the_highest_weight(void **state)
{
    (void)state;
    static const float w[5] = { 1.0f, 5.0f, 3.0f, 2.0f, 4.0f };
    swarm_init(5, HH_DECIDE_VOTE, HH_SELECT_GR, 1u);
    for (int i = 0; i < 5; ++i) {
        sw.weight[i] = w[i];
        set_scores(i, 0.1f, 0.2f, 0.9f, 0.3f); /* GR: everyone picks 2 */
    }
    swarm_start_all(); /* all five propose at the same ms */
    swarm_run_ms(3000u);
    assert_true(swarm_agrees());
    assert_int_equal(sw.result[0], 2);
    for (int i = 0; i < 5; ++i) {
        assert_int_equal(sw.sent[HH_MSG_FINAL][i], i == 1 ? 3 : 0); /* robot 1 won */
        /* Losers proposed once and stood down; the winner repeated its
         * proposal once for them. */
        assert_int_equal(sw.sent[HH_MSG_PROPOSE][i], i == 1 ? 2 : 1);
    }
    /* Robot 1 heard one round, accepted by all four: 300 ms (first tick past 256). */
    assert_int_equal(sw.consensus_ms[1], 300u);
}

static void test_equal_weights_resolve_to_the_lowest_id(void **state)
{
    (void)state;
    swarm_init(4, HH_DECIDE_VOTE, HH_SELECT_GR, 1u);
    for (int i = 0; i < 4; ++i) {
        sw.weight[i] = 2.5f;
    }
    swarm_start_all();
    swarm_run_ms(3000u);
    assert_true(swarm_agrees());
    for (int i = 0; i < 4; ++i) {
        assert_int_equal(sw.sent[HH_MSG_FINAL][i], i == 0 ? 3 : 0);
    }
}

static void test_rejected_candidate_is_reproposed_until_accepted(void **state)
{
    (void)state;
    /* The proposer (robot 0, the only starter) likes arms 0 and 1 equally and
     * draws 0 first (word 0), 1 afterwards (all-ones words); both peers like
     * only arm 1 under RW, so they reject 0 and accept 1. */
    swarm_init(3, HH_DECIDE_VOTE, HH_SELECT_RW, 3u);
    set_scores(0, 1.0f, 1.0f, 0.0f, 0.0f);
    set_scores(1, 0.0f, 1.0f, 0.0f, 0.0f);
    set_scores(2, 0.0f, 1.0f, 0.0f, 0.0f);
    sw.fixed_word[0] = true;
    sw.word[0] = 0u;
    swarm_start(0);
    swarm_collect();
    sw.word[0] = 0xFFFFFFFFu;
    swarm_run_ms(3000u);
    assert_true(swarm_agrees());
    assert_int_equal(sw.result[0], 1);
    assert_int_equal(sw.sent[HH_MSG_PROPOSE][0], 2);
    assert_int_equal(sw.proposed[0][0], 0);
    assert_int_equal(sw.proposed[0][1], 1);
    assert_int_equal(sw.consensus_ms[0], 600u); /* two windows of 300 ms */
}

static void test_rejections_stop_after_max_rounds_with_the_candidate_forced(void **state)
{
    (void)state;
    swarm_init(3, HH_DECIDE_VOTE, HH_SELECT_GR, 3u);
    hh_decision_config_t dc = hh_decision_default_config();
    dc.select = HH_SELECT_GR;
    dc.max_rounds = 4u;
    swarm_config(dc);
    set_scores(0, 1.0f, 0.0f, 0.0f, 0.0f); /* proposer insists on 0 */
    set_scores(1, 0.0f, 1.0f, 0.0f, 0.0f); /* peers always reject it */
    set_scores(2, 0.0f, 1.0f, 0.0f, 0.0f);
    swarm_start(0);
    swarm_collect();
    swarm_run_ms(5000u);
    assert_int_equal(sw.sent[HH_MSG_PROPOSE][0], 4);
    assert_true(swarm_agrees());
    assert_int_equal(sw.result[1], 0);
    /* The cap decided, not the group: forced, never reported as led (an
     * agreement) nor as alone (it heard both peers every round). */
    assert_int_equal(sw.how[0], HH_RESULT_FORCED);
    assert_int_not_equal(sw.how[0], HH_RESULT_LED);
    assert_int_equal(sw.rounds[0], 4u);
    assert_int_equal(sw.consensus_ms[0], 4u * 300u); /* four windows of 300 ms */
    for (int i = 1; i < 3; ++i) {
        assert_int_equal(sw.how[i], HH_RESULT_ADOPTED);
        assert_int_equal(sw.rounds[i], 0u);
    }
}

/* Eq. 4.6 met in the very round the cap would end is an agreement: led,
 * not forced. */
static void test_agreement_in_the_last_allowed_round_is_led_not_forced(void **state)
{
    (void)state;
    swarm_init(3, HH_DECIDE_VOTE, HH_SELECT_RW, 3u);
    hh_decision_config_t dc = hh_decision_default_config();
    dc.max_rounds = 2u;
    swarm_config(dc);
    set_scores(0, 1.0f, 1.0f, 0.0f, 0.0f); /* draws 0 (word 0), then 1 (all ones) */
    set_scores(1, 0.0f, 1.0f, 0.0f, 0.0f); /* peers accept only 1 */
    set_scores(2, 0.0f, 1.0f, 0.0f, 0.0f);
    sw.fixed_word[0] = true;
    sw.word[0] = 0u;
    swarm_start(0);
    swarm_collect();
    sw.word[0] = 0xFFFFFFFFu;
    swarm_run_ms(3000u);
    assert_true(swarm_agrees());
    assert_int_equal(sw.result[0], 1);
    assert_int_equal(sw.rounds[0], 2u);
    assert_int_equal(sw.how[0], HH_RESULT_LED);
}

/* A cap past 255 rounds (max_rounds is 16 bits): 300 rejected rounds, then
 * forced, with the round count reported whole. */
static void test_a_cap_above_255_rounds_is_kept_and_reported(void **state)
{
    (void)state;
    swarm_init(2, HH_DECIDE_VOTE, HH_SELECT_GR, 3u);
    hh_decision_config_t dc = hh_decision_default_config();
    dc.select = HH_SELECT_GR;
    dc.max_rounds = 300u;
    swarm_config(dc);
    set_scores(0, 1.0f, 0.0f, 0.0f, 0.0f);
    set_scores(1, 0.0f, 1.0f, 0.0f, 0.0f);
    swarm_start(0);
    swarm_collect();
    swarm_run_ms(299u * 300u);
    assert_int_equal(sw.results[0], 0); /* still proposing at round 300 */
    assert_int_equal(hh_decision_round(&sw.dec[0]), 300u);
    swarm_run_ms(1000u);
    assert_int_equal(sw.results[0], 1);
    assert_int_equal(sw.sent[HH_MSG_PROPOSE][0], 300);
    assert_int_equal(sw.rounds[0], 300u);
    assert_int_equal(sw.how[0], HH_RESULT_FORCED);
    assert_int_equal(sw.consensus_ms[0], 300u * 300u);
}

static void test_lone_robot_decides_alone_after_the_window(void **state)
{
    (void)state;
    swarm_init(1, HH_DECIDE_VOTE, HH_SELECT_GR, 5u);
    set_scores(0, 0.0f, 0.0f, 0.0f, 1.0f);
    swarm_start_all();
    assert_int_equal(hh_decision_state(&sw.dec[0]), HH_DECISION_LEADING);
    swarm_run_ms(1000u);
    assert_int_equal(sw.results[0], 1);
    assert_int_equal(sw.result[0], 3);
    assert_int_equal(sw.consensus_ms[0], 300u); /* the first tick at or past 256 ms */
    assert_int_equal(sw.how[0], HH_RESULT_ALONE); /* nobody answered: no consensus */
    assert_int_equal(hh_decision_state(&sw.dec[0]), HH_DECISION_IDLE);
}

static void test_followers_give_up_when_the_proposer_vanishes(void **state)
{
    (void)state;
    swarm_init(4, HH_DECIDE_VOTE, HH_SELECT_GR, 6u);
    for (int i = 1; i < 4; ++i) {
        set_scores(i, 0.0f, 1.0f, 0.0f, 0.0f);
    }
    swarm_start(0);
    swarm_collect();
    sw.present[0] = false; /* its PROPOSE is on the air; it is gone */
    const uint32_t t0 = sw.now_ms;
    swarm_run_ms(4000u);
    const uint32_t give_up_ms = hh_decision_default_config().give_up_ms;
    for (int i = 1; i < 4; ++i) {
        assert_int_equal(sw.results[i], 1);
        assert_int_equal(sw.result[i], 1); /* their own (GR) selection */
        assert_true(sw.result_at_ms[i] - t0 <= give_up_ms + 2u * TICK_MS);
        assert_int_equal(sw.consensus_ms[i], give_up_ms);
        assert_int_equal(sw.how[i], HH_RESULT_ALONE); /* a fall-back, not an agreement */
        assert_int_equal(hh_decision_state(&sw.dec[i]), HH_DECISION_IDLE);
    }
}

static void test_leader_that_missed_the_winner_is_corrected_by_its_final(void **state)
{
    (void)state;
    swarm_init(4, HH_DECIDE_VOTE, HH_SELECT_GR, 7u);
    for (int i = 0; i < 4; ++i) {
        sw.weight[i] = (float)(4 - i);      /* robot 0 ranks first */
        set_scores(i, 0.0f, 0.0f, 1.0f, 0.0f); /* GR: 2 */
    }
    set_scores(1, 0.0f, 0.0f, 0.0f, 1.0f); /* robot 1 would pick 3 */
    sw.drop_kind = HH_MSG_PROPOSE;          /* and never hears robot 0 propose */
    sw.drop_from = 0;
    sw.drop_to = 1;
    swarm_start_all();
    swarm_run_ms(3000u);
    assert_true(swarm_agrees());
    assert_int_equal(sw.result[1], 2);
    assert_int_equal(sw.results[1], 2); /* its own decision, then the correction */
    assert_true(sw.sent[HH_MSG_FINAL][1] >= 1);
}

static void test_duplicated_votes_are_counted_once(void **state)
{
    (void)state;
    /* Proposer 0 and peer 1 pick 0 (GR), peers 2 and 3 pick 1: one accept in
     * three replies fails Eq. 4.6 (1 < 0.5·3). Peer 1's messages arrive three
     * times; counted three times they would pass (3 ≥ 0.5·5). */
    swarm_init(4, HH_DECIDE_VOTE, HH_SELECT_GR, 8u);
    set_scores(0, 1.0f, 0.0f, 0.0f, 0.0f);
    set_scores(1, 1.0f, 0.0f, 0.0f, 0.0f);
    set_scores(2, 0.0f, 1.0f, 0.0f, 0.0f);
    set_scores(3, 0.0f, 1.0f, 0.0f, 0.0f);
    sw.copies_from[1] = 3;
    swarm_start(0);
    swarm_collect();
    swarm_run_ms(300u); /* the first window closes at +300 ms */
    assert_int_equal(hh_decision_round(&sw.dec[0]), 2); /* rejected: round 2 */
    assert_int_equal(sw.results[0], 0);
}

static void test_duplicated_everything_still_gives_one_result_each(void **state)
{
    (void)state;
    swarm_init(5, HH_DECIDE_VOTE, HH_SELECT_GR, 9u);
    for (int i = 0; i < 5; ++i) {
        sw.copies_from[i] = 2;
    }
    sw.max_delay_ticks = 2u; /* and out of order by up to 100 ms */
    swarm_start_all();
    swarm_run_ms(5000u);
    assert_true(swarm_agrees());
    for (int i = 0; i < 5; ++i) {
        assert_int_equal(sw.results[i], 1);
    }
}

static void test_late_straggler_adopts_the_decision_just_made(void **state)
{
    (void)state;
    /* Robots 0-2 decide on 2 while robot 3 is out of range; it comes back
     * and proposes 3 with a lower weight inside the settle period. The
     * peers ignore it, the winner (robot 2, weight 3) repeats its FINAL, and
     * the straggler yields instead of deciding alone. */
    swarm_init(4, HH_DECIDE_VOTE, HH_SELECT_GR, 11u);
    for (int i = 0; i < 3; ++i) {
        set_scores(i, 0.0f, 0.0f, 1.0f, 0.0f);
    }
    set_scores(3, 0.0f, 0.0f, 0.0f, 1.0f);
    sw.weight[3] = 0.5f;
    sw.present[3] = false;
    for (int i = 0; i < 3; ++i) {
        swarm_start(i);
    }
    swarm_collect();
    swarm_run_ms(1000u);
    assert_int_equal(sw.sent[HH_MSG_FINAL][2], 3);
    sw.present[3] = true;
    swarm_start(3);
    swarm_collect();
    swarm_run_ms(2000u);
    assert_true(swarm_agrees());
    assert_int_equal(sw.result[3], 2);
    assert_int_equal(sw.results[3], 1);
    assert_int_equal(sw.sent[HH_MSG_FINAL][3], 0);
    assert_int_equal(sw.sent[HH_MSG_FINAL][2], 4); /* one more, for the straggler */
    for (int i = 0; i < 3; ++i) {
        assert_int_equal(sw.results[i], 1);
    }
}

/* 100 trials of 5 robots all starting at once, random weights and scores,
 * RW selection, each delivery lost with p = 0.2. Converged: 10 s after the
 * start every robot's latest result is the same. Returns how many trials
 * converged. A split needs a follower to miss all three FINAL repeats
 * (0.2^3 = 0.8 %) and then fall back on a different heuristic: with four
 * followers about 3 % of trials, so ≈ 97 converge (measured: vote 100,
 * MAX-SUM 96, MAX-MIN 97). The bound, 90, is 4 σ below that. */
static int converge_under_loss(hh_decide_t decide)
{
    int converged = 0;
    uint32_t worst_ms = 0u;
    uint32_t seed = 0xC0FFEEu;
    for (int trial = 0; trial < 100; ++trial) {
        swarm_init(5, decide, HH_SELECT_RW, xorshift32(&seed) | 1u);
        sw.loss = 0.2;
        for (int i = 0; i < 5; ++i) {
            sw.weight[i] = (float)(xorshift32(&seed) % 1000u) / 10.0f;
            for (uint8_t h = 0; h < 4; ++h) {
                hh_bandit_set_score(&sw.bandit[i], h, 0.1f + (float)(xorshift32(&seed) % 100u) / 50.0f);
            }
        }
        const uint32_t t0 = sw.now_ms;
        swarm_start_all();
        swarm_run_ms(10000u);
        if (swarm_agrees()) {
            converged++;
            for (int i = 0; i < 5; ++i) {
                worst_ms = sw.result_at_ms[i] - t0 > worst_ms ? sw.result_at_ms[i] - t0 : worst_ms;
            }
        }
    }
    print_message("20%% loss, decide %d: %d/100 trials converged, slowest last result at %u ms\n",
                  (int)decide, converged, (unsigned)worst_ms);
    return converged;
}

static void test_voting_converges_under_20_percent_loss(void **state)
{
    (void)state;
    assert_true(converge_under_loss(HH_DECIDE_VOTE) >= 90);
}

static void test_score_exchange_converges_under_20_percent_loss(void **state)
{
    (void)state;
    assert_true(converge_under_loss(HH_DECIDE_MAXSUM) >= 90);
    assert_true(converge_under_loss(HH_DECIDE_MAXMIN) >= 90);
}

static void score_rows(void)
{
    /* The matrix of test_hh_group: sums 20, 14, 6, 0 → MAX-SUM 0; minima
     * 1, 4, 1, 0 → MAX-MIN 1. */
    set_scores(0, 10.0f, 5.0f, 1.0f, 0.0f);
    set_scores(1, 1.0f, 5.0f, 2.0f, 0.0f);
    set_scores(2, 9.0f, 4.0f, 3.0f, 0.0f);
}

static void run_score_exchange(hh_decide_t decide, bool all_start, int starter)
{
    swarm_init(3, decide, HH_SELECT_RW, 10u);
    score_rows();
    if (all_start) {
        swarm_start_all();
    } else {
        swarm_start(starter);
        swarm_collect();
    }
    swarm_run_ms(3000u);
}

static void test_maxsum_adopts_eq_4_7_over_all_rows(void **state)
{
    (void)state;
    run_score_exchange(HH_DECIDE_MAXSUM, true, 0);
    assert_true(swarm_agrees());
    assert_int_equal(sw.result[0], 0);
    /* Simultaneous requests: the lowest id (robot 0) wins, one window. */
    assert_int_equal(sw.sent[HH_MSG_FINAL][0], 3);
    assert_int_equal(sw.sent[HH_MSG_FINAL][1] + sw.sent[HH_MSG_FINAL][2], 0);
    assert_int_equal(sw.consensus_ms[0], 300u);
    assert_int_equal(sw.how[0], HH_RESULT_LED); /* its row and the peers' */
    assert_int_equal(sw.rounds[0], 1u);
    assert_int_equal(sw.how[1], HH_RESULT_ADOPTED);
    run_score_exchange(HH_DECIDE_MAXSUM, false, 2);
    assert_true(swarm_agrees());
    assert_int_equal(sw.result[1], 0);
}

static void test_maxmin_adopts_eq_4_8_over_all_rows(void **state)
{
    (void)state;
    run_score_exchange(HH_DECIDE_MAXMIN, true, 0);
    assert_true(swarm_agrees());
    assert_int_equal(sw.result[0], 1);
    assert_int_equal(sw.consensus_ms[0], 300u);
    assert_true(sw.consensus_ms[2] <= 350u); /* followers: one delivery later */
    run_score_exchange(HH_DECIDE_MAXMIN, false, 1);
    assert_true(swarm_agrees());
    assert_int_equal(sw.result[2], 1);
}

static void test_full_outbox_drops_with_a_counter(void **state)
{
    (void)state;
    hh_bandit_config_t bc = hh_bandit_legacy_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &bc, 4, 0u);
    hh_decision_config_t dc = hh_decision_default_config();
    hh_decision_t d;
    hh_decision_init(&d, &dc, 100u);
    /* Ever higher-weighted proposals: each one is followed and answered. */
    for (int i = 0; i < (int)HH_DECISION_OUTBOX_MAX + 5; ++i) {
        const hh_msg_t m = { .kind = HH_MSG_PROPOSE, .sender = (uint16_t)(i + 1),
                             .to = HH_BROADCAST, .heuristic = 1u, .weight = (float)i };
        hh_decision_receive(&d, &b, &m, 0u, (uint32_t)i);
    }
    assert_int_equal(hh_decision_dropped(&d), 5);
    int popped = 0;
    hh_msg_t out;
    while (hh_decision_pop(&d, &out)) {
        assert_int_equal(out.kind, HH_MSG_VOTE);
        popped++;
    }
    assert_int_equal(popped, HH_DECISION_OUTBOX_MAX);
}

static void test_malformed_and_foreign_messages_are_ignored(void **state)
{
    (void)state;
    hh_bandit_config_t bc = hh_bandit_legacy_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &bc, 4, 0u);
    hh_decision_config_t dc = hh_decision_default_config();
    hh_decision_t d;
    hh_decision_init(&d, &dc, 7u);
    const hh_msg_t bad[] = {
        { .kind = HH_MSG_PROPOSE, .sender = 1u, .to = HH_BROADCAST, .heuristic = 4u },  /* ≥ k */
        { .kind = HH_MSG_PROPOSE, .sender = 7u, .to = HH_BROADCAST, .heuristic = 1u },  /* own */
        { .kind = HH_MSG_PROPOSE, .sender = 1u, .to = 9u, .heuristic = 1u },            /* not for me */
        { .kind = HH_MSG_SCORE_REQUEST, .sender = 1u, .to = HH_BROADCAST, .count = 4u }, /* other family */
        { .kind = HH_MSG_KIND_COUNT, .sender = 1u, .to = HH_BROADCAST },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        hh_decision_receive(&d, &b, &bad[i], 0u, 0u);
    }
    hh_msg_t out;
    assert_false(hh_decision_pop(&d, &out));
    assert_int_equal(hh_decision_state(&d), HH_DECISION_IDLE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_voting_reaches_one_heuristic_adopted_by_all),
        cmocka_unit_test(test_colliding_proposals_resolve_to_the_highest_weight),
        cmocka_unit_test(test_equal_weights_resolve_to_the_lowest_id),
        cmocka_unit_test(test_rejected_candidate_is_reproposed_until_accepted),
        cmocka_unit_test(test_rejections_stop_after_max_rounds_with_the_candidate_forced),
        cmocka_unit_test(test_agreement_in_the_last_allowed_round_is_led_not_forced),
        cmocka_unit_test(test_a_cap_above_255_rounds_is_kept_and_reported),
        cmocka_unit_test(test_lone_robot_decides_alone_after_the_window),
        cmocka_unit_test(test_followers_give_up_when_the_proposer_vanishes),
        cmocka_unit_test(test_leader_that_missed_the_winner_is_corrected_by_its_final),
        cmocka_unit_test(test_duplicated_votes_are_counted_once),
        cmocka_unit_test(test_duplicated_everything_still_gives_one_result_each),
        cmocka_unit_test(test_late_straggler_adopts_the_decision_just_made),
        cmocka_unit_test(test_voting_converges_under_20_percent_loss),
        cmocka_unit_test(test_score_exchange_converges_under_20_percent_loss),
        cmocka_unit_test(test_maxsum_adopts_eq_4_7_over_all_rows),
        cmocka_unit_test(test_maxmin_adopts_eq_4_8_over_all_rows),
        cmocka_unit_test(test_full_outbox_drops_with_a_counter),
        cmocka_unit_test(test_malformed_and_foreign_messages_are_ignored),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
