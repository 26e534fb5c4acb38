/* Self-organised teaming and reward sharing for the Q-learning
 * hyper-heuristic (§5.2, Alg. 11 lines 11-16). Domain-free (DESIGN.md
 * invariant 1): it sees robot ids, heuristic indices, a flag saying whether
 * a heuristic is cooperative, scalar rewards and times, and queues messages
 * the caller sends. No heap, no globals, no clock: the caller passes now_ms.
 * The robot layer translates hh_team_msg_t to and from the radio's team_t.
 *
 * The thesis: "If a robot has selected a heuristic h_u^t, it will seek to
 * form a team with nearby robots that have selected the same cooperative
 * heuristic. A simple handshake is implemented in which the robot
 * broadcasts its heuristic to neighbouring robots, then it listens for
 * agreement messages returned from robots that have selected the same
 * heuristic. Robots that are self-organised into the same team share the
 * reward. At each time step, teamed robots broadcast their local rewards
 * r_u within the team and each robot replaces its reward for learning with
 * the average team reward r_a ← (r_u + Σ r_i)/(n+1) ... A robot
 * automatically leaves the team when a different heuristic is selected".
 *
 * Protocol (every message is a broadcast on the hyper-heuristic channel;
 * JOIN names the robot it answers):
 *  - hh_team_set(h, cooperative): the robot now runs heuristic h. If it was
 *    in a team for another heuristic it broadcasts LEAVE(old) and forgets
 *    its members. If h is cooperative it broadcasts CALL(h).
 *  - CALL(h) heard while running cooperative h: the caller becomes a member
 *    and the robot answers JOIN(h, to = caller). JOIN(h, to = us) heard
 *    while running h: the sender becomes a member. So a handshake of two
 *    messages makes both sides members of each other's team.
 *  - Each iteration (hh_team_share) a robot with members broadcasts
 *    SHARE(h, r_u). A SHARE from a member for h is that member's latest
 *    reward; a SHARE from a robot that is not a member is ignored (no
 *    handshake, no team), as is any message for another heuristic.
 *  - LEAVE(h) from a member removes it; so does a CALL, JOIN or SHARE from
 *    it for another heuristic (it left and its LEAVE was lost).
 * Loss tolerance, bounded waits:
 *  - A robot running cooperative h repeats CALL(h) every recall_ms while it
 *    has no member, and every recall_ms × 4 while it has some (a JOIN that
 *    was lost one way is repaired by the next CALL: the answer to a CALL
 *    from a member is a JOIN again).
 *  - A member not heard from (any message for h) for member_timeout_ms is
 *    dropped: a LEAVE that was lost, a robot out of range or fallen.
 *  - hh_team_average counts a member's share only if it arrived within
 *    share_max_age_ms before now; the caller waits at most its own reply
 *    window for them (the controller's choice), so a lost SHARE makes one
 *    iteration's average over fewer members, never a wait.
 *  - Duplicated messages change nothing (membership is a set; a duplicate
 *    SHARE overwrites the same reward). A delayed SHARE older than
 *    share_max_age_ms is not averaged.
 * Limits: HH_TEAM_MEMBERS_MAX members (more are not admitted and are
 * counted); HH_TEAM_OUTBOX_MAX queued messages (more are dropped and
 * counted). A team is the robots that shook hands with this one, not a
 * transitive closure: two robots that each teamed with a third but never
 * heard each other's CALL do not average each other's rewards. */
#ifndef SWARMHH_FIRMWARE_HH_HH_TEAM_H
#define SWARMHH_FIRMWARE_HH_HH_TEAM_H

#include <stdbool.h>
#include <stdint.h>

#define HH_TEAM_MEMBERS_MAX 8u
#define HH_TEAM_OUTBOX_MAX 4u
#define HH_TEAM_TO_ALL 0xFFFFu        /* hh_team_msg_t.to: everyone */
#define HH_TEAM_NONE 0xFFu            /* hh_team_t.heuristic: no cooperative heuristic */

typedef enum hh_team_kind {
    HH_TEAM_CALL = 0,
    HH_TEAM_JOIN,
    HH_TEAM_SHARE,
    HH_TEAM_LEAVE,
    HH_TEAM_KIND_COUNT
} hh_team_kind_t;

typedef struct hh_team_msg {
    hh_team_kind_t kind;
    uint16_t from;
    uint16_t to;                  /* JOIN: the caller; else HH_TEAM_TO_ALL */
    uint8_t heuristic;            /* index in the caller's set */
    float reward;                 /* SHARE: r_u; else 0 */
} hh_team_msg_t;

typedef struct hh_team_config {
    uint32_t recall_ms;           /* CALL again this often while alone (×4 with members) */
    uint32_t member_timeout_ms;   /* a member not heard this long is dropped */
    uint32_t share_max_age_ms;    /* a share older than this is not averaged */
} hh_team_config_t;

typedef struct hh_team_member {
    uint16_t id;
    uint32_t heard_ms;            /* last message from it for our heuristic */
    bool has_share;
    float reward;                 /* its latest SHARE */
    uint32_t share_ms;            /* ... and when it arrived */
} hh_team_member_t;

typedef struct hh_team_counters {
    uint32_t calls;               /* CALLs queued */
    uint32_t joined;              /* members admitted (both ways of the handshake) */
    uint32_t left;                /* members removed by LEAVE or another heuristic */
    uint32_t expired;             /* members dropped by member_timeout_ms */
    uint32_t full;                /* members not admitted: the table was full */
    uint32_t dropped;             /* messages not queued: the outbox was full */
} hh_team_counters_t;

typedef struct hh_team {
    hh_team_config_t cfg;
    uint16_t self;
    uint8_t heuristic;            /* the cooperative heuristic run now, or HH_TEAM_NONE */
    uint32_t called_ms;           /* last CALL queued */
    hh_team_member_t members[HH_TEAM_MEMBERS_MAX];
    uint8_t count;
    hh_team_msg_t outbox[HH_TEAM_OUTBOX_MAX];
    uint8_t out_count;
    hh_team_counters_t counters;
} hh_team_t;

/* recall 1 s (one iteration, §5.5.1), timeout 3 s (three missed shares),
 * shares up to 1 s old (one iteration). Not in the thesis. */
hh_team_config_t hh_team_default_config(void);

void hh_team_init(hh_team_t *t, const hh_team_config_t *cfg, uint16_t self_id);

/* The robot now runs heuristic h; `cooperative`: h teams (the caller's
 * repository knows which). No-op when h is the team's heuristic already. */
void hh_team_set(hh_team_t *t, uint8_t h, bool cooperative, uint32_t now_ms);

/* A message heard (the caller drops its own). */
void hh_team_receive(hh_team_t *t, const hh_team_msg_t *m, uint32_t now_ms);

/* Timers: expire silent members, repeat the CALL when due. */
void hh_team_tick(hh_team_t *t, uint32_t now_ms);

/* An iteration ended with local reward r_u: SHARE it if the robot has
 * members. Returns whether a SHARE was queued. */
bool hh_team_share(hh_team_t *t, float r_u, uint32_t now_ms);

/* Alg. 11 line 13: r_a = (r_u + Σ r_i) / (n + 1) over the members whose
 * latest share arrived within share_max_age_ms before now_ms; *n_out = n
 * (may be NULL). With n = 0 it is r_u (line 16). */
float hh_team_average(const hh_team_t *t, float r_u, uint32_t now_ms, uint8_t *n_out);

/* Members now (self excluded). */
uint8_t hh_team_size(const hh_team_t *t);

/* The next message to send, oldest first; false when none is queued. */
bool hh_team_pop(hh_team_t *t, hh_team_msg_t *out);

#endif /* SWARMHH_FIRMWARE_HH_HH_TEAM_H */
