/* Gap avoidance, Alg. 5 of §4.3, as a per-tick state machine.
 *
 * The thesis loops "while any gap sensor sees a gap: rotate a random
 * θ_g ∈ [π/2, π]", and its text checks the front sensor after each turn.
 * Here a turn starts when the sensor in the direction of travel sees a gap
 * (front when v ≥ 0, back when reversing): the trailing sensor seeing the
 * gap the robot is driving away from is no reason to turn back towards it.
 * Each turn is an on-the-spot rotation driven by Eq. 3.3 with zero distance
 * error; when it ends (heading within tolerance, or its timeout, so a
 * blocked turn cannot hold the robot forever) the front sensor is checked:
 * still a gap draws another angle, clear hands the motors back (line 9). */
#include "behaviours/gap_avoidance.h"

#include "util/fw_math.h"
#include "util/fw_random.h"

gap_avoidance_config_t gap_avoidance_default_config(void)
{
    gap_avoidance_config_t cfg = {
        .turn_min_rad = FW_HALF_PI,     /* Alg. 5 line 6 */
        .turn_max_rad = FW_PI,          /* Alg. 5 line 6 */
        /* Above Eq. 3.3's default θ_threshold (0.02 rad), so the turn
         * ends on the heading check and not on the controller's dead band. */
        .heading_tolerance_rad = 0.05f,
        /* A π turn at Ω_max (0.66 rad/s, Table 3.1) takes 4.8 s; twice that
         * plus the slow-down near the target. */
        .turn_timeout_ms = 12000u,
    };
    return cfg;
}

void gap_avoidance_init(gap_avoidance_t *ga)
{
    ga->phase = GAP_AVOIDANCE_IDLE;
    ga->target_heading_rad = 0.0f;
    ga->turn_started_ms = 0u;
    ga->turns = 0u;
}

static void start_turn(gap_avoidance_t *ga, const gap_avoidance_config_t *cfg,
                       const fw_rng_t *rng, const gap_sensing_t *sense)
{
    const float theta_g = fw_random_range(rng, cfg->turn_min_rad, cfg->turn_max_rad); /* line 6 */
    ga->phase = GAP_AVOIDANCE_TURNING;
    ga->target_heading_rad = fw_wrap_angle(sense->heading_rad + theta_g);
    ga->turn_started_ms = sense->now_ms;
    ga->turns++;
}

bool gap_avoidance_step(gap_avoidance_t *ga, const gap_avoidance_config_t *cfg,
                        const target_reaching_config_t *reach,
                        const diff_drive_config_t *drive, const fw_rng_t *rng,
                        const gap_sensing_t *sense, body_twist_t cmd,
                        body_twist_t *out)
{
    if (ga->phase == GAP_AVOIDANCE_IDLE) {
        const bool gap_ahead = cmd.v_mps >= 0.0f ? sense->gap_front : sense->gap_back;
        if (!gap_ahead) {
            *out = cmd;
            return false;
        }
        start_turn(ga, cfg, rng, sense);
    }

    float error = fw_wrap_angle(ga->target_heading_rad - sense->heading_rad);
    const bool timed_out = (uint32_t)(sense->now_ms - ga->turn_started_ms) >= cfg->turn_timeout_ms;
    if (fw_absf(error) <= cfg->heading_tolerance_rad || timed_out) {
        if (!sense->gap_front) { /* line 9: clear ahead, move on */
            ga->phase = GAP_AVOIDANCE_IDLE;
            *out = cmd;
            return false;
        }
        start_turn(ga, cfg, rng, sense); /* lines 5–8: still facing the gap */
        error = fw_wrap_angle(ga->target_heading_rad - sense->heading_rad);
    }

    *out = target_reaching_twist(reach, drive, 0.0f, 0.0f, error); /* line 7 */
    return true;
}
