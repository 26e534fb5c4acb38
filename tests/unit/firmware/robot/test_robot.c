/* Tests for firmware/robot/robot.c: one control tick through the fake HAL. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "hal_fake.h"
#include "robot/controller_spec.h"
#include "robot/robot.h"
#include "swarmhh/proto/frame.h"
#include "swarmhh/proto/payload.h"

#define EPS 1e-4f

static void make_dirty(hal_fake_t *fake)
{
    for (unsigned i = 0; i < HAL_DIRT_COUNT; ++i) {
        fake->dirt[i] = 1.0f;
    }
}

static void test_dirty_surface_explores_straight_at_v_exp(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    make_dirty(&fake);
    robot_t robot;
    const robot_config_t cfg = robot_default_config();
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    robot_step(&robot);
    const hal_fake_motor_cmd_t *m = hal_fake_last_motor(&fake);
    assert_non_null(m);
    assert_float_equal(m->left_radps, 2.994012f, EPS); /* v_exp = V_max; V_max / R */
    assert_float_equal(m->right_radps, 2.994012f, EPS);
    assert_int_equal(robot.ticks, 1);
    assert_int_equal(fake.random_calls, 0);
}

static void test_gap_ahead_turns_the_robot_on_the_spot(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    fake.gap[HAL_GAP_FRONT] = true;
    robot_t robot;
    const robot_config_t cfg = robot_default_config();
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    robot_step(&robot);
    const hal_fake_motor_cmd_t *m = hal_fake_last_motor(&fake);
    assert_float_equal(m->left_radps, -m->right_radps, EPS);
    assert_true(m->right_radps > 0.0f || m->right_radps < 0.0f);
    assert_float_equal(robot.last_cmd.v_mps, 0.0f, EPS);
}

static void test_obstacle_ahead_right_slows_and_steers_left(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    make_dirty(&fake);
    fake.ir[11] = 0.7f; /* 30° right, 0.159 m */
    robot_t robot;
    const robot_config_t cfg = robot_default_config();
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    robot_step(&robot);
    assert_true(robot.last_cmd.v_mps < 0.5f);
    assert_float_equal(robot.last_cmd.omega_radps, 0.66f, EPS);
    const hal_fake_motor_cmd_t *m = hal_fake_last_motor(&fake);
    assert_true(m->right_radps > m->left_radps);
}

static void run_scripted(hal_fake_t *fake, unsigned ticks)
{
    hal_fake_init(fake);
    fake->random_seed = 99u;
    robot_t robot;
    const robot_config_t cfg = robot_default_config();
    assert_true(robot_init(&robot, &fake->hal, &cfg));
    for (unsigned t = 0; t < ticks; ++t) {
        fake->now_ms = t * cfg.control_period_ms;
        fake->gap[HAL_GAP_FRONT] = (t % 40u) < 3u;          /* a gap now and then */
        fake->heading_rad = 0.03f * (float)(t % 100u) - 1.5f;
        fake->ir[t % HAL_IR_COUNT] = (t % 7u == 0u) ? 0.6f : 0.0f;
        robot_step(&robot);
    }
}

static void test_same_inputs_and_seed_give_identical_commands(void **state)
{
    (void)state;
    static hal_fake_t a, b;
    run_scripted(&a, 200);
    run_scripted(&b, 200);
    assert_int_equal(a.motor_count, 200);
    assert_true(a.random_calls > 0);
    assert_int_equal(a.motor_count, b.motor_count);
    assert_memory_equal(a.motor, b.motor, a.motor_count * sizeof a.motor[0]);
}

static void test_two_robots_in_one_process_keep_separate_state(void **state)
{
    (void)state;
    hal_fake_t fa, fb;
    hal_fake_init(&fa);
    hal_fake_init(&fb);
    fb.gap[HAL_GAP_FRONT] = true;
    const robot_config_t cfg = robot_default_config();
    robot_t ra, rb;
    assert_true(robot_init(&ra, &fa.hal, &cfg));
    assert_true(robot_init(&rb, &fb.hal, &cfg));
    robot_step(&ra);
    robot_step(&rb);
    robot_step(&ra);
    assert_int_equal(ra.ticks, 2);
    assert_int_equal(rb.ticks, 1);
    assert_int_equal(ra.gap.phase, GAP_AVOIDANCE_IDLE);
    assert_int_equal(rb.gap.phase, GAP_AVOIDANCE_TURNING);
    assert_int_equal(fa.motor_count, 2);
    assert_int_equal(fb.motor_count, 1);
}


static void test_gap_avoidance_off_drives_into_the_gap(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    make_dirty(&fake);
    fake.gap[HAL_GAP_FRONT] = true;
    robot_config_t cfg = robot_default_config();
    cfg.gap_avoidance = false;
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    robot_step(&robot);
    assert_float_equal(robot.last_cmd.v_mps, 0.5f, EPS);
    assert_int_equal(robot.gap.turns, 0);
}

static void test_init_reports_the_heuristic_and_refuses_unimplemented(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    robot_config_t cfg = robot_default_config();
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    assert_int_equal(fake.telemetry_count, 1);
    assert_int_equal(fake.telemetry[0].type_id, PROTO_TYPE_ROBOT_HEURISTIC);
    cfg.heuristic = BHV_COUNT;
    assert_false(robot_init(&robot, &fake.hal, &cfg));
}

static void test_interval_end_emits_the_reward(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    make_dirty(&fake);
    const robot_config_t cfg = robot_default_config();
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    /* 801 ticks of 50 ms moving 2.5 cm each over full dirt: the tick at
     * 40 s closes interval 0 with f = 800 · 0.025 / 40 = 0.5 m/s. */
    for (unsigned t = 0; t <= 800u; ++t) {
        fake.now_ms = t * cfg.control_period_ms;
        fake.position.x_m = 0.025f * (float)t;
        robot_step(&robot);
    }
    assert_int_equal(robot.last_interval.interval, 0);
    assert_float_equal(robot.last_interval.f_mps, 0.5f, 1e-3f);
    bool seen = false;
    for (unsigned i = 0; i < fake.telemetry_count; ++i) {
        seen = seen || fake.telemetry[i].type_id == PROTO_TYPE_INTERVAL_REWARD;
    }
    assert_true(seen);
}

static void test_random_controller_refuses_a_set_with_unimplemented_heuristics(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    robot_config_t cfg = robot_default_config();
    cfg.controller = ROBOT_CTRL_RANDOM;
    cfg.set = bhv_set_table_7_1(); /* all nine are implemented */
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    cfg.set.ids[3] = BHV_COUNT; /* not a heuristic */
    assert_false(robot_init(&robot, &fake.hal, &cfg));
    cfg.set.count = 0u;
    assert_false(robot_init(&robot, &fake.hal, &cfg));
}

static void test_random_controller_draws_at_init_and_every_interval(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    make_dirty(&fake); /* exploring draws nothing over dirt: every draw is a decision */
    robot_config_t cfg = robot_default_config();
    cfg.controller = ROBOT_CTRL_RANDOM;
    assert_true(bhv_set_parse("exploring", &cfg.set));
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    assert_int_equal(fake.random_calls, 1);
    for (unsigned t = 1; t <= 1600u; ++t) { /* 80 s: two decision points */
        fake.now_ms = t * cfg.control_period_ms;
        /* The robot gets somewhere (V_max along x), so the stall watch,
         * which would draw a new heading, stays quiet. */
        fake.position.x_m = 0.025f * (float)t;
        robot_step(&robot);
    }
    assert_int_equal(fake.random_calls, 3);
    assert_int_equal(robot.bhv.id, BHV_EXPLORING);
}

static void test_beacons_heard_fill_the_neighbour_table_and_bad_frames_are_counted(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    const robot_config_t cfg = robot_default_config();
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    swarmhh_radio_beacon_t b = { .sender_id = 9, .heuristic = BHV_FLOCKING, .state = 0,
                                 .x_m = 1.5f, .y_m = 2.5f, .heading_rad = 0.25f };
    const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_BEACON, 9u, 1u);
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    assert_int_equal(proto_frame_encode(&hdr, &b, frame, sizeof frame, &len), PROTO_FRAME_OK);
    assert_true(hal_fake_push_rx(&fake, HAL_RADIO_CONTROL, frame, len));
    frame[len - 1u] ^= 0x01u; /* a corrupted copy */
    assert_true(hal_fake_push_rx(&fake, HAL_RADIO_CONTROL, frame, len));
    fake.now_ms = 50u;
    robot_step(&robot);
    assert_int_equal(robot.neighbours.count, 1);
    assert_int_equal(robot.neighbours.n[0].id, 9);
    assert_float_equal(robot.neighbours.n[0].y_m, 2.5f, 0.0f);
    assert_int_equal(robot.rx_rejected, 1);
    assert_int_equal(robot.rx_refused_by[PROTO_FRAME_ERR_CORRUPTED], 1);
    fake.now_ms = 1100u; /* not heard for over a second: forgotten */
    robot_step(&robot);
    assert_int_equal(robot.neighbours.count, 0);
}

/* ---- Authenticated radio (docs/security.md) ------------------------------------ */

static const uint8_t swarm_key[HAL_RADIO_KEY_SIZE] = { 0x10, 0x32, 0x54, 0x76, 0x98, 0xba, 0xdc, 0xfe,
                                                        0x01, 0x23, 0x45, 0x67, 0x89, 0xab, 0xcd, 0xef };

static void give_key(hal_fake_t *fake)
{
    fake->radio_key_set = true;
    memcpy(fake->radio_key, swarm_key, sizeof swarm_key);
}

/* A beacon from `sender` as a v2 frame under `key` with `counter`. */
static size_t beacon_v2(uint16_t sender, uint32_t counter, const uint8_t key[HAL_RADIO_KEY_SIZE], uint8_t *frame)
{
    const swarmhh_radio_beacon_t b = { .sender_id = (int16_t)sender, .heuristic = BHV_FLOCKING, .state = 0,
                                       .x_m = 1.0f, .y_m = 2.0f, .heading_rad = 0.0f };
    const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_BEACON, sender, 0u);
    proto_frame_key_t k;
    memcpy(k.bytes, key, sizeof k.bytes);
    size_t len = 0u;
    assert_int_equal(proto_frame_encode_auth(&hdr, counter, &k, &b, frame, PROTO_FRAME_MAX, &len), PROTO_FRAME_OK);
    return len;
}

/* The last radio_rx_t telemetry the robot sent, or false. */
static bool last_radio_rx(const hal_fake_t *fake, swarmhh_telemetry_radio_rx_t *out)
{
    for (unsigned i = fake->telemetry_count; i-- > 0u;) {
        if (fake->telemetry[i].type_id == PROTO_TYPE_RADIO_RX) {
            proto_msg_t m;
            assert_int_equal(proto_payload_decode(PROTO_TYPE_RADIO_RX, fake->telemetry[i].bytes,
                                                  fake->telemetry[i].len, &m),
                             PROTO_FRAME_OK);
            *out = m.radio_rx;
            return true;
        }
    }
    return false;
}

static void test_with_a_swarm_key_the_robot_sends_v2_frames_only(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    give_key(&fake);
    robot_config_t cfg = robot_default_config();
    cfg.heuristic = BHV_BRIDGING_H; /* beacons every period */
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    assert_true(robot.radio_auth);
    robot_step(&robot);
    assert_int_equal(fake.sent_count, 1);
    proto_frame_key_t k;
    memcpy(k.bytes, swarm_key, sizeof k.bytes);
    proto_frame_header_t hdr;
    proto_msg_t m;
    uint32_t counter = 99u;
    assert_int_equal(proto_frame_open(fake.sent[0].bytes, fake.sent[0].len, &k, NULL, &hdr, &m, &counter),
                     PROTO_FRAME_OK);
    assert_int_equal(hdr.version, PROTO_FRAME_VERSION_2);
    assert_int_equal(counter, 0u);
    /* A receiver without the key cannot take it. */
    assert_int_equal(proto_frame_decode(fake.sent[0].bytes, fake.sent[0].len, &hdr, &m), PROTO_FRAME_ERR_BAD_MAC);
}

static void test_with_a_swarm_key_forged_replayed_and_unsigned_frames_are_dropped_and_counted(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    give_key(&fake);
    const robot_config_t cfg = robot_default_config();
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = beacon_v2(9u, 5u, swarm_key, frame);
    assert_true(hal_fake_push_rx(&fake, HAL_RADIO_CONTROL, frame, len));
    assert_true(hal_fake_push_rx(&fake, HAL_RADIO_CONTROL, frame, len)); /* replayed */
    uint8_t other_key[HAL_RADIO_KEY_SIZE];
    memcpy(other_key, swarm_key, sizeof other_key);
    other_key[0] ^= 0xFFu;
    len = beacon_v2(11u, 6u, other_key, frame); /* an outsider's key */
    assert_true(hal_fake_push_rx(&fake, HAL_RADIO_CONTROL, frame, len));
    const swarmhh_radio_beacon_t b = { .sender_id = 12, .heuristic = BHV_FLOCKING };
    const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_BEACON, 12u, 7u);
    assert_int_equal(proto_frame_encode(&hdr, &b, frame, sizeof frame, &len), PROTO_FRAME_OK);
    assert_true(hal_fake_push_rx(&fake, HAL_RADIO_CONTROL, frame, len)); /* unauthenticated (v1) */
    fake.now_ms = 50u;
    robot_step(&robot);
    assert_int_equal(robot.neighbours.count, 1);
    assert_int_equal(robot.neighbours.n[0].id, 9);
    assert_int_equal(robot.rx_rejected, 3);
    assert_int_equal(robot.rx_refused_by[PROTO_FRAME_ERR_REPLAYED], 1);
    assert_int_equal(robot.rx_refused_by[PROTO_FRAME_ERR_BAD_MAC], 2);
    /* ... and reported for the host's metrics. */
    swarmhh_telemetry_radio_rx_t rx;
    assert_true(last_radio_rx(&fake, &rx));
    assert_int_equal(rx.rejected, 3);
    assert_int_equal(rx.by_status[PROTO_FRAME_ERR_REPLAYED], 1);
    assert_int_equal(rx.by_status[PROTO_FRAME_ERR_BAD_MAC], 2);
    /* Nothing new refused: nothing new reported. */
    const unsigned reports = fake.telemetry_count;
    fake.now_ms = 100u;
    robot_step(&robot);
    for (unsigned i = reports; i < fake.telemetry_count; i++) {
        assert_int_not_equal(fake.telemetry[i].type_id, PROTO_TYPE_RADIO_RX);
    }
}

static void test_with_a_swarm_key_a_forged_vote_never_reaches_the_controller(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    give_key(&fake);
    robot_config_t cfg = robot_default_config();
    cfg.controller = ROBOT_CTRL_MAB;
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    /* A well-formed proposal, CRC and all, framed by someone without the key. */
    const swarmhh_radio_voting_t v = { .sender_id = 40, .is_proposing = 1, .candidate_heuristic = BHV_FLOCKING,
                                       .verdict = SWARMHH_RADIO_VOTING_T_VERDICT_NONE, .weight = 1e6f };
    const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_VOTING, 40u, 0u);
    proto_frame_key_t guess = { .bytes = { 0 } };
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    assert_int_equal(proto_frame_encode_auth(&hdr, 0u, &guess, &v, frame, sizeof frame, &len), PROTO_FRAME_OK);
    assert_true(hal_fake_push_rx(&fake, HAL_RADIO_HH, frame, len));
    robot_step(&robot);
    assert_int_equal(robot.rx_refused_by[PROTO_FRAME_ERR_BAD_MAC], 1);
    assert_int_equal(ctrl_counters_of(&robot.ctrl).rx_refused, 0); /* the controller never saw it */
}

static void test_control_frames_reach_the_heuristic_and_bridging_beacons_carry_its_state(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    robot_config_t cfg = robot_default_config();
    cfg.heuristic = BHV_BRIDGING_H;
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    const swarmhh_radio_control_t c = { .sender_id = 4, .start = 1, .control_state = LINE_MOVE_BACK,
                                        .direction = SWARMHH_RADIO_CONTROL_T_DIRECTION_BACKWARD,
                                        .recipient = SWARMHH_RADIO_CONTROL_T_RECIPIENT_BROADCAST };
    const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_CONTROL, 4u, 1u);
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    assert_int_equal(proto_frame_encode(&hdr, &c, frame, sizeof frame, &len), PROTO_FRAME_OK);
    assert_true(hal_fake_push_rx(&fake, HAL_RADIO_CONTROL, frame, len));
    robot_step(&robot);
    assert_int_equal(robot.inbox.count, 1);
    assert_int_equal(robot.inbox.msg[0].sender_id, 4);
    assert_true(robot.inbox.msg[0].start);
    assert_int_equal(robot.inbox.msg[0].direction, BHV_DIRECTION_BACKWARD);
    assert_int_equal(robot.inbox.msg[0].recipient, BHV_RECIPIENT_BROADCAST);
    /* The bridging robot beacons, with its FSM state (search, alone). */
    assert_int_equal(fake.sent_count, 1);
    proto_frame_header_t got;
    proto_msg_t m;
    assert_int_equal(proto_frame_decode(fake.sent[0].bytes, fake.sent[0].len, &got, &m), PROTO_FRAME_OK);
    assert_int_equal(got.type, PROTO_TYPE_BEACON);
    assert_int_equal(m.beacon.heuristic, BHV_BRIDGING_H);
    assert_int_equal(m.beacon.state, LINE_SEARCH);
    /* Next tick the inbox holds only what came since. */
    fake.now_ms = 50u;
    robot_step(&robot);
    assert_int_equal(robot.inbox.count, 0);
}

static void test_select_heuristic_switches_at_once_and_releases_the_gripper(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    robot_config_t cfg = robot_default_config();
    cfg.heuristic = BHV_BRIDGING_V;
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    fake.gripper = HAL_GRIPPER_CONNECTED;
    assert_true(robot_select_heuristic(&robot, BHV_EXPLORING));
    assert_int_equal(robot.bhv.id, BHV_EXPLORING);
    assert_int_equal(fake.gripper, HAL_GRIPPER_OPEN);
    assert_int_equal(fake.led, HAL_LED_OFF);
    assert_false(robot_select_heuristic(&robot, BHV_COUNT));
    assert_int_equal(robot.bhv.id, BHV_EXPLORING);
}

static void test_select_heuristic_credits_the_rest_of_the_interval_to_the_new_one(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    make_dirty(&fake);
    const robot_config_t cfg = robot_default_config();
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    for (unsigned t = 1; t <= 60u; ++t) { /* 3 s at V_max */
        fake.now_ms = t * cfg.control_period_ms;
        fake.position.x_m += 0.025f;
        robot_step(&robot);
    }
    assert_true(robot.reward.sum_ld_m > 1.0f);
    /* The same path as a decision point: the new heuristic's credit starts
     * now, from the interval's Σ L·D so far. */
    assert_true(robot_select_heuristic(&robot, BHV_CIRCLING));
    assert_int_equal(robot.reward.credit_start_ms, 3000u);
    assert_float_equal(robot.reward.credit_start_ld_m, robot.reward.sum_ld_m, 0.0f);
    /* Selecting the running heuristic changes nothing, as a decision
     * point's would not: no re-entry, no telemetry. */
    const unsigned telemetry = fake.telemetry_count;
    fake.now_ms += 50u;
    assert_true(robot_select_heuristic(&robot, BHV_CIRCLING));
    assert_int_equal(robot.reward.credit_start_ms, 3000u);
    assert_int_equal(fake.telemetry_count, telemetry);
}

static void test_flocking_robot_broadcasts_beacons_at_four_hertz(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    fake.robot_id = 3u;
    fake.position = (hal_position_t){ 4.0f, 5.0f };
    robot_config_t cfg = robot_default_config();
    cfg.heuristic = BHV_FLOCKING;
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    for (unsigned t = 0; t < 20u; ++t) { /* one second */
        fake.now_ms = t * cfg.control_period_ms;
        robot_step(&robot);
    }
    assert_int_equal(fake.sent_count, 4); /* at 0, 250, 500, 750 ms */
    proto_frame_header_t hdr;
    proto_msg_t msg;
    assert_int_equal(proto_frame_decode(fake.sent[1].bytes, fake.sent[1].len, &hdr, &msg), PROTO_FRAME_OK);
    assert_int_equal(fake.sent[1].channel, HAL_RADIO_CONTROL);
    assert_int_equal(hdr.type, PROTO_TYPE_BEACON);
    assert_int_equal(hdr.sender_id, 3);
    assert_int_equal(hdr.sequence, 1);
    assert_int_equal(msg.beacon.heuristic, BHV_FLOCKING);
    assert_float_equal(msg.beacon.x_m, 4.0f, 0.0f);
}

/* The Q learners count every robot within reach (Table 5.1's neighbours,
 * ctrl_ops_t.beacons): a robot running q beacons at four hertz whatever
 * heuristic it runs, with that heuristic's id. */
static void test_a_q_robot_beacons_whatever_its_heuristic(void **state)
{
    (void)state;
    static float values[HH_QTABLE_VALUES(1)];
    static uint16_t counts[HH_QTABLE_STATES];
    hal_fake_t fake;
    hal_fake_init(&fake);
    robot_config_t cfg = robot_default_config();
    char why[128];
    assert_int_equal(controller_spec_parse("q:exploring:alone", &cfg, why, sizeof why), CONTROLLER_SPEC_OK);
    cfg.reward.interval_ms = 1000u;
    const ctrl_storage_t st = { .values = values, .values_len = HH_QTABLE_VALUES(1), .counts = counts,
                                .counts_len = HH_QTABLE_STATES };
    robot_t robot;
    assert_true(robot_init_with(&robot, &fake.hal, &cfg, &st));
    assert_int_equal(robot.bhv.id, BHV_EXPLORING);
    unsigned beacons = 0u;
    for (unsigned t = 0; t < 20u; ++t) { /* one second */
        fake.now_ms = t * cfg.control_period_ms;
        robot_step(&robot);
    }
    for (unsigned k = 0; k < fake.sent_count; ++k) {
        proto_frame_header_t hdr;
        proto_msg_t msg;
        assert_int_equal(proto_frame_decode(fake.sent[k].bytes, fake.sent[k].len, &hdr, &msg), PROTO_FRAME_OK);
        if (hdr.type == PROTO_TYPE_BEACON) {
            assert_int_equal(msg.beacon.heuristic, BHV_EXPLORING);
            beacons++;
        }
    }
    assert_int_equal(beacons, 4); /* at 0, 250, 500, 750 ms */
}

static void test_exploring_robot_keeps_radio_silence(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    const robot_config_t cfg = robot_default_config();
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    for (unsigned t = 0; t < 40u; ++t) {
        fake.now_ms = t * cfg.control_period_ms;
        robot_step(&robot);
    }
    assert_int_equal(fake.sent_count, 0);
}

static void test_mab_credits_a_heuristic_only_with_its_own_part_of_the_interval(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    make_dirty(&fake);
    robot_config_t cfg = robot_default_config();
    cfg.controller = ROBOT_CTRL_MAB;
    cfg.mab.decision.select = HH_SELECT_GR; /* the scores below decide */
    cfg.reward.interval_ms = 10000u;
    /* The test moves the robot by its GPS fixes, not by its wheels: read L_t
     * from GPS steps (reward.h), so f is the scripted 0.5 m/s. */
    cfg.reward.motion = REWARD_MOTION_GPS_STEP;
    assert_true(bhv_set_parse("exploring,neighbourhood", &cfg.set));
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    if (robot.bhv.id != BHV_EXPLORING) {
        assert_true(robot_select_heuristic(&robot, BHV_EXPLORING));
    }
    hh_bandit_set_score(&robot.ctrl.state.mab.bandit, 1u, 5.0f); /* Greedy will pick Neighbourhood Search (v3: untried, so first) */
    /* The robot covers dirty ground at 0.5 m/s (f = V_max: 1.0 once
     * normalised) except while it runs Exploring in the second interval:
     * from the decision point (10 s) to the lone decision's end it stands. */
    uint32_t switched_ms = 0u;
    for (unsigned t = 1; t <= 400u; ++t) { /* 20 s: two intervals */
        fake.now_ms = t * cfg.control_period_ms;
        const bool second = fake.now_ms > 10000u;
        if (!second || robot.bhv.id == BHV_NEIGHBOURHOOD) {
            fake.position.x_m += 0.025f;
        }
        robot_step(&robot);
        if (switched_ms == 0u && robot.bhv.id == BHV_NEIGHBOURHOOD) {
            switched_ms = fake.now_ms;
        }
    }
    assert_true(switched_ms > 10000u && switched_ms <= 10500u); /* one 256 ms reply window, alone */
    assert_int_equal(hh_bandit_uses(&robot.ctrl.state.mab.bandit, 1u), 1u);
    /* Neighbourhood Search is credited with f over its own ~9.7 s, not over
     * the whole interval (~0.97 of it). Under the default (v3) readings f is
     * Eq. 3.4 in percent (controller/mab.h): 0.5 m/s · 100 % = 50, and the
     * score is Eq. 4.3 with M at selection, not stored:
     * ĥ = 0.29·(α f + β f^ij) + 0.71·5, f^ij = f (its first time after
     * Exploring). (v1's expectation was 0.29·(α + β + γ M) + 0.71·5 with
     * f = 1.) */
    const float f = HAL_V_MAX_MPS / CTRL_MAB_PERCENT_SCALE_MPS;
    const float want = 0.29f * (0.99f * f + 0.01f * f) + 0.71f * 5.0f;
    assert_float_equal(hh_bandit_score(&robot.ctrl.state.mab.bandit, 1u), want, 0.1f);
    const float whole_f = f * (float)(20000u - switched_ms) / 10000.0f;
    const float whole = 0.29f * whole_f + 0.71f * 5.0f;
    assert_true(fabsf(hh_bandit_score(&robot.ctrl.state.mab.bandit, 1u) - whole) > 0.25f);
}

/* The Q controller over actions on a robot: it needs its table (14
 * actions), runs the action primitive, whose command reaches the wheels
 * from the first tick, and at the 1 s interval's end reports the iteration
 * over actions and drives the action it chose. */
static float g_qa_values[HH_QTABLE_VALUES(ACTION_COUNT)];
static uint16_t g_qa_counts[HH_QTABLE_STATES];

static void test_q_actions_robot_drives_the_chosen_action_and_reports_it(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    robot_config_t cfg = robot_default_config();
    cfg.controller = ROBOT_CTRL_Q_ACTIONS;
    cfg.reward.interval_ms = 1000u; /* §5.5.1 */
    assert_int_equal(robot_ctrl_storage_values(&cfg), HH_QTABLE_VALUES(ACTION_COUNT));
    assert_int_equal(robot_ctrl_storage_counts(&cfg), HH_QTABLE_STATES);
    robot_t robot;
    assert_false(robot_init(&robot, &fake.hal, &cfg)); /* no table */
    const ctrl_storage_t st = { g_qa_values, HH_QTABLE_VALUES(ACTION_COUNT), g_qa_counts, HH_QTABLE_STATES, NULL, 0u };
    assert_true(robot_init_with(&robot, &fake.hal, &cfg, &st));
    assert_int_equal(robot.bhv.id, BHV_ACTION);
    assert_int_equal(robot.action, ACTION_STOP); /* nothing named before the first step */

    const action_config_t bins = action_default_config();
    action_cmd_t want;
    robot_step(&robot); /* t = 0: the first step names the action chosen at init */
    const uint8_t first = robot.ctrl.state.q_actions.running;
    assert_int_equal(robot.action, first);
    assert_true(action_decode(&bins, first, &want));
    assert_float_equal(robot.last_cmd.v_mps, want.twist.v_mps, EPS);
    assert_float_equal(robot.last_cmd.omega_radps, want.twist.omega_radps, EPS);

    unsigned seen = 0u;
    for (unsigned t = 1; t <= 20u; ++t) { /* to the interval's end at 1 s */
        fake.now_ms = t * cfg.control_period_ms;
        robot_step(&robot);
    }
    for (unsigned i = 0; i < fake.telemetry_count; ++i) {
        if (fake.telemetry[i].type_id != PROTO_TYPE_Q_ITERATION) {
            continue;
        }
        proto_msg_t m;
        assert_int_equal(proto_payload_decode(PROTO_TYPE_Q_ITERATION, fake.telemetry[i].bytes, fake.telemetry[i].len,
                                              &m),
                         PROTO_FRAME_OK);
        assert_int_equal(m.q_iteration.actions, 1);
        assert_int_equal(m.q_iteration.heuristic, first); /* the action, not a repository id */
        assert_int_equal(m.q_iteration.chosen, robot.action);
        assert_int_equal(m.q_iteration.team, 0);
        seen++;
    }
    assert_int_equal(seen, 1);
    assert_int_equal(robot.bhv.id, BHV_ACTION);
    fake.now_ms += cfg.control_period_ms;
    robot_step(&robot); /* the chosen action drives from the next tick */
    assert_true(action_decode(&bins, robot.action, &want));
    assert_float_equal(robot.last_cmd.v_mps, want.twist.v_mps, EPS);
    assert_float_equal(robot.last_cmd.omega_radps, want.twist.omega_radps, EPS);
    /* The primitive is the controller's: a console cannot select it. */
    assert_false(robot_select_heuristic(&robot, BHV_ACTION));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dirty_surface_explores_straight_at_v_exp),
        cmocka_unit_test(test_gap_ahead_turns_the_robot_on_the_spot),
        cmocka_unit_test(test_obstacle_ahead_right_slows_and_steers_left),
        cmocka_unit_test(test_same_inputs_and_seed_give_identical_commands),
        cmocka_unit_test(test_two_robots_in_one_process_keep_separate_state),
        cmocka_unit_test(test_gap_avoidance_off_drives_into_the_gap),
        cmocka_unit_test(test_init_reports_the_heuristic_and_refuses_unimplemented),
        cmocka_unit_test(test_interval_end_emits_the_reward),
        cmocka_unit_test(test_random_controller_refuses_a_set_with_unimplemented_heuristics),
        cmocka_unit_test(test_random_controller_draws_at_init_and_every_interval),
        cmocka_unit_test(test_beacons_heard_fill_the_neighbour_table_and_bad_frames_are_counted),
        cmocka_unit_test(test_flocking_robot_broadcasts_beacons_at_four_hertz),
        cmocka_unit_test(test_a_q_robot_beacons_whatever_its_heuristic),
        cmocka_unit_test(test_exploring_robot_keeps_radio_silence),
        cmocka_unit_test(test_with_a_swarm_key_the_robot_sends_v2_frames_only),
        cmocka_unit_test(test_with_a_swarm_key_forged_replayed_and_unsigned_frames_are_dropped_and_counted),
        cmocka_unit_test(test_with_a_swarm_key_a_forged_vote_never_reaches_the_controller),
        cmocka_unit_test(test_control_frames_reach_the_heuristic_and_bridging_beacons_carry_its_state),
        cmocka_unit_test(test_select_heuristic_switches_at_once_and_releases_the_gripper),
        cmocka_unit_test(test_select_heuristic_credits_the_rest_of_the_interval_to_the_new_one),
        cmocka_unit_test(test_mab_credits_a_heuristic_only_with_its_own_part_of_the_interval),
        cmocka_unit_test(test_q_actions_robot_drives_the_chosen_action_and_reports_it),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
