/* Docking and the LED handshake (docking.h): approach with Eq. 3.3, align,
 * creep, connect only to green (§5.4.2 rules 5–7). */
#include "behaviours/docking.h"
#include "perception/ir.h"

#include <math.h>

#include "behaviours/collision_avoidance.h"
#include "util/fw_math.h"

docking_config_t docking_default_config(void)
{
    docking_config_t cfg = {
        /* Not in the thesis. The gripper holds a partner whose centre is
         * 0.55–0.75 m ahead (two body radii, HAL_BODY_RADIUS_M, less
         * HAL_GRIPPER_MIN_GAP_M's 5 cm, up to HAL_GRIPPER_REACH_M beyond
         * touching); the creep connects as soon as the partner is within
         * reach, so lines end up spaced ~0.745 m (full reach less 5 mm):
         * more than a gap's 0.67 m (§3.3), so two neighbours in a line are
         * never over one gap together. */
        .d_dock_m = 0.745f,
        /* The approach point sits one gripper reach beyond the docking point:
         * out of reach, so the creep starts aligned. */
        .approach_extra_m = HAL_GRIPPER_REACH_M,
        /* Within the gripper's lateral tolerance (HAL_GRIPPER_ALIGN_RAD,
         * ±0.2 rad, at 0.75 m is ±0.15 m) with room for the creep's own
         * correction. */
        .approach_tol_m = 0.05f,
        .align_tol_rad = 0.05f,
        /* 2.5 mm per 20 Hz tick: the weld closes within a few mm of full
         * reach. */
        .creep_v_mps = 0.05f,
        /* Centres this near, the bodies touch: with no connection by then
         * there is nothing to hold. */
        .creep_min_m = 2.0f * HAL_BODY_RADIUS_M,
        /* A 4 m approach at V_max takes 8 s; a partner waited for may take
         * its own attempt. 60 s bounds the wait for one that fell or left. */
        .timeout_ms = 60000u,
        /* The approach point 5 cm nearer at least every 20 s (at the 0.15
         * m/s of the last stretch that is 3 m), or the way is blocked. */
        .progress_m = 0.05f,
        .stuck_ms = 20000u,
    };
    return cfg;
}

void docking_start(docking_t *d, const sense_t *s, float partner_x_m, float partner_y_m,
                   float heading_rad)
{
    d->phase = DOCKING_APPROACH;
    d->start_ms = s->now_ms;
    d->waits = 0u;
    d->hold = false;
    d->best_m = 1e9f;
    d->best_ms = s->now_ms;
    docking_retarget(d, partner_x_m, partner_y_m, heading_rad);
}

void docking_retarget(docking_t *d, float partner_x_m, float partner_y_m, float heading_rad)
{
    d->partner_x_m = partner_x_m;
    d->partner_y_m = partner_y_m;
    d->heading_rad = heading_rad;
}

/* World offset (dx, dy) into the body frame. */
static void to_body(const sense_t *s, float dx, float dy, float *bx, float *by)
{
    const float c = cosf(s->heading_rad), sn = sinf(s->heading_rad);
    *bx = c * dx + sn * dy;
    *by = -sn * dx + c * dy;
}

bool docking_turn_to(const target_reaching_config_t *reach, const diff_drive_config_t *drive,
                     const sense_t *s, float heading_rad, float tol_rad, body_twist_t *cmd)
{
    const float err = fw_wrap_angle(heading_rad - s->heading_rad);
    *cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
    if (fw_absf(err) < tol_rad) {
        return true;
    }
    *cmd = target_reaching_twist(reach, drive, 0.0f, 0.0f, err); /* Eq. 3.3, angular case */
    return false;
}

docking_phase_t docking_step(docking_t *d, const docking_config_t *cfg,
                             const target_reaching_config_t *reach,
                             const diff_drive_config_t *drive, const sense_t *s,
                             body_twist_t *cmd, bhv_gripper_cmd_t *gripper)
{
    *cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
    if (d->phase == DOCKING_DONE || d->phase == DOCKING_FAILED) {
        return d->phase;
    }
    if ((uint32_t)(s->now_ms - d->start_ms) >= cfg->timeout_ms) {
        d->phase = DOCKING_FAILED;
        return d->phase;
    }
    const float ux = cosf(d->heading_rad), uy = sinf(d->heading_rad);
    const float back = cfg->d_dock_m + cfg->approach_extra_m;
    const float ax = d->partner_x_m - back * ux, ay = d->partner_y_m - back * uy;
    float bx, by;
    if (d->phase != DOCKING_APPROACH) {
        d->best_m = 1e9f; /* progress is measured afresh on the next approach */
        d->best_ms = s->now_ms;
    }
    if (d->phase == DOCKING_APPROACH) {
        to_body(s, ax - s->position.x_m, ay - s->position.y_m, &bx, &by);
        const float dist = sqrtf(bx * bx + by * by);
        if (dist < d->best_m - cfg->progress_m) {
            d->best_m = dist;
            d->best_ms = s->now_ms;
        } else if ((uint32_t)(s->now_ms - d->best_ms) >= cfg->stuck_ms) {
            d->phase = DOCKING_FAILED; /* blocked on the way (a pillar, a knot of robots) */
            return d->phase;
        }
        if (dist >= cfg->approach_tol_m) {
            *cmd = target_reaching_point(reach, drive, bx, by); /* Eq. 3.3 */
            return d->phase;
        }
        d->phase = DOCKING_ALIGN;
    }
    if (d->phase == DOCKING_ALIGN) {
        to_body(s, ax - s->position.x_m, ay - s->position.y_m, &bx, &by);
        if (sqrtf(bx * bx + by * by) >= 2.0f * cfg->approach_tol_m) {
            d->phase = DOCKING_APPROACH; /* pushed off the approach point */
            return d->phase;
        }
        if (!docking_turn_to(reach, drive, s, d->heading_rad, cfg->align_tol_rad, cmd)) {
            return d->phase;
        }
        d->phase = DOCKING_CREEP;
    }
    /* DOCKING_CREEP: rule 7, connect only to green. Off the docking line
     * (the partner point moved, or we were pushed): approach again. */
    to_body(s, d->partner_x_m - s->position.x_m, d->partner_y_m - s->position.y_m, &bx, &by);
    if (fw_absf(by) > 2.0f * cfg->approach_tol_m || bx > back + 2.0f * cfg->approach_tol_m ||
        fw_absf(fw_wrap_angle(d->heading_rad - s->heading_rad)) > 4.0f * cfg->align_tol_rad) {
        d->phase = DOCKING_APPROACH;
        return d->phase;
    }
    if (d->hold) {
        d->waits++;
        return d->phase;
    }
    if (s->gripper_camera == HAL_LED_GREEN) {
        /* Connect and count ourselves docked: the gripper sees green at
         * its latch, and a refusal (the robot ahead holds us, face to face)
         * shows in the next snapshot as an open gripper, which the line
         * machinery treats as a partner lost. */
        if (s->gripper != HAL_GRIPPER_CONNECTED) {
            *gripper = BHV_GRIPPER_CONNECT;
        }
        d->phase = DOCKING_DONE;
        return d->phase;
    }
    const float dist = sqrtf(bx * bx + by * by);
    if (s->gripper_camera != HAL_LED_OFF) {
        d->waits++; /* in reach, not green yet: wait, standing */
        return d->phase;
    }
    if (dist < cfg->creep_min_m) {
        d->phase = DOCKING_FAILED; /* at the partner and nothing to hold */
        return d->phase;
    }
    /* Straight at the partner; Eq. 3.3 steers, the creep speed caps. */
    *cmd = target_reaching_point(reach, drive, bx, by);
    cmd->v_mps = fw_clampf(cmd->v_mps, 0.0f, cfg->creep_v_mps);
    return d->phase;
}

body_twist_t docking_gentle(const sense_t *s, body_twist_t cmd, float v_cap_mps, float clear_m)
{
    cmd.v_mps = fw_clampf(cmd.v_mps, -v_cap_mps, v_cap_mps);
    const bool forward = cmd.v_mps >= 0.0f;
    const obstacle_t ob = collision_avoidance_nearest(s->ir, forward);
    const float off = fw_absf(fw_wrap_angle(ob.bearing_rad - (forward ? 0.0f : FW_PI)));
    if (ob.seen && ob.distance_m < clear_m && off <= 2.0f * HAL_IR_SPACING_RAD + IR_SECTOR_EPS_RAD) {
        cmd.v_mps = 0.0f;
    }
    return cmd;
}

float docking_to_approach_m(const docking_t *d, const docking_config_t *cfg, const sense_t *s)
{
    const float back = cfg->d_dock_m + cfg->approach_extra_m;
    const float dx = d->partner_x_m - back * cosf(d->heading_rad) - s->position.x_m;
    const float dy = d->partner_y_m - back * sinf(d->heading_rad) - s->position.y_m;
    return sqrtf(dx * dx + dy * dy);
}

void docking_signal(bhv_output_t *out, bool docked)
{
    bhv_out_led(out, docked ? HAL_LED_GREEN : HAL_LED_RED); /* §5.4.2 rule 6 */
}

void docking_release(bhv_output_t *out, const sense_t *s)
{
    if (s->gripper == HAL_GRIPPER_CONNECTED) {
        out->gripper = BHV_GRIPPER_RELEASE;
    }
    bhv_out_led(out, HAL_LED_OFF);
}
