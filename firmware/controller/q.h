/* The Q controller (DESIGN.md's `q`, §5.2-5.3, Alg. 11 and 12): tabular
 * Q-learning over heuristics on the robot, with self-organised teaming and
 * reward sharing and, optionally, importance advising. Every iteration (one
 * interval of the robot's reward, 1 s, §5.5.1) it
 *   1. observes the new state s' (perception/q_state.h, Table 5.1) and the
 *      local reward r_u (Eq. 5.3, below);
 *   2. if the heuristic that ran is cooperative and the robot has team
 *      members (hh/hh_team.h), broadcasts r_u and waits share_window_ms for
 *      theirs; r = the team average r_a, else r_u (Alg. 11 lines 11-16);
 *   3. with advising, asks its neighbours for advice on s' (Eq. 5.7) and
 *      waits the advice layer's reply window (hh/hh_advice.h);
 *   4. updates Q(s, h) with Eq. 5.6 (hh/hh_qtable.h) and chooses the next
 *      heuristic: the running one while it is held (below), else ε-greedy
 *      over the advice received (Alg. 12 line 18) or over its own Q(s', ·).
 * Steps 2-3 wait together, at most max(share_window_ms, reply window);
 * with neither, step 4 runs at the interval's end itself. Every robot
 * running the controller with advising on answers its neighbours' requests
 * (Eq. 5.8, 5.9).
 *
 * The reward (Eq. 5.3, r_u = Σ d_u / t over one interval): the interval's f
 * of Eq. 3.4 credited to the heuristic that ran (robot/reward.h), in the
 * percent units the MAB controller uses (f = L_t · 100 D_t per second,
 * CTRL_MAB_PERCENT_SCALE_MPS): one robot earns 0-50 per 1 s iteration; the
 * thesis's team rewards of 5 robots (e.g. 35.83 per iteration, §5.5.1) are
 * on that scale.
 *
 * Held heuristics (§5.4.2, §5.5.1). The thesis locks an organism over a
 * gap ("should not be allowed to change heuristic") and says that "the
 * learning process is for learning when and where to cross gaps". At a
 * 1 s iteration a line cannot form, let alone cross, if every member may
 * leave it every second: a line needs 60-90 s from the first dock to the
 * far side. So the running heuristic is also held while it is *engaged*
 * (bhv_engaged: a bridging line from its first approach or dock until its
 * first crossing, or until it gives up), for at most hold_max_ms (default
 * 180 s, the spec's hold=S; 0: only the lock holds), when the robot's gap
 * sensors saw a gap within hold_gap_ms (60 s, 15 m at V_max) of the hold's
 * start: a line with no gap in sight has nothing to cross (on a surface
 * without gaps, holding every line to the cap cost the empty campaign a
 * fifth of its robot time and its head start). A held stretch is one
 * learning step (a rate reading of Eq. 5.3 and 5.6, not a semi-Markov
 * one: a target Σ γ^k r_k + γ^n max Q(s') would discount the crossing's
 * payoff by 0.7^60 and erase it again): the iterations
 * in it make no update; when it ends, Q(s, h) for the state s the heuristic
 * was chosen in learns from one target: r = the mean of the stretch's
 * iteration rewards (Eq. 5.3's Σ d_u / t with t the stretch) and the state
 * s' at its end, so the choice to bridge is credited with what the crossing
 * led to. Eq. 5.6 is applied once per iteration of the stretch, all to that
 * target (α's step per second is every heuristic's, and ε and N(s) count
 * the stretch's iterations, so a state where a long stretch began is
 * seldom asked about again, Eq. 5.7): with one step per stretch, a held heuristic
 * would keep its initial Q for minutes while the others' moved every
 * second (measured: with q0 = 20 bridging ran 68 % of the time on gaps). Teams share every iteration as usual; the stretch averages the
 * team rewards. Holds ended by the cap are counted (hold_capped); after
 * one, the heuristic is not held again until it is left or its engagement
 * ends, so a cap releases the robot even when it chooses the same
 * heuristic again.
 *
 * Storage: the Q table (hh_qtable.h: 272 KiB for 8 heuristics) is not in
 * this struct. The platform provides it (ctrl_env_t.storage): one buffer
 * per robot that runs this controller, so a robot on another controller
 * costs no table. Its ops are ctrl_q_ops (controller/controller.h). */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_Q_H
#define SWARMHH_FIRMWARE_CONTROLLER_Q_H

#include <stdbool.h>
#include <stdint.h>

#include "controller/controller_ops.h"
#include "hh/hh_advice.h"
#include "hh/hh_policy.h"
#include "hh/hh_qtable.h"
#include "hh/hh_team.h"
#include "perception/q_state.h"

typedef struct ctrl_q_config {
    hh_qtable_config_t table;     /* Eq. 5.6, Table 5.2 */
    q_state_config_t state;       /* Table 5.1's thresholds */
    bool teaming;                 /* §5.2: teams and reward sharing (q); off: each robot alone */
    hh_team_config_t team;
    uint32_t share_window_ms;     /* wait this long for teammates' shares */
    bool advising;                /* §5.3 (q:advise) */
    hh_advice_config_t advice;    /* Eq. 5.7-5.9 */
    float reward_scale_mps;       /* r_u = credited f / this (CTRL_MAB_PERCENT_SCALE_MPS) */
    uint32_t hold_max_ms;         /* hold an engaged heuristic at most this long (0: never) */
    uint32_t hold_gap_ms;         /* ... and start a hold only within this of sensing a gap */
} ctrl_q_config_t;

typedef struct ctrl_q_counters {
    uint32_t iterations;          /* iterations ended (1 s each) */
    uint32_t updates;             /* learning steps: one per iteration not held, one per held stretch */
    uint32_t team_updates;        /* iterations with at least one teammate's share averaged */
    uint32_t asked;               /* advice requests sent */
    uint32_t advised;             /* choices made over received advice */
    uint32_t answered;            /* answers given to other robots */
    uint32_t locked_kept;         /* iterations the running heuristic was kept (held) */
    uint32_t episodes;            /* held episodes ended (each one update over its iterations) */
    uint32_t hold_capped;         /* ... of them ended by hold_max_ms while still engaged */
} ctrl_q_counters_t;

typedef struct ctrl_q {
    hh_qtable_t table;            /* over env->storage */
    hh_team_t team;
    hh_advice_request_t request;
    uint16_t state;               /* s: the state the running choice was made in */
    uint8_t running;              /* the choice, its set index */
    bool waiting;                 /* an iteration waits for shares or answers */
    uint32_t wait_until_ms;
    uint16_t next_state;          /* the waiting iteration's s' */
    uint8_t ran;                  /* ... the heuristic that ran (set index), and its r_u */
    float r_u;
    bool shared;                  /* ... a SHARE went out */
    uint16_t self;
    uint8_t given;                /* answers given since the last iteration */
    float held_sum;               /* the held episode so far: Σ r over its iterations ... */
    uint16_t held_n;              /* ... how many (0: none held) ... */
    uint32_t held_since_ms;       /* ... and when its first iteration began */
    bool cap_spent;               /* the cap ended a hold: no new hold until engagement ends or h changes */
    uint32_t rx_refused;
    uint32_t tx_failed;
    uint32_t decisions;           /* choices made at iterations' ends */
    ctrl_q_counters_t counters;
} ctrl_q_t;

/* Every Q's initial value (Alg. 11 line 2: "Initialise Q", no value), in
 * the reward's percent units: about half the discounted value of a
 * mediocre heuristic (a median r_u of ~12 per iteration on a fresh
 * surface, 12 / (1 − γ) ≈ 40). With Q = 0, α = 0.01 and r ≥ 0, Q(s, h)
 * grows as 1 − 0.99^n with the n tries of h in s, so the first heuristic
 * tried in a state stays greedy there (75 % of greedy choices, measured);
 * from 20, a heuristic that earns less than its start falls below the
 * untried ones. Chosen by pilot runs on seeds outside the campaigns', as
 * Table 5.2's values were (§5.5): docs/ch5 has them (0, 20, 40, 80 on
 * empty; 0, 20, 40 on gaps); 20 is within 3 % of the best on empty and
 * 6 % on gaps, inside the seeds' spread, where 0 loses a fifth on empty
 * and 40 loses most on gaps. */
#define CTRL_Q_INITIAL 20.0f

/* §5.5.1: "each time interval is 1 second" (the Q learners' iteration,
 * ctrl_ops_t.iteration_ms). */
#define CTRL_Q_ITERATION_MS 1000u

/* For both Q controllers (q, q:actions): whether env carries a Q
 * configuration, a snapshot, a neighbour table and table storage for k
 * choices; and the Table 5.1 state of env's snapshot. */
bool ctrl_q_env_fits(const ctrl_env_t *env, uint8_t k);
uint16_t ctrl_q_observe(const ctrl_env_t *env);

/* The Q controller's iteration in parts, for the controllers that learn
 * with something else on the same state, reward, teams, shares and holds
 * (the DQN controller over heuristics, controller/dqn.h). They call these
 * in q.c's order and learn and choose themselves:
 *   init:         ctrl_q_begin (fresh state: id, team, s); choose the
 *                 first heuristic; ctrl_q_started with it;
 *   step:         if ctrl_q_poll (radio in, team timers; true: the waiting
 *                 iteration is due) close and choose; then ctrl_q_transmit;
 *   interval end: if it waits, close and choose first; if ctrl_q_open
 *                 (s', r_u, the share sent; true: nothing to wait for)
 *                 close and choose, then ctrl_q_transmit;
 *   close and choose: ctrl_q_close (the team average and the hold: what
 *                 to learn from, and whether the running heuristic is
 *                 kept); learn from it unless held (stretch > 0); draw one
 *                 random word and choose (the running one when kept);
 *                 ctrl_q_chosen (the new state, the team for the choice,
 *                 the answer and its iteration).
 * Advising is the Q table's (hh_advice.h): ctrl_q_open asks only with
 * cfg.advising, which the other learners refuse. */
typedef struct ctrl_q_outcome {
    uint16_t s;                   /* the state the running choice was made in */
    uint16_t s_next;              /* s' */
    uint8_t ran;                  /* the heuristic that ran, its set index */
    float r;                      /* the reward to learn from (a stretch's mean) */
    uint16_t stretch;             /* iterations it averaged; 0: held, no update */
    bool keep;                    /* held: the running heuristic is kept */
    bool capped;                  /* the hold's cap ended the stretch */
    uint8_t team;                 /* teammates whose share was averaged */
} ctrl_q_outcome_t;

typedef struct ctrl_q_advice_seen {
    bool asked;                   /* advice was requested for s' */
    uint8_t answers;              /* answers received */
    bool advised;                 /* the choice was made over them */
} ctrl_q_advice_seen_t;

void ctrl_q_begin(ctrl_q_t *q, const ctrl_env_t *env);
bhv_id_t ctrl_q_started(ctrl_q_t *q, const ctrl_env_t *env, uint8_t first);
bool ctrl_q_poll(ctrl_q_t *q, const ctrl_env_t *env, uint32_t now_ms);
void ctrl_q_transmit(ctrl_q_t *q, const ctrl_env_t *env);
bool ctrl_q_open(ctrl_q_t *q, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked, uint32_t now_ms);
void ctrl_q_close(ctrl_q_t *q, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_q_outcome_t *c);
void ctrl_q_chosen(ctrl_q_t *q, const ctrl_env_t *env, const ctrl_q_outcome_t *c, uint8_t next,
                   const ctrl_q_advice_seen_t *advice, float epsilon, uint32_t now_ms, ctrl_answer_t *out);

/* Table 5.2 (hh_qtable.h's readings), teaming on, advising off. */
ctrl_q_config_t ctrl_q_default_config(void);

/* What the controller has done (a console, a test, the simulator's metrics). */
ctrl_q_counters_t ctrl_q_counts(const ctrl_q_t *q);

/* Policies (hh/hh_policy.h): the table, visit counts, ε and iteration
 * count under the identity Q_STATE_ENCODING_ID, Q_STATE_BITS and the set's
 * names joined by commas ("bridging_h,raster_h,..."). Save writes the blob
 * into buf; load replaces the table only if every check passes (else it
 * is untouched and the status says why). A controller that is not running
 * (k = 0) answers HH_POLICY_ERR_ARG. */
size_t ctrl_q_policy_size(const ctrl_q_t *q, const bhv_set_t *set);
hh_policy_status_t ctrl_q_policy_save(const ctrl_q_t *q, const bhv_set_t *set, uint8_t *buf, size_t cap,
                                      size_t *len_out);
hh_policy_status_t ctrl_q_policy_load(ctrl_q_t *q, const bhv_set_t *set, const uint8_t *blob, size_t len);

/* The set's policy text (names joined by commas, NUL-terminated) into out;
 * false if it does not fit. */
bool ctrl_q_set_text(const bhv_set_t *set, char *out, size_t cap);

extern const ctrl_ops_t ctrl_q_ops;

#endif /* SWARMHH_FIRMWARE_CONTROLLER_Q_H */
