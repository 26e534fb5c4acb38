/* The robot's control tick: sensor snapshot → heuristic → gap avoidance
 * (Alg. 5) → collision avoidance (Alg. 4) → wheel speeds (Eq. 3.1, 3.2) →
 * motors; then the reward of Eq. 3.4 and telemetry of what the robot is
 * doing, which is all the simulator may show of its mind (DESIGN.md 8). */
#include "robot/robot.h"

#include "swarmhh/proto/frame.h"
#include "robot/telemetry.h"

robot_config_t robot_default_config(void)
{
    robot_config_t cfg = {
        .drive = diff_drive_default_config(),
        .reach = target_reaching_default_config(),
        .avoid = collision_avoidance_default_config(),
        .gap = gap_avoidance_default_config(),
        .bhv = bhv_default_config(),
        .reward = reward_default_config(),
        .controller = ROBOT_CTRL_FIXED,
        .heuristic = BHV_EXPLORING,
        .set = bhv_set_table_7_1(),
        .mab = ctrl_mab_default_config(),
        .q = ctrl_q_default_config(),
        .collision_avoidance = true,
        .gap_avoidance = true,
        .control_period_ms = 50u, /* 20 Hz control */
        /* Not in the thesis: 4 Hz keeps a flock's picture of itself within
         * 0.125 m at V_max, at ~140 B/s of the radio per robot. */
        .beacon_period_ms = 250u,
        .neighbour_max_age_ms = 1000u, /* four missed beacons */
    };
    return cfg;
}

static bhv_ctx_t make_ctx(const robot_t *robot, const sense_t *s)
{
    const bhv_ctx_t ctx = { .sense = s,
                            .neighbours = &robot->neighbours,
                            .drive = &robot->cfg.drive,
                            .reach = &robot->cfg.reach,
                            .inbox = &robot->inbox,
                            .rng = &robot->rng,
                            .robot_id = hal_robot_id(robot->hal),
                            .heuristic = -1, /* set per call by the registry */
                            .action = robot->action };
    return ctx;
}

/* The gripper and LED a behaviour asked for (bhv.h): the one place they
 * reach the HAL. A refused connect shows in the next snapshot. */
static void apply_actuators(robot_t *robot, const bhv_output_t *out)
{
    if (out->gripper == BHV_GRIPPER_CONNECT) {
        if (hal_gripper_connect(robot->hal) != HAL_OK) {
            robot->gripper_refused++;
        }
    } else if (out->gripper == BHV_GRIPPER_RELEASE) {
        hal_gripper_disconnect(robot->hal);
    }
    if (out->led_set) {
        hal_led_set(robot->hal, out->led);
    }
}

/* Leave the running heuristic and apply what it releases. */
static void exit_heuristic(robot_t *robot, const bhv_ctx_t *ctx)
{
    /* The gripper as it is now, not as the tick's snapshot saw it: a switch
     * at an interval's end comes after this tick's step, which may have just
     * connected (docking ends with the connect command); an exit that read
     * "open" would leave the robot welded to its partner. */
    sense_t now = *ctx->sense;
    now.gripper = hal_gripper_state(robot->hal);
    bhv_ctx_t c = *ctx;
    c.sense = &now;
    bhv_output_t out;
    bhv_exit(&robot->bhv, &robot->cfg.bhv, &c, &out);
    apply_actuators(robot, &out);
}

/* The next frame waiting on `channel` that passes every check, decoded:
 * the one receive path of both channels. With a swarm key a frame must be
 * v2 with a valid MAC and fresh in its sender's window, all checked before
 * its payload is decoded (proto_frame_open); its counter is then recorded.
 * Every frame refused is counted by reason (DESIGN.md 7: no other side
 * effect). False when the queue is empty. */
static bool receive_frame(robot_t *robot, hal_radio_channel_t channel, proto_frame_header_t *hdr, proto_msg_t *msg)
{
    uint8_t buf[HAL_RADIO_FRAME_MAX];
    size_t len;
    while ((len = hal_radio_receive(robot->hal, channel, buf, sizeof buf)) > 0u) {
        uint32_t counter = 0u;
        const proto_frame_status_t status =
            proto_frame_open(buf, len, robot->radio_auth ? &robot->radio_key : NULL,
                             robot->radio_auth ? &robot->replay : NULL, hdr, msg, &counter);
        if (status != PROTO_FRAME_OK) {
            robot->rx_rejected++;
            robot->rx_refused_by[status]++;
            continue;
        }
        if (robot->radio_auth) {
            proto_replay_accept(&robot->replay, hdr->sender_id, counter);
        }
        return true;
    }
    return false;
}

/* Everything waiting on the control channel: beacons go to the neighbour
 * table, control messages to the heuristic's inbox. */
static void receive_control(robot_t *robot, uint32_t now_ms)
{
    robot->inbox.count = 0u; /* last tick's messages were the heuristic's to read */
    proto_frame_header_t hdr;
    proto_msg_t msg;
    while (receive_frame(robot, HAL_RADIO_CONTROL, &hdr, &msg)) {
        if (hdr.type == PROTO_TYPE_BEACON) {
            const neighbour_t n = { .id = hdr.sender_id,
                                    .heuristic = msg.beacon.heuristic,
                                    .state = msg.beacon.state,
                                    .x_m = msg.beacon.x_m,
                                    .y_m = msg.beacon.y_m,
                                    .heading_rad = msg.beacon.heading_rad,
                                    .heard_ms = now_ms };
            neighbours_heard(&robot->neighbours, &n, now_ms);
        } else if (hdr.type == PROTO_TYPE_CONTROL) {
            /* For the running heuristic (the organism's move and stop). */
            if (robot->inbox.count >= BHV_INBOX_MAX) {
                robot->inbox.dropped++;
                continue;
            }
            robot->inbox.msg[robot->inbox.count++] = (bhv_control_msg_t){
                .sender_id = hdr.sender_id,
                .start = msg.control.start != 0,
                .control_state = msg.control.control_state,
                .direction = msg.control.direction,
                .recipient = (uint16_t)msg.control.recipient,
            };
        }
    }
    neighbours_expire(&robot->neighbours, now_ms, robot->cfg.neighbour_max_age_ms);
}

/* Frame `msg` of `type` from this robot with its next frame counter (v2
 * with a swarm key, else v1 with its low 16 bits as the sequence) and
 * queue it on `channel`. A number is used up even if the frame is not sent. */
static hal_status_t send_frame(robot_t *robot, hal_radio_channel_t channel, proto_type_t type, const void *msg)
{
    const uint32_t counter = robot->tx_counter++;
    const proto_frame_header_t hdr = proto_frame_header_for(type, hal_robot_id(robot->hal), (uint16_t)counter);
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    const proto_frame_status_t status =
        robot->radio_auth ? proto_frame_encode_auth(&hdr, counter, &robot->radio_key, msg, frame, sizeof frame, &len)
                          : proto_frame_encode(&hdr, msg, frame, sizeof frame, &len);
    if (status != PROTO_FRAME_OK) {
        return HAL_ERR_INVALID;
    }
    if (robot->radio_auth) {
        /* Its own counters are in its window too: the radio never brings a
         * robot its own frames, so one that arrives is a replay (an
         * outsider's recording), refused like anyone's. */
        proto_replay_accept(&robot->replay, hdr.sender_id, counter);
    }
    return hal_radio_send(robot->hal, channel, frame, len);
}

/* A heuristic's control message (Table 3.2), now. */
static void send_control(robot_t *robot, const bhv_control_msg_t *m)
{
    const swarmhh_radio_control_t c = { .sender_id = (int16_t)hal_robot_id(robot->hal),
                                        .start = m->start ? 1 : 0,
                                        .control_state = m->control_state,
                                        .direction = m->direction,
                                        .recipient = (int16_t)m->recipient };
    (void)send_frame(robot, HAL_RADIO_CONTROL, PROTO_TYPE_CONTROL, &c); /* a full queue drops it */
}

static void send_beacon(robot_t *robot, const sense_t *s, int8_t state)
{
    if (robot->beacon_sent && (uint32_t)(s->now_ms - robot->last_beacon_ms) < robot->cfg.beacon_period_ms) {
        return;
    }
    const uint16_t id = hal_robot_id(robot->hal);
    swarmhh_radio_beacon_t b = { .sender_id = (int16_t)id,
                                 .heuristic = (int8_t)robot->bhv.id,
                                 .state = state,
                                 .x_m = s->position.x_m,
                                 .y_m = s->position.y_m,
                                 .heading_rad = s->heading_rad };
    (void)send_frame(robot, HAL_RADIO_CONTROL, PROTO_TYPE_BEACON, &b); /* a full queue drops it */
    robot->last_beacon_ms = s->now_ms;
    robot->beacon_sent = true;
}

/* The controller's radio port: its messages go out on the hyper-heuristic
 * channel, numbered with the robot's frames. */
static hal_status_t send_hh(void *owner, proto_type_t type, const proto_msg_t *msg)
{
    return send_frame((robot_t *)owner, HAL_RADIO_HH, type, msg);
}

/* ... and what it hears there, verified here, centrally (receive_frame). */
static bool receive_hh(void *owner, proto_frame_header_t *hdr, proto_msg_t *msg)
{
    return receive_frame((robot_t *)owner, HAL_RADIO_HH, hdr, msg);
}

/* What the controller sees of this robot (controller/controller.h). */
static ctrl_env_t make_ctrl_env(robot_t *robot, const sense_t *s)
{
    const ctrl_env_t env = { .hal = robot->hal,
                             .radio = { .owner = robot, .send = send_hh, .receive = receive_hh },
                             .heuristic = robot->cfg.heuristic,
                             .set = &robot->cfg.set,
                             .mab = &robot->cfg.mab,
                             .q = &robot->cfg.q,
                             .sense = s,
                             .neighbours = &robot->neighbours,
                             .organism = bhv_organism(&robot->bhv),
                             .engaged = bhv_engaged(&robot->bhv),
                             .gap_age_ms = robot->gap_sensed ? (uint32_t)(s->now_ms - robot->gap_sensed_ms)
                                                             : UINT32_MAX,
                             .storage = robot->storage };
    return env;
}

/* Apply heuristic `next` (a no-op if it runs already). */
static void switch_to(robot_t *robot, bhv_id_t next, const bhv_ctx_t *ctx, uint32_t now_ms)
{
    if (next == robot->bhv.id) {
        return;
    }
    exit_heuristic(robot, ctx);
    (void)bhv_enter(&robot->bhv, next, &robot->cfg.bhv, ctx); /* implemented: checked at init */
    reward_heuristic_switched(&robot->reward, now_ms);
    robot->locked_reported = bhv_locked(&robot->bhv);
    telemetry_heuristic(robot->hal, now_ms, robot->bhv.id, robot->locked_reported);
}

/* The controller's answer: its group decision reported, its heuristic applied. */
static void apply_answer(robot_t *robot, const ctrl_answer_t *a, const bhv_ctx_t *ctx, uint32_t now_ms)
{
    if (a->decided) {
        telemetry_group_decision(robot->hal, now_ms, &a->decision);
    }
    if (a->lead_changed) {
        telemetry_group_lead(robot->hal, now_ms, (uint8_t)robot->cfg.mab.decision.decide, a->leading);
    }
    if (a->iterated) {
        telemetry_q_iteration(robot->hal, now_ms, &robot->cfg.set, &a->iteration);
        if (a->transition) {
            telemetry_dqn_transition(robot->hal, now_ms, &a->iteration, a->model_sequence);
        }
    }
    if (a->updated) {
        telemetry_mab_update(robot->hal, now_ms, &robot->cfg.set, &a->update);
    }
    if (a->act) { /* the action primitive runs it from its next step on */
        robot->action = a->action < ACTION_COUNT ? a->action : (uint8_t)ACTION_STOP;
    }
    if (a->apply) {
        switch_to(robot, a->next, ctx, now_ms);
    }
}

size_t robot_policy_size(const robot_t *robot)
{
    return robot->ctrl.kind == ROBOT_CTRL_Q ? ctrl_q_policy_size(&robot->ctrl.state.q, &robot->cfg.set) : 0u;
}

hh_policy_status_t robot_policy_save(const robot_t *robot, uint8_t *buf, size_t cap, size_t *len_out)
{
    if (robot->ctrl.kind != ROBOT_CTRL_Q) {
        return HH_POLICY_ERR_ARG;
    }
    return ctrl_q_policy_save(&robot->ctrl.state.q, &robot->cfg.set, buf, cap, len_out);
}

hh_policy_status_t robot_policy_load(robot_t *robot, const uint8_t *blob, size_t len)
{
    if (robot->ctrl.kind != ROBOT_CTRL_Q) {
        return HH_POLICY_ERR_ARG;
    }
    return ctrl_q_policy_load(&robot->ctrl.state.q, &robot->cfg.set, blob, len);
}

/* The DQN controllers' learner, or NULL for any other controller. */
static const ctrl_dqn_learner_t *dqn_learner(const robot_t *robot)
{
    if (robot->ctrl.kind == ROBOT_CTRL_DQN) {
        return &robot->ctrl.state.dqn.learner;
    }
    if (robot->ctrl.kind == ROBOT_CTRL_DQN_ACTIONS) {
        return &robot->ctrl.state.dqn_actions.learner;
    }
    return NULL;
}

size_t robot_model_blob(const robot_t *robot, const uint8_t **blob)
{
    const ctrl_dqn_learner_t *l = dqn_learner(robot);
    *blob = NULL;
    if (l == NULL || !l->model.has_model) {
        return 0u;
    }
    const uint8_t *bytes = (const uint8_t *)l->model.buf[l->model.active];
    /* Accepted, so valid: its total_bytes (nn_blob.h, offset 12, little-endian) is its length. */
    const uint32_t total = (uint32_t)bytes[12] | (uint32_t)bytes[13] << 8 | (uint32_t)bytes[14] << 16 |
                           (uint32_t)bytes[15] << 24;
    *blob = bytes;
    return (size_t)total;
}

nn_blob_status_t robot_model_load(robot_t *robot, const uint8_t *blob, size_t len)
{
    ctrl_dqn_learner_t *l = (ctrl_dqn_learner_t *)dqn_learner(robot);
    if (l == NULL) {
        return NN_BLOB_ERR_ARG;
    }
    const nn_blob_status_t st = nn_model_offer(&l->model, blob, len);
    if (st == NN_BLOB_OK) {
        (void)nn_model_commit(&l->model);
    }
    return st;
}

const ctrl_dqn_counters_t *robot_dqn_counters(const robot_t *robot, const nn_model_t **model)
{
    const ctrl_dqn_learner_t *l = dqn_learner(robot);
    *model = l != NULL ? &l->model : NULL;
    return l != NULL ? &l->counters : NULL;
}

size_t robot_ctrl_storage_model_words(const robot_config_t *cfg)
{
    const bool dqn = cfg->controller == ROBOT_CTRL_DQN || cfg->controller == ROBOT_CTRL_DQN_ACTIONS;
    return dqn ? CTRL_DQN_STORAGE_WORDS : 0u;
}

size_t robot_q_storage_values(uint8_t k) { return HH_QTABLE_VALUES(k); }
size_t robot_q_storage_counts(void) { return HH_QTABLE_STATES; }

size_t robot_ctrl_storage_values(const robot_config_t *cfg)
{
    if (cfg->controller == ROBOT_CTRL_Q) {
        return robot_q_storage_values(cfg->set.count);
    }
    if (cfg->controller == ROBOT_CTRL_Q_ACTIONS) {
        return robot_q_storage_values((uint8_t)ACTION_COUNT);
    }
    return 0u;
}

size_t robot_ctrl_storage_counts(const robot_config_t *cfg)
{
    const bool table = cfg->controller == ROBOT_CTRL_Q || cfg->controller == ROBOT_CTRL_Q_ACTIONS;
    return table ? robot_q_storage_counts() : 0u;
}

bool robot_init(robot_t *robot, const hal_t *hal, const robot_config_t *cfg)
{
    return robot_init_with(robot, hal, cfg, NULL);
}

bool robot_init_with(robot_t *robot, const hal_t *hal, const robot_config_t *cfg, const ctrl_storage_t *storage)
{
    robot->hal = hal;
    robot->storage = storage != NULL ? *storage
                                     : (ctrl_storage_t){ .values = NULL, .values_len = 0u, .counts = NULL, .counts_len = 0u };
    robot->rng = fw_rng_from_hal(hal);
    robot->cfg = *cfg;
    robot->gripper_refused = 0u;
    gap_avoidance_init(&robot->gap);
    neighbours_init(&robot->neighbours);
    robot->inbox.count = 0u;
    robot->inbox.dropped = 0u;
    robot->tx_counter = 0u;
    robot->last_beacon_ms = 0u;
    robot->beacon_sent = false;
    robot->radio_auth = hal_radio_key(hal, robot->radio_key.bytes);
    proto_replay_init(&robot->replay);
    robot->rx_rejected = 0u;
    for (size_t i = 0; i < PROTO_FRAME_STATUS_COUNT; i++) {
        robot->rx_refused_by[i] = 0u;
    }
    robot->rx_reported = 0u;
    robot->ticks = 0u;
    robot->gap_sensed = false;
    robot->gap_sensed_ms = 0u;
    robot->locked_reported = false;
    robot->action = ACTION_STOP; /* until a controller over actions names one */
    robot->last_cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
    robot->last_interval = (reward_interval_t){ .interval = -1, .end_ms = 0u, .f_mps = 0.0f,
                                                  .credited_f_mps = 0.0f, .cleaned_m2 = 0.0f };

    sense_t s;
    sense_read(hal, &s);
    robot->bhv.id = BHV_COUNT; /* no heuristic yet: not in organism mode */
    const ctrl_env_t env = make_ctrl_env(robot, &s);
    if (!ctrl_valid(cfg->controller, &env)) {
        return false;
    }
    reward_init(&robot->reward, s.now_ms);
    const bhv_ctx_t ctx = make_ctx(robot, &s);
    bhv_id_t first;
    if (!ctrl_init(&robot->ctrl, cfg->controller, &env, &first) ||
        !bhv_enter(&robot->bhv, first, &robot->cfg.bhv, &ctx)) {
        return false;
    }
    telemetry_heuristic(hal, s.now_ms, robot->bhv.id, bhv_locked(&robot->bhv));
    return true;
}

void robot_step(robot_t *robot)
{
    const hal_t *hal = robot->hal;
    const robot_config_t *cfg = &robot->cfg;

    sense_t s;
    sense_read(hal, &s);
    receive_control(robot, s.now_ms);
    if (s.gap[HAL_GAP_FRONT] || s.gap[HAL_GAP_BACK]) {
        robot->gap_sensed = true;
        robot->gap_sensed_ms = s.now_ms;
    }

    bhv_ctx_t ctx = make_ctx(robot, &s);
    ctrl_env_t env = make_ctrl_env(robot, &s);
    ctrl_answer_t answer;
    ctrl_step(&robot->ctrl, &env, bhv_locked(&robot->bhv), s.now_ms, &answer);
    apply_answer(robot, &answer, &ctx, s.now_ms);
    ctx.action = robot->action; /* as the controller's step may just have named it */
    bhv_output_t out;
    bhv_step(&robot->bhv, &cfg->bhv, &ctx, &out);
    apply_actuators(robot, &out);
    if (out.send_control) {
        send_control(robot, &out.control);
    }
    if (out.beacon || ctrl_beacons(cfg->controller)) {
        send_beacon(robot, &s, out.beacon_state);
    }

    body_twist_t cmd = out.cmd;
    bool turning_off_gap = false;
    if (out.avoid_gaps && cfg->gap_avoidance) {
        const gap_sensing_t gs = {
            .gap_front = s.gap[HAL_GAP_FRONT],
            .gap_back = s.gap[HAL_GAP_BACK],
            .heading_rad = s.heading_rad,
            .now_ms = s.now_ms,
        };
        turning_off_gap = gap_avoidance_step(&robot->gap, &cfg->gap, &cfg->reach, &cfg->drive, &robot->rng,
                                             &gs, out.cmd, &cmd);
    }
    /* An on-the-spot gap turn is not disturbed by collision avoidance. */
    if (!turning_off_gap && out.avoid_collisions && cfg->collision_avoidance) {
        const obstacle_t nearest = collision_avoidance_nearest(s.ir, cmd.v_mps >= 0.0f);
        cmd = collision_avoidance_apply(&cfg->avoid, &cfg->drive, &nearest, cmd);
    }
    cmd = diff_drive_saturate(&cfg->drive, cmd);

    const wheel_speeds_t wheels = diff_drive_wheels_from_twist(&cfg->drive, cmd);
    hal_motor_set(hal, wheels.left_radps, wheels.right_radps);
    robot->last_cmd = cmd;
    robot->ticks++;

    reward_interval_t done;
    if (reward_update(&robot->reward, &cfg->reward, &s, wheels, &done)) {
        robot->last_interval = done;
        telemetry_interval_reward(hal, &done);
        env.organism = bhv_organism(&robot->bhv); /* after this tick's step: the state s' */
        env.engaged = bhv_engaged(&robot->bhv);
        /* A decision point (T, Table 4.2), with the reward credited to the
         * heuristic that ran; a locked heuristic (an organism over a gap) is
         * kept until it unlocks. */
        ctrl_interval_end(&robot->ctrl, &env, robot->bhv.id, done.credited_f_mps, bhv_locked(&robot->bhv),
                          s.now_ms, &answer);
        apply_answer(robot, &answer, &ctx, s.now_ms);
        robot->locked_reported = bhv_locked(&robot->bhv);
        telemetry_heuristic(hal, s.now_ms, robot->bhv.id, robot->locked_reported);
    } else if (bhv_locked(&robot->bhv) != robot->locked_reported) {
        /* The lock changed (an organism reached or left a gap): say so. */
        robot->locked_reported = bhv_locked(&robot->bhv);
        telemetry_heuristic(hal, s.now_ms, robot->bhv.id, robot->locked_reported);
    }
    if (robot->rx_rejected != robot->rx_reported) {
        /* Frames were refused this tick: the counts, for the host's metrics. */
        robot->rx_reported = robot->rx_rejected;
        telemetry_radio_rx(hal, s.now_ms, robot->rx_rejected, robot->rx_refused_by);
    }
}

bool robot_select_heuristic(robot_t *robot, bhv_id_t id)
{
    if (!bhv_heuristic(id)) {
        return false;
    }
    sense_t s;
    sense_read(robot->hal, &s);
    const bhv_ctx_t ctx = make_ctx(robot, &s);
    switch_to(robot, id, &ctx, s.now_ms);
    return true;
}
