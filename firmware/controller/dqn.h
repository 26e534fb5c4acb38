/* The DQN controller over heuristics (DESIGN.md's `dqn`, §6.1, Alg. 14):
 * the Q controller's iteration (controller/q.h: Table 5.1's state, Eq.
 * 5.3's reward in percent units, 1 s iterations, teams over cooperative
 * heuristics with reward averaging as Alg. 14 lines 14-17, the lock and
 * the hold of an engaged line and its one-step stretch) with the Q table
 * replaced by the int8 network a host trainer sends (controller/
 * dqn_learner.h). It calls q.c's parts (ctrl_q_begin ... ctrl_q_chosen)
 * and does only the learning and the choice itself:
 *   - learn: an iteration learnt from (not held; a stretch ending) is
 *     answered as a transition (s, h, r, s', stretch; the robot emits it as
 *     dqn_transition_t telemetry) for the trainer; ε's schedule steps by the
 *     stretch;
 *   - choose: the running heuristic while held, else ε-greedy on the
 *     network (before the first model: uniformly at random).
 * Importance advising (§5.3) is the Q table's: a configuration with
 * advising is not valid (the spec refuses dqn:advise). The set is at most
 * CTRL_DQN_OUTPUTS_MAX heuristics; the blobs it takes name the set's
 * canonical text (ctrl_q_set_text) as their target, kind heuristics, 13
 * inputs and one output per heuristic. Its ops are ctrl_dqn_ops. */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_DQN_H
#define SWARMHH_FIRMWARE_CONTROLLER_DQN_H

#include "controller/controller_ops.h"
#include "controller/dqn_learner.h"
#include "controller/q.h"

typedef struct ctrl_dqn {
    ctrl_q_t q;                   /* the Q controller's teams, shares and holds (its table unused) */
    ctrl_dqn_learner_t learner;
} ctrl_dqn_t;

extern const ctrl_ops_t ctrl_dqn_ops;

#endif /* SWARMHH_FIRMWARE_CONTROLLER_DQN_H */
