/* Importance advising for the Q-learning hyper-heuristic (§5.3, Alg. 12,
 * Eq. 5.7-5.9): when to ask, what an adviser answers, and how the advisee
 * chooses from the answers. Domain-free (DESIGN.md invariant 1): it sees
 * state and heuristic indices, Q rows, visit counts, random words and times.
 * No heap, no globals, no clock. The robot layer carries requests and
 * answers as Table 3.2's Q-score message (proto/radio/q_score_t.lcm: count
 * 0 for a request for `state`, count k with Q(state, ·) for an answer).
 *
 * Protocol:
 *  - The advisee, in state s at an iteration's start (after the policy
 *    update, Alg. 12 line 3), asks when s has never been observed (N(s) =
 *    0, line 4) and otherwise with P_a(s) = (1 + v)^(−√N(s)) (Eq. 5.7,
 *    lines 7-9). A request is one broadcast; the advisee then collects
 *    answers for `reply_window_ms` (bounded: a lost request or answer only
 *    means fewer answers) and chooses when the window closes.
 *  - An adviser that hears a request for s computes I(s) = max_h Q(s, h) −
 *    min_h Q(s, h) over its own table (Eq. 5.8) and answers with its row
 *    Q(s, ·) when I(s) > threshold (Eq. 5.9); otherwise it stays silent
 *    (An(s) = ∅). A robot that has never updated s has I(s) = 0 and never
 *    answers.
 *  - An answer is π_i(s) = argmax_h Q_i(s, h) (ties at random) with its
 *    value max_h Q_i(s, h). Answers for another state, of another length or
 *    arriving outside the window are ignored; a duplicate is one more
 *    answer for the same heuristic and changes nothing the choice reads.
 *  - Alg. 12 line 18, "Perform ε-greedy selection on Π_a": with probability
 *    ε a uniformly random heuristic of the whole set (as line 7 of Alg. 11);
 *    otherwise "the heuristic that has found to have the maximum expected
 *    reward for the state" (§5.3), the answer with the largest value (ties
 *    at random). With no answer, the usual ε-greedy over the robot's own Q.
 * Readings (not in the thesis): v = 0.5 (a robot asks with probability
 * 0.67 on its second visit of a state, 0.2 on its 17th, below 0.01 after
 * 145 visits); threshold 1.0 in the reward's units (a state where the
 * adviser's heuristics differ by more than one percent-metre per second of
 * discounted value; Q of a heuristic in a state converges near r/(1 − γ) ≈
 * 3.3 r, and a robot's r is 0-50 per iteration); reply window 150 ms (three
 * 50 ms control ticks, beyond the simulated radio's delivery within one
 * tick). */
#ifndef SWARMHH_FIRMWARE_HH_HH_ADVICE_H
#define SWARMHH_FIRMWARE_HH_HH_ADVICE_H

#include <stdbool.h>
#include <stdint.h>

#include "hh_qtable.h"

typedef struct hh_advice_config {
    float v;                    /* Eq. 5.7's scaling factor, > 0 */
    float threshold;            /* Eq. 5.9: answer when I(s) exceeds it, ≥ 0 */
    uint32_t reply_window_ms;   /* the advisee waits this long for answers */
} hh_advice_config_t;

/* An advisee's open request and what it has collected. */
typedef struct hh_advice_request {
    bool open;
    uint16_t state;
    uint32_t deadline_ms;       /* the window closes here */
    uint8_t answers;            /* answers taken */
    uint8_t best;               /* the advised heuristic of largest value */
    float best_value;
    uint8_t best_ties;          /* answers tied at best_value so far */
} hh_advice_request_t;

hh_advice_config_t hh_advice_default_config(void);

/* Eq. 5.7: (1 + v)^(−√N); 1 for N = 0. */
float hh_advice_ask_probability(const hh_advice_config_t *cfg, uint16_t visits);

/* Alg. 12 lines 4-11: whether to ask in a state of `visits` visits, from one
 * uniform random word. */
bool hh_advice_should_ask(const hh_advice_config_t *cfg, uint16_t visits, uint32_t random_word);

/* Eq. 5.8: max_h Q(s, h) − min_h Q(s, h) of table t; 0 for a bad state. */
float hh_advice_importance(const hh_qtable_t *t, uint16_t s);

/* Eq. 5.9: whether this robot answers a request for s (I(s) > threshold). */
bool hh_advice_answers(const hh_advice_config_t *cfg, const hh_qtable_t *t, uint16_t s);

/* Open a request for s at now_ms (any earlier one is abandoned). */
void hh_advice_open(hh_advice_request_t *r, const hh_advice_config_t *cfg, uint16_t s, uint32_t now_ms);

/* One answer: `row` is the adviser's Q(s, ·) over k heuristics. Taken (true)
 * when the request is open for s, the window has not closed, k equals the
 * advisee's heuristic count `k_self` and every value is finite. */
bool hh_advice_offer(hh_advice_request_t *r, uint16_t s, const float *row, uint8_t k, uint8_t k_self,
                     uint32_t now_ms, uint32_t random_word);

/* Whether the request's window has closed (false when none is open). */
bool hh_advice_due(const hh_advice_request_t *r, uint32_t now_ms);

/* Close the request and choose (Alg. 12 lines 12-24): ε-greedy over the
 * answers with the table's ε when there are answers (*advised = true),
 * else the table's own ε-greedy in r->state. */
uint8_t hh_advice_choose(hh_advice_request_t *r, const hh_qtable_t *t, uint32_t random_word, bool *advised);

#endif /* SWARMHH_FIRMWARE_HH_HH_ADVICE_H */
