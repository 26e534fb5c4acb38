/* The decentralised group decision of §4.2.4 (voting, Fig. 4.2, Eq. 4.6) and
 * §4.4.2 (score exchange, Fig. 4.12, MAX-SUM Eq. 4.7 / MAX-MIN Eq. 4.8) as one
 * state machine per robot. Domain-free (DESIGN.md invariant 1): it sees
 * heuristic indices, weights, peer ids, times and its own message struct;
 * the robot layer translates hh_msg_t to and from the radio's voting_t and
 * heuristic_score_t. No heap, no globals, no clock: the caller passes now_ms
 * and a fresh random word to every call that may select.
 *
 * Messages, and how each maps 1:1 onto proto/radio:
 *   PROPOSE       voting_t{is_proposing 1, verdict NONE, candidate, weight}
 *   VOTE          voting_t{is_proposing 0, verdict ACCEPT|REJECT, candidate,
 *                 weight = the weight of the proposal it answers}
 *   FINAL         voting_t{is_proposing 1, verdict ACCEPT, candidate, weight}
 *   SCORE_REQUEST heuristic_score_t{is_proposing 1, count, scores = own row}
 *   SCORE_REPLY   heuristic_score_t{is_proposing 0, count, scores = own row}
 * Neither message has a recipient, so `to` cannot travel over the radio: the
 * robot layer sets it to HH_BROADCAST on every inbound message and the
 * protocol never needs it. A reply is attributed to whoever is currently
 * leading (proposing or requesting) and matches the answer: a VOTE counts
 * only for a leader whose candidate and weight it repeats. `to` is kept as
 * a filter for transports that can carry it (a message to someone else is
 * ignored).
 *
 * Protocol (every robot runs the same code; see the .c for each rule):
 *  - start(): this robot's interval ended. VOTE mode: select H_c with
 *    cfg.select and broadcast PROPOSE(H_c, weight). Score modes: broadcast
 *    SCORE_REQUEST carrying its own row. The robot leads.
 *  - Contention (all intervals end on the same tick): leaders rank by
 *    (weight, then lower id) in VOTE mode (§4.2.4: "choose the one with
 *    highest weight"); score messages carry no weight, so requesters rank by
 *    lower id alone. A leader hearing a higher-ranked lead stands down and
 *    follows it; one hearing a lower-ranked lead repeats its own lead once
 *    per round, at its next tick, so the other learns it lost.
 *  - Followers answer their leader: VOTE(accept iff their own selection
 *    equals the candidate) or SCORE_REPLY(row). They adopt the leader's
 *    FINAL; with no word from the leader for give_up_ms they fall back to
 *    their own selection.
 *  - The leader collects answers for reply_window_ms (one answer per peer
 *    and round: duplicates don't count). VOTE: Eq. 4.6 accepts → FINAL; it
 *    rejects → re-select and PROPOSE again, a new round; after max_rounds
 *    rejected rounds the current candidate is forced (FINAL), and the result
 *    says so (HH_RESULT_FORCED: the cap decided, not the group). No replies
 *    at all → Eq. 4.6 is vacuously met and the robot decides alone. Score modes:
 *    Eq. 4.7 / 4.8 over the rows held (its own included) → FINAL. FINAL is
 *    broadcast final_repeats times, one per tick, against loss.
 *  - After a decision a robot settles for settle_ms: a FINAL of a different
 *    heuristic from a higher-ranked robot replaces what it adopted (this
 *    heals a leader that missed the winner's lead), a lower-ranked FINAL is
 *    ignored, a lower-ranked lead is ignored except by the winner, which
 *    repeats its FINAL for the straggler, and a higher-ranked lead is
 *    followed. After settle_ms any
 *    lead or FINAL starts a new decision. So no robot waits forever and a
 *    split, if the losses make one, lasts until the next decision.
 *  - consensus_ms is the time from this robot's start (or, for a robot that
 *    had not started, from the first lead it heard) to its result.
 * Limitations: no round number rides in the messages (every field is
 * spoken for), so a VOTE delayed past a whole window into the next round of
 * the same leader and candidate counts in that round, once per peer; and a
 * FINAL delayed by more than settle_ms is taken for a new decision. A
 * follower that misses every FINAL repeat falls back on its own selection,
 * which may differ from the group's until the next decision. */
#ifndef SWARMHH_FIRMWARE_HH_HH_DECISION_H
#define SWARMHH_FIRMWARE_HH_HH_DECISION_H

#include <stdbool.h>
#include <stdint.h>

#include "hh_bandit.h"

#define HH_BROADCAST 0xFFFFu          /* hh_msg_t.to: everyone */
#define HH_DECISION_PEERS_MAX 32u     /* answers held per round, own row included */
#define HH_DECISION_OUTBOX_MAX 16u    /* pending outbound messages */

typedef enum hh_decide {
    HH_DECIDE_VOTE = 0, /* §4.2.4, Fig. 4.2, Eq. 4.6 */
    HH_DECIDE_MAXSUM,   /* §4.4, Fig. 4.12, Eq. 4.7 */
    HH_DECIDE_MAXMIN,   /* §4.4, Fig. 4.12, Eq. 4.8 */
    HH_DECIDE_COUNT
} hh_decide_t;

typedef enum hh_msg_kind {
    HH_MSG_PROPOSE = 0,
    HH_MSG_VOTE,
    HH_MSG_FINAL,
    HH_MSG_SCORE_REQUEST,
    HH_MSG_SCORE_REPLY,
    HH_MSG_KIND_COUNT
} hh_msg_kind_t;

typedef struct hh_msg {
    hh_msg_kind_t kind;
    uint16_t sender;
    uint16_t to;        /* HH_BROADCAST over the radio (see above) */
    uint8_t heuristic;  /* PROPOSE/VOTE/FINAL: the candidate or final H */
    bool accept;        /* VOTE: d_n of Eq. 4.6 */
    float weight;       /* PROPOSE/FINAL: accumulated reward; VOTE: the proposal's */
    uint8_t count;      /* SCORE_*: valid entries of scores */
    float scores[HH_BANDIT_ARMS_MAX];
} hh_msg_t;

typedef struct hh_decision_config {
    hh_decide_t decide;
    hh_select_t select;        /* H_c and evaluations (§4.4.2 uses RW) */
    float delta;               /* Eq. 4.6 δ, a fraction of the replies */
    uint32_t reply_window_ms;  /* a leader's collection time per round */
    uint32_t give_up_ms;       /* follower: silence from the leader before falling back */
    uint32_t settle_ms;        /* after a result: only higher-ranked robots may change it */
    uint16_t max_rounds;       /* VOTE rounds before the candidate is forced, ≥ 1 */
    uint8_t final_repeats;     /* FINAL broadcasts, one per call, ≥ 1 */
} hh_decision_config_t;

typedef enum hh_decision_state {
    HH_DECISION_IDLE = 0,  /* nothing under way (settling, if recently decided) */
    HH_DECISION_LEADING,   /* proposing (VOTE) or requesting scores */
    HH_DECISION_FOLLOWING, /* answering a leader, waiting for its FINAL */
    HH_DECISION_STATE_COUNT
} hh_decision_state_t;

typedef struct hh_decision {
    hh_decision_config_t cfg;
    uint16_t self_id;
    hh_decision_state_t state;
    uint32_t started_ms;       /* this robot's start, or its first lead heard */
    /* Leading */
    uint16_t round;            /* 1-based VOTE round */
    bool forced;               /* the last decision hit max_rounds with Eq. 4.6 unmet */
    uint8_t candidate;
    float weight;              /* own weight, sanitised */
    uint32_t deadline_ms;      /* end of the current reply window */
    bool reasserted;           /* lead repeated this round */
    bool reassert_due;         /* a lower-ranked lead was heard: repeat at the next tick */
    uint8_t answers;           /* peers heard this round (rows: own included) */
    uint8_t accepts;
    uint16_t answer_ids[HH_DECISION_PEERS_MAX];
    float rows[HH_DECISION_PEERS_MAX][HH_BANDIT_ARMS_MAX];
    /* Following */
    uint16_t leader_id;
    float leader_weight;
    uint32_t give_up_at_ms;
    /* Settling after a result */
    bool settling;
    bool adopted_ranked;       /* false: own fall-back, anyone outranks it */
    uint8_t adopted;
    uint16_t adopted_id;
    float adopted_weight;
    uint32_t adopted_ms;
    uint8_t finals_left;       /* FINAL repeats still to send */
    float final_weight;
    /* Result, once per agreement */
    bool result_ready;
    uint8_t result;
    uint32_t result_consensus_ms;
    /* Outbox: bounded FIFO, full → drop and count */
    hh_msg_t outbox[HH_DECISION_OUTBOX_MAX];
    uint8_t out_head;
    uint8_t out_len;
    uint32_t dropped;
} hh_decision_t;

/* δ 0.5 (Table 4.2); window 256 ms (Table 7.3: MAX-SUM/MAX-MIN reach
 * consensus in 0.256 s); the rest in the .c. */
hh_decision_config_t hh_decision_default_config(void);

void hh_decision_init(hh_decision_t *d, const hh_decision_config_t *cfg, uint16_t self_id);

/* This robot's interval ended: propose (VOTE) or request scores. Ignored
 * while already leading or following (the decision under way answers it). */
void hh_decision_start(hh_decision_t *d, const hh_bandit_t *b, float weight,
                       uint32_t now_ms, uint32_t random_word);

/* An inbound message (own messages and malformed ones are ignored). */
void hh_decision_receive(hh_decision_t *d, const hh_bandit_t *b, const hh_msg_t *m,
                         uint32_t now_ms, uint32_t random_word);

/* Timers: window ends, give-ups, FINAL repeats. Call every tick. */
void hh_decision_tick(hh_decision_t *d, const hh_bandit_t *b, uint32_t now_ms,
                      uint32_t random_word);

/* Next outbound message, oldest first; false when none. */
bool hh_decision_pop(hh_decision_t *d, hh_msg_t *out);

/* How a robot came to a result (for the consensus times of Table 7.3). The
 * values are the telemetry's group_decision_t ROLE_* (robot layer). */
typedef enum hh_result_how {
    HH_RESULT_LED = 0,   /* it led, heard at least one peer and the group agreed:
                            Eq. 4.6 met (VOTE) or Eq. 4.7 / 4.8 over ≥ 1 peer row */
    HH_RESULT_ADOPTED,   /* it adopted a peer's FINAL */
    HH_RESULT_ALONE,     /* it led and heard nobody, or a wait timed out into its own selection */
    HH_RESULT_FORCED,    /* VOTE: it led, max_rounds rounds were rejected, and the
                            last candidate was imposed; not an agreement */
    HH_RESULT_HOW_COUNT
} hh_result_how_t;

typedef struct hh_decision_result {
    uint8_t heuristic;
    uint32_t consensus_ms;   /* from this robot's start (or first lead heard) to the result */
    hh_result_how_t how;
    uint16_t rounds;         /* VOTE rounds this robot led (1 for score exchange, 0 if it followed) */
    uint16_t leader;         /* whose decision: its own id when it led or fell back
                                (ALONE), the FINAL's sender when it adopted */
} hh_decision_result_t;

/* The result as hh_decision_take_result gives it, with how it came about. */
bool hh_decision_take(hh_decision_t *d, hh_decision_result_t *r);

/* The agreed heuristic, once per agreement (own, adopted from a FINAL, a
 * fall-back, or a later correction); the caller switches to it and restarts
 * its interval. false when nothing new. */
bool hh_decision_take_result(hh_decision_t *d, uint8_t *heuristic, uint32_t *consensus_ms);

hh_decision_state_t hh_decision_state(const hh_decision_t *d);
uint16_t hh_decision_round(const hh_decision_t *d);    /* VOTE round while leading */
uint32_t hh_decision_dropped(const hh_decision_t *d);  /* outbox overflows */

#endif /* SWARMHH_FIRMWARE_HH_HH_DECISION_H */
