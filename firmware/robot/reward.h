/* The robot's own measure of its cleaning, Eq. 3.4: f(t) = Σ L_t D_t / T,
 * accumulated per interval of T (Table 4.2: 40 s); the reward of the
 * hyper-heuristic layer.
 *
 * Which reading of L_t. §3.2.4: "L_t is the distance travelled since the
 * last measurement, D_t is the percentage of 'dirty' pixels at the time of
 * measurement t". The thesis does not say how the robot knows L_t. What it
 * has: "A GPS and compass are installed on each robot for localisation"
 * (§3.2.2), and the wheel speeds it sets itself, "the speed of each wheel can
 * be set separately" with v, ω ↔ v_left, v_right by Eq. 3.1, 3.2 (§3.2.1).
 *
 *   REWARD_MOTION_GPS_STEP      (spec token reward=gps) L_t = |p_t − p_{t−1}|
 *       between consecutive GPS fixes. This was the firmware's only reading
 *       until the reward was measured against the dirt truly removed (issue
 *       11): a fix has σ = 1 cm per axis, so at 20 Hz a robot standing still
 *       shows |Δp| ≈ σ·√2·√(π/2) = 1.77 cm per tick, an apparent 0.355 m/s
 *       (V_max is 0.5), and earns f ≈ 0.2–0.3 m/s for standing on dirt.
 *       Heuristics that stand or dock a lot were paid for it. Kept so old
 *       runs stay reproducible, bit for bit.
 *   REWARD_MOTION_ODOMETRY      (reward=odometry) L_t = |v| Δt with v the
 *       speed the wheels were commanded at the last tick (inverse of Eq. 3.1,
 *       3.2, after the motors' clamp to HAL_WHEEL_MAX_RADPS). No noise; a
 *       standing robot earns exactly 0. Blind to a robot whose wheels turn
 *       but whose body does not move (pushing a wall, a pillar, a neighbour,
 *       a welded organism moving otherwise).
 *   REWARD_MOTION_ODOMETRY_GPS  (reward=odometry_gps, the default) the
 *       odometry, bounded by what GPS confirms over a longer baseline: over
 *       the last check_updates ticks (1 s) the GPS displacement G and the
 *       odometric path S; each tick's |v| Δt is scaled by
 *       min(1, (G + check_slack_m) / S). Over 1 s the fix noise on G is
 *       ~2 cm against 0.5 m of travel at V_max (4 %, where fix-to-fix it is
 *       70 %), and a robot driving into a wall for a second has G ≈ 0, so it
 *       is paid at most (G + slack)/S ≈ 10 % of its odometry. The slack (3 cm,
 *       ~2σ of a difference of two fixes) keeps noise from docking a robot
 *       that does move; the 1 s chord is 98 % of the arc of a robot turning at
 *       Ω_max, so curves are not docked either.
 *   Rotation on the spot is no travel in any reading (v = 0): the cleaning
 *   head sweeps no new surface then (§3.2.4: the robot "collects the dirt
 *   underneath as it moves on the surface"). docs/reward.md has the readings'
 *   measurements against the simulator's ground truth.
 *
 * D_t: the mean of the four dirt cameras (sense_total_dirt / 4), as before.
 * §3.2.4: "the collected dirt is measured by counting 'dirty' pixels in the
 * image within the area under the robot captured by the dirt cameras"; the
 * four cones together cover the disc of radius 0.6 m around the robot
 * (§3.2.2), the whole "area under the robot", and a robot that reverses
 * leads with its back cone, so no one camera is the leading one.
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

#include "motion/kinematics.h"
#include "perception/sense.h"

/* How L_t of Eq. 3.4 is measured (see above). */
typedef enum reward_motion {
    REWARD_MOTION_GPS_STEP = 0,  /* fix-to-fix GPS difference (the old reading) */
    REWARD_MOTION_ODOMETRY,      /* commanded wheel speeds × Δt */
    REWARD_MOTION_ODOMETRY_GPS,  /* odometry bounded by GPS over check_updates ticks */
    REWARD_MOTION_COUNT
} reward_motion_t;

/* Most ticks the GPS check looks back over. */
#define REWARD_CHECK_MAX 32u

typedef struct reward_config {
    uint32_t interval_ms;        /* T, Table 4.2: 40 s */
    /* Cleaned area per metre over fully dirty surface [m²/m]: the maximum
     * cleaning speed over V_max (Table 3.1: 0.0745 / 0.5). Turns Σ L·D into
     * the robot's estimate of its cleaned area in m². */
    float cleaned_m2_per_m;
    reward_motion_t motion;      /* how L_t is measured */
    /* GPS_STEP: a GPS jump longer than this in one tick is not travel (e.g.
     * a noisy fix); it is left out of L_t. */
    float max_step_m;
    /* ODOMETRY_GPS: the baseline, in ticks (1..REWARD_CHECK_MAX), and the
     * displacement allowed for fix noise [m]. */
    uint32_t check_updates;
    float check_slack_m;
    /* Not in the thesis: a heuristic that ran less than this of an interval
     * is not scored on that part alone (too short to say anything); it is
     * credited with the whole interval's f. The bound used is the least of
     * this and an eighth of interval_ms (5 s at T = 40 s, 125 ms at the Q
     * learners' 1 s). */
    uint32_t credit_min_ms;
} reward_config_t;

/* One tick of the GPS check's history: the fix, and the odometric path
 * that ended at it [m]. */
typedef struct reward_track {
    hal_position_t position;
    float odometry_m;
} reward_track_t;

typedef struct reward {
    hal_position_t last_position;
    bool has_last;
    uint32_t last_ms;            /* time of the last update */
    float sent_speed_mps;        /* |v| the wheels were commanded at the last update */
    /* ODOMETRY_GPS: the last check_updates + 1 ticks, a ring. */
    reward_track_t track[REWARD_CHECK_MAX + 1u];
    uint32_t track_head;         /* index of the newest entry */
    uint32_t track_count;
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

/* Add this tick's L_t D_t, from the snapshot s and, for the odometric
 * readings, the wheel speeds commanded at the previous update. `sent` is
 * what the robot commands its motors at this tick (hal_motor_set, before
 * the motors' clamp); it drives L_t of the next update. Returns true and
 * fills `done` when the tick closes an interval (the next interval starts at
 * once, with the running heuristic credited from its start). */
bool reward_update(reward_t *r, const reward_config_t *cfg, const sense_t *s, wheel_speeds_t sent,
                   reward_interval_t *done);

/* The running heuristic changed at now_ms: the rest of this interval is the
 * new one's credit. */
void reward_heuristic_switched(reward_t *r, uint32_t now_ms);

#endif /* SWARMHH_FIRMWARE_ROBOT_REWARD_H */
