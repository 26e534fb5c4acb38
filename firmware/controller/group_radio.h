/* The MAB controller's radio: the hyper-heuristic layer's hh_msg_t to and
 * from radio frames on the hyper-heuristic channel (§3.2.3), as voting_t
 * (PROPOSE, VOTE, FINAL) and heuristic_score_t (SCORE_REQUEST,
 * SCORE_REPLY) of Table 3.2. The hh layer numbers heuristics by position in
 * the robot's set; on the radio a candidate is a repository index (Table 7.1
 * numbering), so robots agree on heuristics, not on positions. A score row
 * goes in set order: peers must run the same set, and a row of another
 * length is refused. */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_GROUP_RADIO_H
#define SWARMHH_FIRMWARE_CONTROLLER_GROUP_RADIO_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/heuristic_set.h"
#include "hh/hh_decision.h"
#include "swarmhh/hal/hal.h"
#include "swarmhh/proto/frame.h"

/* m as the radio message from `sender` (*type and *msg, for the robot to
 * frame and number). Returns false (nothing written) if m does not fit the
 * messages (an arm outside the set, a row longer than the message holds). */
bool group_radio_message(const hh_msg_t *m, const bhv_set_t *set, uint16_t sender, proto_type_t *type,
                         proto_msg_t *msg);

/* Encode m as a complete radio frame from `sender` with sequence `seq`
 * (group_radio_message, framed). Returns false (nothing written) if m does
 * not fit the messages or the frame. */
bool group_radio_encode(const hh_msg_t *m, const bhv_set_t *set, uint16_t sender, uint16_t seq,
                        uint8_t *frame, size_t cap, size_t *len);

/* Decode one hyper-heuristic channel frame into m (to = HH_BROADCAST).
 * Returns false, m untouched, for a frame the codec refuses, a type that is
 * not voting or heuristic-score, a candidate not in the set or a score row
 * whose length is not the set's. */
bool group_radio_decode(const uint8_t *frame, size_t len, const bhv_set_t *set, hh_msg_t *m);

/* The same for a frame already decoded (and verified) by the robot's
 * radio port (ctrl_radio_t.receive): its header and message. */
bool group_radio_from(const proto_frame_header_t *hdr, const proto_msg_t *msg, const bhv_set_t *set, hh_msg_t *m);

#endif /* SWARMHH_FIRMWARE_CONTROLLER_GROUP_RADIO_H */
