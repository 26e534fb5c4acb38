/* The 13-bit Q-learning state of Table 5.1 (readings in q_state.h). */
#include "perception/q_state.h"

#include <math.h>

#include "perception/ir.h"
#include "util/fw_math.h"

q_state_config_t q_state_default_config(void)
{
    return (q_state_config_t){
        .dirt_min = 0.5f,              /* not in the thesis: most of the cone is dirt (q_state.h) */
        .obstacle_within_m = 0.46f,    /* Table 4.2: R_avoid, where Alg. 4 starts steering */
        .range_m = HAL_RADIO_RANGE_M,  /* Table 3.1: radio range, "reachable" (Eq. 5.1) */
    };
}

q_state_dir_t q_state_ir_sector(unsigned i)
{
    /* Geometric order of the 90° sectors, CCW from ahead: front, left, back, right. */
    static const q_state_dir_t by_quadrant[4] = { Q_STATE_FRONT, Q_STATE_LEFT, Q_STATE_BACK,
                                                  Q_STATE_RIGHT };
    const float bearing_rad = hal_ir_bearing_rad(i % HAL_IR_COUNT);  /* [0, 2π) */
    /* sectors are ±45° about their axis; with 12 rays no ray lies on an edge */
    const unsigned quadrant = (unsigned)((bearing_rad + 0.5f * FW_HALF_PI) / FW_HALF_PI) % 4u;
    return by_quadrant[quadrant];
}

static unsigned reachable_neighbours(const q_state_config_t *cfg, const sense_t *s,
                                     const neighbours_t *nb)
{
    unsigned n = 0u;
    const uint8_t count = nb->count <= NEIGHBOURS_MAX ? nb->count : (uint8_t)NEIGHBOURS_MAX;
    for (uint8_t i = 0; i < count; ++i) {
        const float dx = nb->n[i].x_m - s->position.x_m;
        const float dy = nb->n[i].y_m - s->position.y_m;
        if (dx * dx + dy * dy <= cfg->range_m * cfg->range_m) {
            n++;
        }
    }
    return n;
}

uint16_t q_state_encode(const q_state_config_t *cfg, const sense_t *s, const neighbours_t *nb,
                        bool held)
{
    /* Table 5.1's camera order against the HAL's (Fig. 3.5: front, left, back, right). */
    static const hal_dirt_camera_t camera[Q_STATE_DIR_COUNT] = {
        [Q_STATE_FRONT] = HAL_DIRT_FRONT, [Q_STATE_LEFT] = HAL_DIRT_LEFT,
        [Q_STATE_RIGHT] = HAL_DIRT_RIGHT, [Q_STATE_BACK] = HAL_DIRT_BACK,
    };
    unsigned state = 0u;
    for (unsigned d = 0; d < (unsigned)Q_STATE_DIR_COUNT; ++d) {
        if (s->dirt[camera[d]] > cfg->dirt_min) {
            state |= 1u << ((unsigned)Q_STATE_DIRT_FRONT + d);
        }
    }
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) {
        /* proximity 0 is "nothing within range" (hal.h), whatever the threshold */
        if (s->ir[i] > 0.0f && ir_distance_m(s->ir[i]) < cfg->obstacle_within_m) {
            state |= 1u << ((unsigned)Q_STATE_OBSTACLE_FRONT + (unsigned)q_state_ir_sector(i));
        }
    }
    if (s->gap[HAL_GAP_FRONT]) {
        state |= 1u << (unsigned)Q_STATE_GAP_FRONT;
    }
    if (s->gap[HAL_GAP_BACK]) {
        state |= 1u << (unsigned)Q_STATE_GAP_BACK;
    }
    if (held || s->gripper == HAL_GRIPPER_CONNECTED) {
        state |= 1u << (unsigned)Q_STATE_CONNECTED;
    }
    unsigned n = reachable_neighbours(cfg, s, nb);
    if (n > Q_STATE_NEIGHBOURS_MANY) {
        n = Q_STATE_NEIGHBOURS_MANY; /* Table 5.1: "> 2" */
    }
    state |= (n & Q_STATE_NEIGHBOURS_MASK) << (unsigned)Q_STATE_NEIGHBOURS;
    return (uint16_t)state;
}
