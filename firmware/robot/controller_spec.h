/* The controller-spec grammar: the text that names a robot's controller
 * (DESIGN.md's controller table), parsed into robot_config_t and written
 * back. The simulator's --controller, the campaign files, the tests and the
 * board image all go through here, so the grammar exists once.
 *
 *   fixed:NAME      run heuristic NAME forever (bhv_from_name)
 *   random[:SET]    Simple Random over SET every interval (§4.5.3, no
 *                   learning); SET is 9, 8, 5 or a comma list of names
 *                   (bhv_set_parse); default 9
 *   mab[:OPT...]    the MAB controller (§4.2, §4.4); each OPT is one of
 *                     sr | gr | rw           selection (§4.2.4)
 *                     vote | maxsum | maxmin group decision (§4.2.4, §4.4)
 *                     SET                    as for random
 *                     gamma=G                Eq. 4.1's UCB weight γ, a
 *                                            decimal in [0, 10] with at most
 *                                            9 digits after the point
 *                     ucb=ran | ucb=all      where Eq. 4.2's M enters
 *                                            (hh_bandit.h)
 *                     readings=v1|v2|v3      the bandit's readings of the
 *                                            thesis as one bundle
 *                                            (controller/mab.h,
 *                                            hh_bandit.h): v1 every run
 *                                            before v2 (θ on h, M stored,
 *                                            ĥ_0 = 1, index ties, f/V_max,
 *                                            ucb=ran), v2 (θ on ĥ_prev,
 *                                            ĥ_0 random, random ties, f in
 *                                            %, ucb=all), v3 the default
 *                                            (θ on h, ĥ_0 = 1, random
 *                                            ties, f in %, ucb=all); an
 *                                            explicit ucb= applies over it
 *                     h0=X                   every heuristic's initial
 *                                            score, equal, no jitter (over
 *                                            any bundle's), a decimal in
 *                                            [0, 10]; written back only
 *                                            when not the bundle's
 *                     rounds=N               vote only: rejected rounds
 *                                            before the candidate is forced
 *                                            (hh_decision.h max_rounds), a
 *                                            whole number in [1, 65535];
 *                                            default 32, written back only
 *                                            when not 32
 *                     share                  team reward averaging among
 *                                            robots on the same cooperative
 *                                            heuristic (§5.5.3,
 *                                            controller/mab.h); off
 *                                            without it
 *                   in any order, each kind at most once. Defaults: rw,
 *                   vote, 9; γ, the readings and the UCB reading as the
 *                   caller's config had them (robot_default_config: Table
 *                   4.2, readings=v3 with ucb=all).
 *   q[:OPT...]      the Q controller (§5.2, §5.3, controller/q.h); each
 *                   OPT is one of
 *                     SET                    as for random; default 8
 *                                            (Table 7.2's eight)
 *                     advise                 importance advising (§5.3)
 *                     alone                  no teams: every robot learns
 *                                            from its own r_u
 *                     alpha=A                Eq. 5.6's α, in (0, 1]
 *                     gamma=G                Eq. 5.6's γ, in [0, 1)
 *                     epsilon=E              ε's initial value, in [0, 1]
 *                     q0=X                   every Q's initial value, in
 *                                            [0, 1000] (default 20,
 *                                            CTRL_Q_INITIAL)
 *                     decay=mul|sub          ε's schedule (hh_qtable.h)
 *                     hold=S                 hold an engaged heuristic (a
 *                                            bridging line assembling) at
 *                                            most S whole seconds, in
 *                                            [0, 1000]; 0: only the lock
 *                                            holds (controller/q.h;
 *                                            default 180)
 *                   in any order, each at most once; the rest Table 5.2.
 *                   The iteration is the robot's reward interval
 *                   (reward.interval_ms), which the spec leaves as the
 *                   caller has it: a run of q sets 1 s (§5.5.1).
 *   q:actions[:OPT...]  the Q controller over actions, the baseline of
 *                   §5.1 (Alg. 10, controller/q_actions.h): the action bins
 *                   of Eq. 5.2 (behaviours/action.h) instead of a set; OPT
 *                   is alpha=A, gamma=G, epsilon=E, q0=X or decay=mul|sub
 *                   as for q (hold is refused) ("actions" may stand among them; canonically
 *                   it comes first). A SET, advise and alone are refused:
 *                   there are no heuristics, no teams and no advice over
 *                   actions. The set keeps the caller's value (not read).
 *   none            no firmware at all (the simulator's robots stand still
 *                   unless a test scripts them)
 *
 * Any of them may end in ":reward=R", how the robot measures the distance
 * L_t of its reward (Eq. 3.4, robot/reward.h): gps (fix-to-fix GPS steps,
 * the reading of runs before the odometric reward), odometry, or
 * odometry_gps (odometry bounded by GPS over 1 s). Without it, the caller's
 * config's reading (robot_default_config: odometry_gps).
 * "fixed:circling:reward=gps", "mab:gr:maxsum:reward=gps".
 *
 * No heap, no globals: everything is in the caller's buffers. */
#ifndef SWARMHH_FIRMWARE_ROBOT_CONTROLLER_SPEC_H
#define SWARMHH_FIRMWARE_ROBOT_CONTROLLER_SPEC_H

#include <stdbool.h>
#include <stddef.h>

#include "robot/robot.h"

/* A message buffer of strlen(spec) + CONTROLLER_SPEC_WHY_EXTRA bytes holds
 * any parse error whole (a message quotes at most the spec, or one part of
 * it, one name from it cut to CONTROLLER_SPEC_NAME_MAX - 1 bytes, the
 * closest heuristic name and the list of every heuristic name). An unknown
 * heuristic name is answered with the closest implemented one ("no
 * heuristic named 'explore' (did you mean 'exploring'?); heuristic names:
 * ...") and a set that is a comma list with the item that is wrong in it. */
#define CONTROLLER_SPEC_WHY_EXTRA 384u

/* Heuristic names are shorter than this (bhv_set_parse reads no longer). */
#define CONTROLLER_SPEC_NAME_MAX 32u

/* Longest canonical text controller_spec_format writes, NUL included: the
 * longer of mab's ("mab:" "rw:" "maxsum:", a set of BHV_SET_MAX names with
 * commas, ":gamma=10.123456789", ":ucb=ran", ":readings=v1",
 * ":h0=10.123456789", ":rounds=65535", ":share") and q's ("q:", the set,
 * ":alpha=0.123456789", ":gamma=0.123456789", ":epsilon=0.123456789",
 * ":q0=10.123456789", ":decay=sub", ":alone", ":advise"; q:actions's is
 * q's with "actions" for the set), then ":reward=odometry_gps". */
#define CONTROLLER_SPEC_TEXT_MAX                                                                  \
    (2u + BHV_SET_MAX * CONTROLLER_SPEC_NAME_MAX + 18u + 18u + 20u + 16u + 10u + 6u + 7u + 20u + 1u)
typedef enum controller_spec_result {
    CONTROLLER_SPEC_OK = 0,     /* cfg's controller fields hold the spec */
    CONTROLLER_SPEC_NONE,       /* "none": run no firmware; cfg untouched */
    CONTROLLER_SPEC_INVALID,    /* why holds the reason; cfg untouched */
    CONTROLLER_SPEC_RESULT_COUNT
} controller_spec_result_t;

/* Parse `spec` into cfg->controller (ROBOT_CTRL_*), cfg->heuristic
 * (fixed), cfg->set (random, mab, q), cfg->q (q, q:actions), cfg->mab (mab: decision.select,
 * decision.decide, bandit.gamma, bandit.ucb_every_arm and, with readings=,
 * the bundle ctrl_mab_apply_readings sets) and cfg->reward.motion
 * (":reward=R"); every other field of
 * *cfg, and those the spec does not set, keep the caller's values. A
 * heuristic named or in a set must be implemented and no primitive
 * (bhv_heuristic: not the action primitive). On CONTROLLER_SPEC_INVALID
 * the reason is written to why (NUL-terminated, truncated to why_cap; why
 * may be NULL when why_cap is 0). */
controller_spec_result_t controller_spec_parse(const char *spec, robot_config_t *cfg,
                                               char *why, size_t why_cap);

/* Write cfg's controller as its canonical spec into out (capacity cap,
 * CONTROLLER_SPEC_TEXT_MAX always suffices): "fixed:NAME", "random:SET",
 * "mab:SEL:DEC:SET:gamma=G:ucb=ran|all:readings=v1|v2|v3", "q:SET:..." or
 * "q:actions:alpha=A:gamma=G:epsilon=E[:q0=X][:decay=sub]", then ":reward=R" when the
 * reward reading is not reward_default_config()'s, a set as 9, 8 or 5 when it is that
 * table exactly, else a comma list; G the shortest decimal that parses back
 * to the same float. Parsing the text gives back the same controller fields.
 * Returns false (out holds "" when cap > 0) if cfg has no spec (a controller,
 * heuristic or set entry out of range or the action primitive, advising
 * over actions, γ outside [0, 10] or not reachable
 * with 9 decimals, bandit readings that are neither bundle) or out is too
 * small. */
bool controller_spec_format(const robot_config_t *cfg, char *out, size_t cap);

#endif /* SWARMHH_FIRMWARE_ROBOT_CONTROLLER_SPEC_H */
