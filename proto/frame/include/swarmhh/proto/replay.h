/* The receiver's replay defence for authenticated frames (frame.h, format
 * v2): per sender, the highest frame counter accepted and a sliding window
 * of which of the PROTO_REPLAY_WINDOW counters below it were accepted
 * (the anti-replay window of IPsec, RFC 4303 section 3.4.3, with its
 * extended sequence numbers: the frame carries the low 16 bits of the
 * sender's 32-bit counter, and the receiver infers the high 16).
 *
 * Inference: a frame's counter is the one whose low 16 bits are the
 * frame's sequence and that lies nearest the sender's highest accepted
 * counter (within -32768 .. +32767 of it). The MAC covers all 32 bits, so
 * a wrong guess reads as a bad MAC, never as a fresh frame. A sender's
 * sequence wraps from 0xFFFF to 0 every 65536 frames and its counter goes
 * on; the counter itself wraps only after 2^32 frames (at 20 frames/s,
 * 6.8 years): before that the swarm must be given a new key.
 *
 * Stated limits (docs/security.md):
 *   - a receiver tracks PROTO_REPLAY_SENDERS_MAX senders; the one heard
 *     longest ago gives way to a new one, and a sender forgotten so can
 *     have frames older than its forgetting replayed once;
 *   - a sender first heard (or heard again after 32768 lost frames) is
 *     inferred against counter 0: once its counter has passed 0xFFFF a
 *     receiver that never heard it cannot infer the high half and drops
 *     its frames as bad MACs (a swarm starts together; a late joiner needs
 *     a resynchronisation that this version does not have);
 *   - a sender that restarts its counter from 0 (a reboot) is heard again
 *     only after it passes what its receivers last accepted.
 *
 * The table is a plain struct the receiver owns (robot_t), no heap, no
 * globals; checking is separate from accepting, so a frame that fails a
 * later check leaves the table as it was (DESIGN.md invariant 7). */
#ifndef SWARMHH_PROTO_REPLAY_H
#define SWARMHH_PROTO_REPLAY_H

#include <stdbool.h>
#include <stdint.h>

#include "swarmhh/proto/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define PROTO_REPLAY_WINDOW 64u       /* [frames] counters below the highest that are still told apart */
#define PROTO_REPLAY_SENDERS_MAX 32u  /* senders tracked per receiver */

typedef struct proto_replay_entry {
    uint32_t top;      /* highest counter accepted */
    uint64_t seen;     /* bit i: counter top - i was accepted (bit 0 is top) */
    uint32_t used;     /* the table's clock when last accepted; 0: the entry is free */
    uint16_t sender;
} proto_replay_entry_t;

typedef struct proto_replay {
    proto_replay_entry_t entry[PROTO_REPLAY_SENDERS_MAX];
    uint32_t clock;    /* acceptances so far (the entries' recency) */
} proto_replay_t;

/* An empty table. */
void proto_replay_init(proto_replay_t *r);

/* The 32-bit counter of a frame from `sender` whose wire sequence is
 * `sequence` (the inference above; for an unknown sender, `sequence`
 * itself). No side effect. */
uint32_t proto_replay_infer(const proto_replay_t *r, uint16_t sender, uint16_t sequence);

/* Whether `counter` from `sender` would be fresh: PROTO_FRAME_OK, or
 * PROTO_FRAME_ERR_REPLAYED for a counter already accepted or more than
 * PROTO_REPLAY_WINDOW - 1 below the highest accepted. No side effect. */
proto_frame_status_t proto_replay_check(const proto_replay_t *r, uint16_t sender, uint32_t counter);

/* Records `counter` from `sender` as accepted (after proto_replay_check
 * said OK and every other check passed): slides the window, or takes the
 * least recently used entry for a new sender. */
void proto_replay_accept(proto_replay_t *r, uint16_t sender, uint32_t counter);

#ifdef __cplusplus
}
#endif

#endif /* SWARMHH_PROTO_REPLAY_H */
