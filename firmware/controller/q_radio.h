/* The Q controller's radio: the hh layer's team messages (hh/hh_team.h) to
 * and from team_t, and advice requests and answers (hh/hh_advice.h) as
 * Table 3.2's q_score_t, on the hyper-heuristic channel. As in
 * group_radio.h, a heuristic travels as its repository index (Table 7.1
 * numbering) and a Q row in set order: peers must run the same set, and a
 * row of another length is refused by the advice layer. */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_Q_RADIO_H
#define SWARMHH_FIRMWARE_CONTROLLER_Q_RADIO_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/heuristic_set.h"
#include "hh/hh_team.h"
#include "swarmhh/proto/frame.h"

/* m as a team_t from `sender`; false (nothing written) for a heuristic
 * outside the set. */
bool q_radio_team_message(const hh_team_msg_t *m, const bhv_set_t *set, uint16_t sender, proto_msg_t *out);

/* A team_t heard as an hh_team_msg_t; false (m untouched) for a heuristic
 * outside the set. */
bool q_radio_team_from(const swarmhh_radio_team_t *t, const bhv_set_t *set, hh_team_msg_t *m);

/* An advice request for state s (count 0), or an answer with row[0..k-1]
 * (k ≥ 1, at most Q_SCORES_MAX). */
void q_radio_advice_message(uint16_t sender, uint16_t s, const float *row, uint8_t k, proto_msg_t *out);

#endif /* SWARMHH_FIRMWARE_CONTROLLER_Q_RADIO_H */
