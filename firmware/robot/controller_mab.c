/* The MAB controller: bandit scores and group decisions on the robot (see
 * controller_mab.h). */
#include "robot/controller_mab.h"

#include "hh/hh_random.h"
#include "robot/group_radio.h"
#include "robot/telemetry.h"
#include "swarmhh/proto/frame.h"

ctrl_mab_config_t ctrl_mab_default_config(void)
{
    ctrl_mab_config_t cfg = {
        .bandit = hh_bandit_default_config(),
        .decision = hh_decision_default_config(),
        .reward_scale_mps = 0.5f, /* V_max, Table 3.1 */
    };
    return cfg;
}

bhv_id_t ctrl_mab_init(ctrl_mab_t *c, const ctrl_mab_config_t *cfg, const hal_t *hal, const bhv_set_t *set)
{
    hh_bandit_init(&c->bandit, &cfg->bandit, set->count, hal_random_u32(hal));
    hh_decision_init(&c->decision, &cfg->decision, hal_robot_id(hal));
    c->weight = 0.0f;
    c->pending = false;
    c->pending_id = set->ids[0];
    c->rx_refused = 0u;
    c->tx_failed = 0u;
    c->decisions = 0u;
    const uint8_t arm = hh_bandit_select(&c->bandit, cfg->decision.select, hal_random_u32(hal));
    return set->ids[arm];
}

void ctrl_mab_interval_end(ctrl_mab_t *c, const ctrl_mab_config_t *cfg, const hal_t *hal, const bhv_set_t *set,
                           bhv_id_t ran, float f_mps, bool locked, uint32_t now_ms)
{
    const int arm = bhv_set_index_of(set, ran);
    const float f = f_mps / cfg->reward_scale_mps;
    if (arm >= 0) {
        hh_bandit_update(&c->bandit, &cfg->bandit, (uint8_t)arm, f); /* Eq. 4.1-4.3 */
    }
    c->weight += f;
    if (!locked) {
        hh_decision_start(&c->decision, &c->bandit, c->weight, now_ms, hal_random_u32(hal));
    }
}

static void receive(ctrl_mab_t *c, const hal_t *hal, const bhv_set_t *set, uint32_t now_ms)
{
    uint8_t buf[HAL_RADIO_FRAME_MAX];
    size_t len;
    while ((len = hal_radio_receive(hal, HAL_RADIO_HH, buf, sizeof buf)) > 0u) {
        hh_msg_t m;
        if (!group_radio_decode(buf, len, set, &m)) {
            c->rx_refused++;
            continue;
        }
        hh_decision_receive(&c->decision, &c->bandit, &m, now_ms, hal_random_u32(hal));
    }
}

static void transmit(ctrl_mab_t *c, const hal_t *hal, const bhv_set_t *set, uint16_t *tx_sequence)
{
    hh_msg_t m;
    while (hh_decision_pop(&c->decision, &m)) {
        uint8_t frame[PROTO_FRAME_MAX];
        size_t len = 0u;
        if (!group_radio_encode(&m, set, hal_robot_id(hal), (*tx_sequence)++, frame, sizeof frame, &len) ||
            hal_radio_send(hal, HAL_RADIO_HH, frame, len) != HAL_OK) {
            c->tx_failed++;
        }
    }
}

bool ctrl_mab_step(ctrl_mab_t *c, const ctrl_mab_config_t *cfg, const hal_t *hal, const bhv_set_t *set,
                   bool locked, uint32_t now_ms, uint16_t *tx_sequence, bhv_id_t *next)
{
    receive(c, hal, set, now_ms);
    hh_decision_tick(&c->decision, &c->bandit, now_ms, hal_random_u32(hal));
    transmit(c, hal, set, tx_sequence);

    hh_decision_result_t r;
    if (hh_decision_take(&c->decision, &r) && r.heuristic < set->count) {
        c->decisions++;
        c->pending = true;
        c->pending_id = set->ids[r.heuristic];
        telemetry_group_decision(hal, now_ms, c->pending_id, (uint8_t)cfg->decision.decide, (uint8_t)r.how,
                                 r.rounds, r.consensus_ms);
    }
    if (c->pending && !locked) {
        c->pending = false;
        *next = c->pending_id;
        return true;
    }
    return false;
}
