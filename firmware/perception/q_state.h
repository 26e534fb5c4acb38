/* The Q-learners' 13-bit state (Eq. 5.1, Table 5.1, Fig. 5.1): binary
 * features of one sense snapshot and the neighbour table, packed into the
 * index hh/hh_qtable.h learns over. The thesis: "'1's for where there are
 * obstacles and gaps in that direction and '0's for where there are no
 * obstacles or gaps" (§5.5), "a '1' for the connection status bit indicates
 * that the robot is in organism mode".
 *
 * Bits, least significant first, in Table 5.1's order:
 *
 *  bit | feature          | source                                   | 1 when
 *  ----+------------------+------------------------------------------+---------------------------------
 *   0  | dirt front       | sense.dirt[HAL_DIRT_FRONT]               | dirty fraction > dirt_min
 *   1  | dirt left        | sense.dirt[HAL_DIRT_LEFT]                |   (default 0.5)
 *   2  | dirt right       | sense.dirt[HAL_DIRT_RIGHT]               |
 *   3  | dirt back        | sense.dirt[HAL_DIRT_BACK]                |
 *   4  | obstacle front   | IR sensors 11, 0, 1  (bearings -30..30°) | some sensor of the sector sees
 *   5  | obstacle left    | IR sensors 2, 3, 4   (60..120°)          |   something nearer than
 *   6  | obstacle right   | IR sensors 8, 9, 10  (240..300°)         |   obstacle_within_m from the
 *   7  | obstacle back    | IR sensors 5, 6, 7   (150..210°)         |   body surface (default 0.46 m)
 *   8  | gap front        | sense.gap[HAL_GAP_FRONT]                 | the sensor sees no surface
 *   9  | gap back         | sense.gap[HAL_GAP_BACK]                  |
 *  10  | connection       | sense.gripper, and `held` (below)        | organism mode: our gripper holds
 *      |                  |                                          |   a robot, or a robot holds us
 * 11-12| neighbours       | neighbours_t entries within range_m of   | 0, 1, 2, 3 for 0, 1, 2, > 2
 *      |                  |   our GPS position (default 200 m)       |   (bit 11 is the low bit)
 *
 * Readings (none of the thresholds is a number in the thesis):
 *  - Sectors. Fig. 5.1 draws four proximity directions (front, left, back,
 *    right); the robot has 12 IR rays 30° apart (robot_facts.h), so each
 *    90° sector centred on its direction holds exactly three rays and the
 *    sector edges (±45°) fall between rays.
 *  - obstacle_within_m = 0.46 m, R_avoid of Table 4.2: the distance at
 *    which Alg. 4 starts steering, so the bit says "the heuristic is now
 *    avoiding something there". Not "anything within the IR range": the
 *    simulator's IR noise (σ = 0.01 proximity, clamped at 0) makes an empty
 *    reading positive half the time, while 0.46 m is proximity 0.13, 13 σ.
 *    Other robots are obstacles too, as they are to the IR ring.
 *  - dirt_min = 0.5: a cone is dirty when most of what it sees is dirt
 *    (a majority of Eq. 3.4's "dirty pixels"). A pass removes 14.9 % of the
 *    dirt (§3.2.1), so a surface reads dirty until it has been passed over
 *    about 4 times; the camera noise (σ = 0.02) is 25 σ away.
 *  - Connection. The gripper holds only a robot in front of it, so the
 *    head of a line (held by the robot behind, gripper open) is connected
 *    without the HAL saying so; the caller, which knows the heuristic's
 *    line state, says it in `held`.
 *  - Neighbours are Eq. 5.1's "reachable" robots (Table 5.1 widens nr to
 *    0 / 1 / 2 / > 2): entries of the table (beacons heard within the
 *    robot's neighbour_max_age_ms) whose last position is within range_m,
 *    the radio range of Table 3.1. The robot never hears itself.
 */
#ifndef SWARMHH_FIRMWARE_PERCEPTION_Q_STATE_H
#define SWARMHH_FIRMWARE_PERCEPTION_Q_STATE_H

#include <stdbool.h>
#include <stdint.h>

#include "perception/neighbours.h"
#include "perception/sense.h"

/* Bit positions (Table 5.1's order). */
typedef enum q_state_bit {
    Q_STATE_DIRT_FRONT = 0,
    Q_STATE_DIRT_LEFT,
    Q_STATE_DIRT_RIGHT,
    Q_STATE_DIRT_BACK,
    Q_STATE_OBSTACLE_FRONT,
    Q_STATE_OBSTACLE_LEFT,
    Q_STATE_OBSTACLE_RIGHT,
    Q_STATE_OBSTACLE_BACK,
    Q_STATE_GAP_FRONT,
    Q_STATE_GAP_BACK,
    Q_STATE_CONNECTED,
    Q_STATE_NEIGHBOURS,        /* two bits: 11 and 12 */
    Q_STATE_BIT_COUNT = Q_STATE_NEIGHBOURS + 2
} q_state_bit_t;

#define Q_STATE_BITS ((unsigned)Q_STATE_BIT_COUNT)     /* 13, Table 5.1 */
/* The encoding's name in a saved policy (hh/hh_policy.h): this file's
 * bits and thresholds; a change to either is a new name. */
#define Q_STATE_ENCODING_ID "table5.1"
#define Q_STATE_COUNT (1u << Q_STATE_BITS)             /* 8192 states */
#define Q_STATE_NEIGHBOURS_MASK 3u                     /* the 2-bit field, unshifted */
#define Q_STATE_NEIGHBOURS_MANY 3u                     /* its value for "> 2" */

/* The four directions a sector or camera faces, as the bits order them. */
typedef enum q_state_dir {
    Q_STATE_FRONT = 0,
    Q_STATE_LEFT,
    Q_STATE_RIGHT,
    Q_STATE_BACK,
    Q_STATE_DIR_COUNT
} q_state_dir_t;

typedef struct q_state_config {
    float dirt_min;           /* dirty fraction above which a cone has dirt [0, 1] */
    float obstacle_within_m;  /* IR distance below which a sector has an obstacle [m] */
    float range_m;            /* neighbours counted within this distance [m] */
} q_state_config_t;

q_state_config_t q_state_default_config(void);

/* The state of snapshot s with neighbour table nb. held: another robot's
 * gripper holds this one (the caller knows it from the running heuristic;
 * false when it cannot). Always < Q_STATE_COUNT. */
uint16_t q_state_encode(const q_state_config_t *cfg, const sense_t *s, const neighbours_t *nb,
                        bool held);

/* Which sector (q_state_dir_t) IR sensor i belongs to. */
q_state_dir_t q_state_ir_sector(unsigned i);

/* Feature accessors over an encoded state. */
static inline bool q_state_has(uint16_t state, q_state_bit_t bit)
{
    return ((state >> (unsigned)bit) & 1u) != 0u;
}
static inline unsigned q_state_neighbours(uint16_t state)
{
    return ((unsigned)state >> (unsigned)Q_STATE_NEIGHBOURS) & Q_STATE_NEIGHBOURS_MASK;
}

#endif /* SWARMHH_FIRMWARE_PERCEPTION_Q_STATE_H */
