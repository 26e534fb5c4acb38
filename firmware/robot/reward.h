/* The robot's own measure of its cleaning, Eq. 3.4: f(t) = Σ L_t D_t / T,
 * with L_t the distance travelled since the last tick (GPS) and D_t the
 * dirty fraction its cameras see. Accumulated per interval of T (Table 4.2:
 * 40 s); the reward of the hyper-heuristic layer.
 *
 * Crediting lives here too, because it is a reading of the same sum: a
 * heuristic that started within the interval (a group decision ends a
 * fraction of a second to ~10 s into it, a locked organism switches when it
 * unlocks) is credited with f over its own part only, so the seconds the
 * previous heuristic ran are not scored as its. The robot reports every
 * switch (reward_heuristic_switched); every learning controller gets the
 * same credited f from reward_interval_t, whichever it is. */
#ifndef SWARMHH_FIRMWARE_ROBOT_REWARD_H
#define SWARMHH_FIRMWARE_ROBOT_REWARD_H

#include <stdbool.h>
#include <stdint.h>

#include "perception/sense.h"

typedef struct reward_config {
    uint32_t interval_ms;        /* T, Table 4.2: 40 s */
    /* Cleaned area per metre over fully dirty surface [m²/m]: the maximum
     * cleaning speed over V_max (Table 3.1: 0.0745 / 0.5). Turns Σ L·D into
     * the robot's estimate of its cleaned area in m². */
    float cleaned_m2_per_m;
    /* A GPS jump longer than this in one tick is not travel (e.g. a noisy
     * fix); it is left out of L_t. */
    float max_step_m;
    /* Not in the thesis: a heuristic that ran less than this of an interval
     * is not scored on that part alone (too short to say anything); it is
     * credited with the whole interval's f. */
    uint32_t credit_min_ms;
} reward_config_t;

typedef struct reward {
    hal_position_t last_position;
    bool has_last;
    uint32_t interval_start_ms;
    int32_t interval;            /* index of the running interval, from 0 */
    float sum_ld_m;              /* Σ L_t D_t in the running interval [m] */
    /* The heuristic running now: Σ L·D [m] of this interval when it started
     * and when; credit_start_ms 0: it has run since the interval began. */
    float credit_start_ld_m;
    uint32_t credit_start_ms;
} reward_t;

/* What one finished interval earned. */
typedef struct reward_interval {
    int32_t interval;
    uint32_t end_ms;
    float f_mps;                 /* Eq. 3.4 [m/s] */
    float credited_f_mps;        /* f of the heuristic running at the end, over its part [m/s] */
    float cleaned_m2;            /* estimate: Σ L·D × cleaned_m2_per_m */
} reward_interval_t;

reward_config_t reward_default_config(void);
void reward_init(reward_t *r, uint32_t now_ms);

/* Add this tick's L_t D_t. Returns true and fills `done` when the tick
 * closes an interval (the next interval starts at once, with the running
 * heuristic credited from its start). */
bool reward_update(reward_t *r, const reward_config_t *cfg, const sense_t *s,
                   reward_interval_t *done);

/* The running heuristic changed at now_ms: the rest of this interval is the
 * new one's credit. */
void reward_heuristic_switched(reward_t *r, uint32_t now_ms);

#endif /* SWARMHH_FIRMWARE_ROBOT_REWARD_H */
