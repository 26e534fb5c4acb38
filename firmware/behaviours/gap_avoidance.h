/* Gap avoidance (§4.3, Alg. 5) as a step function: on a gap ahead, turn on
 * the spot by a random angle in [π/2, π]; repeat while the front gap
 * sensor still sees the gap; then move forward again. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_GAP_AVOIDANCE_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_GAP_AVOIDANCE_H

#include <stdbool.h>
#include <stdint.h>

#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "swarmhh/hal/hal.h"
#include "util/fw_random.h"

typedef struct gap_avoidance_config {
    float turn_min_rad;          /* Alg. 5 line 6: π/2 */
    float turn_max_rad;          /* Alg. 5 line 6: π */
    float heading_tolerance_rad; /* a turn is complete within this error */
    uint32_t turn_timeout_ms;    /* a turn that takes longer is abandoned and redrawn */
} gap_avoidance_config_t;

typedef enum gap_avoidance_phase {
    GAP_AVOIDANCE_IDLE = 0,      /* no gap in the way: the caller's command passes */
    GAP_AVOIDANCE_TURNING,       /* Alg. 5 line 7: rotating by θ_g */
    GAP_AVOIDANCE_PHASE_COUNT
} gap_avoidance_phase_t;

typedef struct gap_avoidance {
    gap_avoidance_phase_t phase;
    float target_heading_rad;    /* world heading the current turn ends at */
    uint32_t turn_started_ms;
    uint32_t turns;              /* turns drawn since init (for tests and telemetry) */
} gap_avoidance_t;

/* What the gap sensors and compass say this tick. */
typedef struct gap_sensing {
    bool gap_front;
    bool gap_back;
    float heading_rad;
    uint32_t now_ms;
} gap_sensing_t;

gap_avoidance_config_t gap_avoidance_default_config(void);
void gap_avoidance_init(gap_avoidance_t *ga);

/* One tick. `cmd` is what the behaviour wants; the result is what the robot
 * should do. Draws random angles through `rng` (the only randomness).
 * Returns true while gap avoidance owns the motors. */
bool gap_avoidance_step(gap_avoidance_t *ga, const gap_avoidance_config_t *cfg,
                        const target_reaching_config_t *reach,
                        const diff_drive_config_t *drive, const fw_rng_t *rng,
                        const gap_sensing_t *sense, body_twist_t cmd,
                        body_twist_t *out);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_GAP_AVOIDANCE_H */
