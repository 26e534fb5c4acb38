/* Eq. 3.4 accumulated per heuristic interval, with L_t read as reward.h
 * says (GPS steps, odometry, or odometry checked by GPS). */
#include "robot/reward.h"

#include <math.h>

reward_config_t reward_default_config(void)
{
    reward_config_t cfg = {
        .interval_ms = 40000u,             /* Table 4.2: T = 40 s */
        .cleaned_m2_per_m = HAL_CLEAN_RATE_MAX_M2PS / HAL_V_MAX_MPS, /* Table 3.1: max cleaning speed / V_max */
        .motion = REWARD_MOTION_ODOMETRY_GPS, /* reward.h: odometry, bounded by GPS over 1 s */
        .max_step_m = 0.5f,                /* 20× what V_max covers in a 50 ms tick */
        .check_updates = 20u,              /* not in the thesis: 1 s at the 20 Hz control tick */
        .check_slack_m = 0.03f,            /* not in the thesis: ~2σ of two 1 cm fixes' difference */
        .credit_min_ms = 5000u,            /* not in the thesis: an eighth of T */
    };
    return cfg;
}

void reward_init(reward_t *r, uint32_t now_ms)
{
    r->has_last = false;
    r->last_position = (hal_position_t){ 0.0f, 0.0f };
    r->last_ms = now_ms;
    r->sent_speed_mps = 0.0f;
    for (uint32_t i = 0; i <= REWARD_CHECK_MAX; ++i) {
        r->track[i] = (reward_track_t){ .position = { 0.0f, 0.0f }, .odometry_m = 0.0f };
    }
    r->track_head = 0u;
    r->track_count = 0u;
    r->interval_start_ms = now_ms;
    r->interval = 0;
    r->sum_ld_m = 0.0f;
    r->credit_start_ld_m = 0.0f;
    r->credit_start_ms = 0u;
}

void reward_heuristic_switched(reward_t *r, uint32_t now_ms)
{
    r->credit_start_ld_m = r->sum_ld_m;
    r->credit_start_ms = now_ms;
}

/* Eq. 3.4's f for the heuristic running at the interval's end: over the
 * part of the interval since it started, when that was within the interval
 * and at least credit_min_ms. Its Σ L·D is recovered from f over T (not
 * over the interval's exact length): the runs' recorded fingerprints rest
 * on this arithmetic. */
static float credited_f_mps(const reward_t *r, const reward_config_t *cfg, const reward_interval_t *done)
{
    const uint32_t since_ms = (uint32_t)(done->end_ms - r->credit_start_ms);
    const uint32_t interval_ms = cfg->interval_ms;
    /* at most an eighth of the interval: a 1 s iteration credits a switch 150 ms in */
    const uint32_t min_ms = cfg->credit_min_ms < interval_ms / 8u ? cfg->credit_min_ms : interval_ms / 8u;
    if (r->credit_start_ms == 0u || since_ms >= interval_ms || since_ms < min_ms) {
        return done->f_mps;
    }
    const float total_ld_m = done->f_mps * (float)interval_ms * 0.001f;
    const float mine_ld_m = total_ld_m - r->credit_start_ld_m;
    return mine_ld_m > 0.0f ? mine_ld_m / ((float)since_ms * 0.001f) : 0.0f;
}

/* |v| the motors drive at for wheel command `w`: they clamp each wheel to
 * HAL_WHEEL_MAX_RADPS (hal.h), then v = R (l + r) / 2 (inverse of Eq. 3.1,
 * 3.2, with the robot's facts). */
static float sent_speed_mps(wheel_speeds_t w)
{
    const float lim = HAL_WHEEL_MAX_RADPS;
    const float l = w.left_radps > lim ? lim : (w.left_radps < -lim ? -lim : w.left_radps);
    const float rr = w.right_radps > lim ? lim : (w.right_radps < -lim ? -lim : w.right_radps);
    return fabsf(HAL_WHEEL_RADIUS_M * (l + rr) * 0.5f);
}

/* The ODOMETRY_GPS reading: record this tick's fix and odometry, then scale
 * the odometry by what GPS confirms over the last check_updates ticks. */
static float checked_odometry_m(reward_t *r, const reward_config_t *cfg, const sense_t *s, float odometry_m)
{
    const uint32_t ring = REWARD_CHECK_MAX + 1u;
    r->track_head = (r->track_head + 1u) % ring;
    r->track[r->track_head] = (reward_track_t){ .position = s->position, .odometry_m = odometry_m };
    if (r->track_count < ring) {
        r->track_count++;
    }
    uint32_t window = cfg->check_updates < 1u ? 1u : cfg->check_updates;
    if (window > REWARD_CHECK_MAX) {
        window = REWARD_CHECK_MAX;
    }
    if (window > r->track_count - 1u) {
        window = r->track_count - 1u; /* the first ticks: what there is */
    }
    float path_m = 0.0f;
    for (uint32_t k = 0; k < window; ++k) {
        path_m += r->track[(r->track_head + ring - k) % ring].odometry_m;
    }
    if (odometry_m <= 0.0f || path_m <= 0.0f) {
        return 0.0f;
    }
    const hal_position_t from = r->track[(r->track_head + ring - window) % ring].position;
    const float dx = s->position.x_m - from.x_m;
    const float dy = s->position.y_m - from.y_m;
    const float confirmed_m = sqrtf(dx * dx + dy * dy) + cfg->check_slack_m;
    return confirmed_m >= path_m ? odometry_m : odometry_m * (confirmed_m / path_m);
}

bool reward_update(reward_t *r, const reward_config_t *cfg, const sense_t *s, wheel_speeds_t sent,
                   reward_interval_t *done)
{
    if (cfg->motion == REWARD_MOTION_GPS_STEP) {
        /* The old reading's arithmetic, unchanged: its runs are fingerprinted. */
        if (r->has_last) {
            const float dx = s->position.x_m - r->last_position.x_m;
            const float dy = s->position.y_m - r->last_position.y_m;
            const float l_m = sqrtf(dx * dx + dy * dy);
            if (l_m <= cfg->max_step_m) {
                const float d = sense_total_dirt(s) / (float)HAL_DIRT_COUNT; /* D_t */
                r->sum_ld_m += l_m * d;
            }
        }
    } else {
        /* The wheels' last command drove the robot since the last update. */
        const float odometry_m = r->has_last ? r->sent_speed_mps * (float)(uint32_t)(s->now_ms - r->last_ms) * 0.001f
                                             : 0.0f;
        const float l_m = cfg->motion == REWARD_MOTION_ODOMETRY ? odometry_m : checked_odometry_m(r, cfg, s, odometry_m);
        if (l_m > 0.0f) {
            const float d = sense_total_dirt(s) / (float)HAL_DIRT_COUNT; /* D_t */
            r->sum_ld_m += l_m * d;
        }
    }
    r->last_position = s->position;
    r->last_ms = s->now_ms;
    r->sent_speed_mps = sent_speed_mps(sent);
    r->has_last = true;

    const uint32_t elapsed_ms = (uint32_t)(s->now_ms - r->interval_start_ms);
    if (elapsed_ms < cfg->interval_ms) {
        return false;
    }
    done->interval = r->interval;
    done->end_ms = s->now_ms;
    done->f_mps = r->sum_ld_m / ((float)elapsed_ms * 0.001f);
    done->cleaned_m2 = r->sum_ld_m * cfg->cleaned_m2_per_m;
    done->credited_f_mps = credited_f_mps(r, cfg, done);
    r->interval++;
    r->interval_start_ms = s->now_ms;
    r->sum_ld_m = 0.0f;
    r->credit_start_ld_m = 0.0f;
    r->credit_start_ms = 0u;
    return true;
}
