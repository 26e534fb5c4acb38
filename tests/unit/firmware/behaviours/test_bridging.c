/* Tests for firmware/behaviours/bridging.c: the Fig. 5.7 FSM by hand,
 * through the dispatch and the fake HAL, with neighbours' beacons and
 * control messages written into the context. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/bridging.h"
#include "bhv_test.h"
#include "behaviours/heuristic.h"
#include "hal_fake.h"
#include "util/fw_math.h"

#define EPS 1e-4f
#define PI 3.14159265f

typedef struct fx {
    hal_fake_t fake;
    bhv_config_t cfg;
    diff_drive_config_t drive;
    target_reaching_config_t reach;
    neighbours_t nbrs;
    bhv_inbox_t inbox;
    sense_t s;
    bhv_test_ctx_t ctx;
    bhv_state_t st;
    bhv_output_t out;
} fx_t;

/* Robot id 1 at (x, 0), heading h, running H0 (line along x, members
 * facing −x). */
static void setup(fx_t *f, float x, float h)
{
    hal_fake_init(&f->fake);
    f->fake.robot_id = 1u;
    f->cfg = bhv_default_config();
    f->drive = diff_drive_default_config();
    f->reach = target_reaching_default_config();
    neighbours_init(&f->nbrs);
    f->inbox = (bhv_inbox_t){ .count = 0u, .dropped = 0u };
    f->s = (sense_t){ 0 };
    f->s.position = (hal_position_t){ x, 0.0f };
    f->s.heading_rad = h;
    f->ctx = (bhv_test_ctx_t){ &f->fake.hal, &f->s, &f->nbrs, &f->drive, &f->cfg, &f->reach, &f->inbox };
    assert_true(bhv_test_enter(&f->st, BHV_BRIDGING_H, &f->ctx));
}

static void mate(fx_t *f, uint16_t id, float x, float y, line_fsm_t state)
{
    const neighbour_t n = { .id = id, .heuristic = (int8_t)BHV_BRIDGING_H, .state = (int8_t)state,
                            .x_m = x, .y_m = y, .heading_rad = PI, .heard_ms = f->s.now_ms };
    neighbours_heard(&f->nbrs, &n, f->s.now_ms);
}

static void step(fx_t *f) { bhv_test_step(&f->st, &f->ctx, &f->out); }

static line_fsm_t fsm(const fx_t *f) { return f->st.u.bridging_h.fsm; }

static void test_h0_and_h8_are_implemented_and_named(void **state)
{
    (void)state;
    assert_true(bhv_implemented(BHV_BRIDGING_H));
    assert_true(bhv_implemented(BHV_BRIDGING_V));
    assert_int_equal(bhv_from_name("bridging_h"), BHV_BRIDGING_H);
    assert_float_equal(line_axis_heading_rad(LINE_ALONG_X), PI, EPS);
    assert_float_equal(line_axis_heading_rad(LINE_ALONG_Y), -0.5f * PI, EPS);
}

static void test_alone_it_searches_with_avoidance_and_beacons_its_state(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 1.0f, 0.0f);
    step(&f);
    assert_int_equal(fsm(&f), LINE_SEARCH);
    assert_true(f.out.beacon);
    assert_int_equal(f.out.beacon_state, LINE_SEARCH);
    assert_true(f.out.avoid_collisions);
    assert_true(f.out.avoid_gaps);
    assert_false(f.out.send_control);
    assert_int_equal(f.fake.led, HAL_LED_RED); /* rule 6: not docked */
    assert_float_equal(f.out.cmd.v_mps, 0.25f, EPS); /* roam_v */
    assert_false(bhv_locked(&f.st));
}

static void test_the_least_x_is_head_turns_to_face_minus_x_then_shows_green(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 1.0f, 0.0f);
    mate(&f, 2u, 2.0f, 0.0f, LINE_SEARCH); /* rule 1: we have the least x */
    step(&f);
    assert_int_equal(fsm(&f), LINE_HEAD);
    assert_float_equal(f.out.cmd.v_mps, 0.0f, EPS);
    assert_float_equal(fw_absf(f.out.cmd.omega_radps), 0.66f, EPS); /* rule 4: on the spot */
    assert_int_equal(f.fake.led, HAL_LED_RED);
    f.s.heading_rad = PI - 0.01f;
    step(&f);
    assert_int_equal(fsm(&f), LINE_HEAD_READY);
    assert_int_equal(f.fake.led, HAL_LED_GREEN); /* docked, open for connection */
}

static void test_others_rank_behind_the_line_end_and_only_the_first_closes_in(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 3.0f, PI);
    mate(&f, 7u, 1.0f, 0.0f, LINE_HEAD_READY); /* the line's end */
    step(&f);
    assert_int_equal(fsm(&f), LINE_DOCKING);
    assert_int_equal(f.st.u.bridging_h.rank, 1);
    assert_int_equal(f.st.u.bridging_h.partner_id, 7);
    /* Rule 5: x_h + 1 · d_dock; the approach point 0.15 m farther. */
    assert_float_equal(f.st.u.bridging_h.dock.partner_x_m, 1.0f, EPS);
    assert_float_equal(docking_to_approach_m(&f.st.u.bridging_h.dock, &f.cfg.bridging_h.line.docking, &f.s), 1.105f, EPS);
    /* Within 1.5 m of it: no Alg. 4, at most 0.15 m/s. */
    assert_false(f.out.avoid_collisions);
    assert_float_equal(f.out.cmd.v_mps, 0.15f, EPS);
    /* A second undocked robot nearer the end: we are second, and hold. */
    mate(&f, 3u, 2.5f, 0.0f, LINE_DOCKING);
    step(&f);
    assert_int_equal(f.st.u.bridging_h.rank, 2);
    assert_true(f.st.u.bridging_h.dock.hold);
    assert_float_equal(f.st.u.bridging_h.dock.partner_x_m, 1.745f, EPS); /* where rank 1 will be */
}

static void test_a_docking_robot_that_meets_a_gap_gives_up(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 3.0f, PI);
    mate(&f, 7u, 1.0f, 0.0f, LINE_HEAD_READY);
    step(&f);
    assert_int_equal(fsm(&f), LINE_DOCKING);
    f.s.gap[HAL_GAP_FRONT] = true;
    step(&f);
    assert_int_equal(fsm(&f), LINE_BACKOFF);
    assert_true(f.out.avoid_gaps); /* Alg. 5 takes it away */
    assert_int_equal(f.st.u.bridging_h.gave_up, 1);
    assert_int_equal(f.fake.led, HAL_LED_OFF); /* ignored by the others meanwhile */
}

/* Dock as rank 1 behind the end at x = 1, from the approach point. */
static void dock(fx_t *f)
{
    f->s.position.x_m = 1.895f;
    mate(f, 7u, 1.0f, 0.0f, LINE_HEAD_READY);
    step(f); /* approach reached → align → creep */
    f->s.gripper_camera = HAL_LED_GREEN;
    step(f);
    f->s.gripper = f->fake.gripper;
}

static void test_the_last_to_dock_sends_the_move_signal(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 3.0f, PI);
    f.s.dirt[HAL_DIRT_BACK] = 1.0f; /* rule 9: dirt behind → backwards */
    dock(&f);
    assert_int_equal(f.fake.connect_calls, 1);
    assert_true(f.st.u.bridging_h.holding);
    assert_int_equal(f.fake.led, HAL_LED_GREEN);
    assert_int_equal(fsm(&f), LINE_DOCKED);
    /* Condition 7, at the next tick: no undocked bridging robot heard. */
    step(&f);
    assert_true(f.out.send_control);
    assert_true(f.out.control.start);
    assert_int_equal(f.out.control.direction, BHV_DIRECTION_BACKWARD);
    assert_int_equal(f.out.control.control_state, LINE_MOVE_BACK);
    assert_int_equal(f.out.control.recipient, BHV_RECIPIENT_BROADCAST);
    assert_int_equal(fsm(&f), LINE_MOVE_BACK);
    assert_int_equal(f.st.u.bridging_h.moves_sent, 1);
}

static void test_the_tail_never_sets_off_backwards_into_something_behind(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 3.0f, PI);
    f.s.dirt[HAL_DIRT_BACK] = 1.0f; /* rule 9 would say backwards */
    dock(&f);
    assert_int_equal(fsm(&f), LINE_DOCKED);
    /* A robot 0.1 m behind, 30° off the axis (sensor 5 of 12, CCW from
     * the front: 150°), nearer than start_clear 0.4 m. */
    f.s.ir[5] = 1.0f - 0.1f / HAL_IR_RANGE_M;
    step(&f);
    assert_true(f.out.send_control);
    assert_int_equal(f.out.control.direction, BHV_DIRECTION_FORWARD);
    assert_int_equal(fsm(&f), LINE_MOVE_FWD);
}

static void test_with_an_undocked_robot_near_the_line_waits(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 3.0f, PI);
    mate(&f, 9u, 4.0f, 1.0f, LINE_SEARCH); /* not connected yet */
    dock(&f);
    assert_int_equal(fsm(&f), LINE_DOCKED);
    assert_false(f.out.send_control);
    /* Swarm-level form (§4.3.2): two expected, two connected → move. */
    f.cfg.bridging_h.line.expected_group = 2u;
    step(&f);
    assert_true(f.out.send_control);
    assert_true(fsm(&f) == LINE_MOVE_FWD || fsm(&f) == LINE_MOVE_BACK);
}

static void test_a_member_starts_on_the_move_signal_and_is_locked_over_a_gap(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 3.0f, PI);
    mate(&f, 9u, 4.0f, 0.0f, LINE_DOCKING); /* keeps us from sending the move ourselves */
    dock(&f);
    assert_int_equal(fsm(&f), LINE_DOCKED);
    f.nbrs.count = 0u;
    mate(&f, 7u, 1.0f, 0.0f, LINE_HEAD_READY);
    mate(&f, 9u, 2.64f, 0.0f, LINE_DOCKED); /* docked behind us now */
    f.inbox.msg[0] = (bhv_control_msg_t){ .sender_id = 9u, .start = true, .control_state = LINE_MOVE_FWD,
                                          .direction = BHV_DIRECTION_FORWARD, .recipient = BHV_RECIPIENT_BROADCAST };
    f.inbox.count = 1u;
    step(&f);
    f.inbox.count = 0u;
    assert_int_equal(fsm(&f), LINE_MOVE_FWD); /* rule 10 */
    assert_float_equal(f.out.cmd.v_mps, 0.25f, EPS);
    assert_false(f.out.avoid_collisions);
    assert_false(f.out.avoid_gaps);
    assert_false(bhv_locked(&f.st));
    f.s.gap[HAL_GAP_FRONT] = true; /* condition 8 */
    f.s.now_ms = 100u;
    step(&f);
    assert_int_equal(fsm(&f), LINE_CROSS_FWD);
    assert_true(bhv_locked(&f.st));
    assert_int_equal(f.out.beacon_state & 0x3F, LINE_CROSS_FWD);
    assert_true((f.out.beacon_state & 0x80) != 0); /* bit 7: my gap sensor sees a gap */
    f.s.gap[HAL_GAP_FRONT] = false;
    f.s.now_ms = 1099u; /* held for cross_hold (1 s) after the last gap */
    step(&f);
    assert_true(bhv_locked(&f.st));
    f.s.now_ms = 1100u; /* condition 9 */
    step(&f);
    assert_int_equal(fsm(&f), LINE_MOVE_FWD);
    assert_false(bhv_locked(&f.st));

    /* A member that says it is crossing but sees no gap does not lock us
     * (members quoting each other's CROSS state kept lines locked for
     * good); one whose gap sensor sees a gap (bit 7) does, for cross_hold
     * after its last such beacon. */
    f.s.now_ms = 1200u;
    mate(&f, 9u, 2.64f, 0.0f, LINE_CROSS_FWD);
    step(&f);
    assert_int_equal(fsm(&f), LINE_MOVE_FWD);
    assert_false(bhv_locked(&f.st));
    f.s.now_ms = 1300u;
    mate(&f, 9u, 2.64f, 0.0f, (line_fsm_t)(LINE_CROSS_FWD | 0x80));
    step(&f);
    assert_true(bhv_locked(&f.st));
    f.s.now_ms = 1400u;
    mate(&f, 9u, 2.64f, 0.0f, LINE_CROSS_FWD);
    step(&f);
    assert_true(bhv_locked(&f.st)); /* held */
    f.s.now_ms = 2300u;
    mate(&f, 9u, 2.64f, 0.0f, LINE_CROSS_FWD);
    step(&f);
    assert_false(bhv_locked(&f.st)); /* 1 s after the last gap reading: condition 9 */
}

static void test_the_leading_end_reverses_at_an_obstacle(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 1.0f, PI);
    mate(&f, 2u, 2.0f, 0.0f, LINE_SEARCH);
    step(&f); /* head, already facing −x */
    assert_int_equal(fsm(&f), LINE_HEAD_READY);
    f.nbrs.count = 0u;
    mate(&f, 2u, 1.745f, 0.0f, LINE_MOVE_FWD); /* a member behind us, moving */
    f.s.now_ms = 5000u;
    f.inbox.msg[0] = (bhv_control_msg_t){ .sender_id = 2u, .start = true, .control_state = LINE_MOVE_FWD,
                                          .direction = BHV_DIRECTION_FORWARD, .recipient = BHV_RECIPIENT_BROADCAST };
    f.inbox.count = 1u;
    step(&f);
    f.inbox.count = 0u;
    assert_int_equal(fsm(&f), LINE_MOVE_FWD);
    assert_false(f.out.send_control);
    f.s.ir[0] = 1.0f - 0.1f / HAL_IR_RANGE_M; /* 0.1 m straight ahead, under reverse_clear 0.2 m */
    f.s.now_ms = 8000u;
    step(&f);
    assert_int_equal(fsm(&f), LINE_MOVE_BACK); /* condition 10 */
    assert_true(f.out.send_control);
    assert_int_equal(f.out.control.direction, BHV_DIRECTION_BACKWARD);
    assert_float_equal(f.out.cmd.v_mps, -0.25f, EPS);
    assert_int_equal(f.st.u.bridging_h.reversals, 1);
}

/* bridging.h, "Gaps a line can span": S(n) = (n − 1) · 0.745 − 0.005 m. */
static void test_a_line_spans_n_minus_one_spacings_less_the_margin(void **state)
{
    (void)state;
    const bridging_config_t cfg = bridging_default_config();
    assert_float_equal(bridging_span_m(&cfg, 0u), 0.0f, EPS);
    assert_float_equal(bridging_span_m(&cfg, 1u), 0.0f, EPS);  /* a lone robot never goes over */
    assert_float_equal(bridging_span_m(&cfg, 2u), 0.74f, EPS);
    assert_float_equal(bridging_span_m(&cfg, 3u), 1.485f, EPS);
    assert_float_equal(bridging_span_m(&cfg, 5u), 2.975f, EPS);
    /* A pair crosses the presets' 0.67 m gaps (§3.3) as its sensor reads
     * them (up to 0.73 m), and nothing as wide as its own spacing. */
    assert_true(bridging_span_m(&cfg, 2u) > 0.73f);
    assert_true(bridging_span_m(&cfg, 2u) < 0.745f);
}

/* We (id 1) head a line at x = 1 moving forward (−x) at 0.25 m/s, with
 * `behind` members on our track at x = 1.745, 2.49, ...; the clock at 5 s. */
static void moving_head(fx_t *f, unsigned behind)
{
    setup(f, 1.0f, PI);
    mate(f, 2u, 2.0f, 0.0f, LINE_SEARCH);
    step(f); /* head, already facing −x */
    assert_int_equal(fsm(f), LINE_HEAD_READY);
    f->nbrs.count = 0u;
    f->s.now_ms = 5000u;
    for (unsigned k = 1u; k <= behind; ++k) {
        mate(f, (uint16_t)(1u + k), 1.0f + (float)k * 0.745f, 0.0f, LINE_MOVE_FWD);
    }
    f->inbox.msg[0] = (bhv_control_msg_t){ .sender_id = 2u, .start = true, .control_state = LINE_MOVE_FWD,
                                           .direction = BHV_DIRECTION_FORWARD, .recipient = BHV_RECIPIENT_BROADCAST };
    f->inbox.count = 1u;
    step(f);
    f->inbox.count = 0u;
    assert_int_equal(fsm(f), LINE_MOVE_FWD);
}

/* Ticks of 40 ms with the front gap sensor over a gap (the fake robot does
 * not move: the depth is the commanded 0.25 m/s × time, 1 cm a tick);
 * the first tick that sends a control message, or 0 if none in `ticks`. */
static unsigned ticks_over_gap_until_signal(fx_t *f, unsigned ticks)
{
    f->s.gap[HAL_GAP_FRONT] = true;
    for (unsigned k = 1u; k <= ticks; ++k) {
        f->s.now_ms += 40u;
        step(f);
        if (f->out.send_control) {
            return k;
        }
    }
    return 0u;
}

static void test_a_pair_turns_back_from_a_gap_wider_than_it_spans(void **state)
{
    (void)state;
    fx_t f;
    moving_head(&f, 1u);
    /* 74 ticks: 0.74 m over the gap, within a pair's 0.74 m; the 75th
     * (0.75 m) is past it: the gap is at least that wide. */
    const unsigned k = ticks_over_gap_until_signal(&f, 100u);
    assert_int_equal(k, 75);
    assert_float_equal(line_gap_depth_m(&f.st.u.bridging_h, false), 0.75f, 1e-3f);
    assert_true(f.out.control.start);
    assert_int_equal(f.out.control.direction, BHV_DIRECTION_BACKWARD);
    assert_int_equal(fsm(&f), LINE_CROSS_BACK); /* still over the gap: locked, backing out */
    assert_true(bhv_locked(&f.st));
    assert_float_equal(f.out.cmd.v_mps, -0.25f, EPS);
    assert_int_equal(f.st.u.bridging_h.gaps_refused, 1);
    /* Backing out, the commanded depth shrinks and nothing more is sent:
     * we lead no more. */
    f.s.now_ms += 40u;
    step(&f);
    assert_false(f.out.send_control);
    assert_float_equal(line_gap_depth_m(&f.st.u.bridging_h, false), 0.74f, 1e-3f);
    /* Pushed on by the others instead (their ends disagree for a tick at
     * a reversal), 0.9 m past where the sensor first saw the gap (GPS,
     * along our heading −x): the depth is what we moved. */
    f.s.position.x_m = 0.1f;
    f.s.now_ms += 40u;
    step(&f);
    assert_float_equal(line_gap_depth_m(&f.st.u.bridging_h, false), 0.9f, 1e-3f);
}

static void test_a_pair_crosses_a_gap_it_spans(void **state)
{
    (void)state;
    fx_t f;
    moving_head(&f, 1u);
    /* The presets' 0.67 m as the lagging drive reads it (0.73 m, 73 ticks),
     * then ground — no reversal, the crossing goes on. */
    assert_int_equal(ticks_over_gap_until_signal(&f, 73u), 0);
    assert_int_equal(fsm(&f), LINE_CROSS_FWD);
    f.s.gap[HAL_GAP_FRONT] = false;
    f.s.now_ms += 40u;
    step(&f);
    assert_false(f.out.send_control);
    assert_float_equal(line_gap_depth_m(&f.st.u.bridging_h, false), 0.0f, EPS);
    assert_float_equal(f.out.cmd.v_mps, 0.25f, EPS);
    assert_int_equal(f.st.u.bridging_h.gaps_refused, 0);
}

static void test_a_line_of_three_crosses_what_a_pair_refuses(void **state)
{
    (void)state;
    fx_t f;
    moving_head(&f, 2u);
    /* 0.9 m over the gap (90 ticks): under a line of three's 1.485 m. */
    assert_int_equal(ticks_over_gap_until_signal(&f, 90u), 0);
    assert_int_equal(fsm(&f), LINE_CROSS_FWD);
    /* The same line losing its tail on the way turns back at once. */
    f.nbrs.count = 0u;
    mate(&f, 2u, 1.745f, 0.0f, LINE_CROSS_FWD);
    assert_int_equal(ticks_over_gap_until_signal(&f, 1u), 1);
    assert_int_equal(f.out.control.direction, BHV_DIRECTION_BACKWARD);
}

static void test_another_lines_members_are_not_counted_as_ours(void **state)
{
    (void)state;
    fx_t f;
    moving_head(&f, 1u);
    /* A line of three standing 2 m beside ours: within the group radius
     * (4 m), connected, but not on our track — we are still a pair. */
    for (uint16_t k = 0u; k < 3u; ++k) {
        mate(&f, (uint16_t)(10u + k), 1.0f + (float)k * 0.745f, 2.0f, LINE_DOCKED);
    }
    assert_int_equal(ticks_over_gap_until_signal(&f, 100u), 75);
    assert_int_equal(f.out.control.direction, BHV_DIRECTION_BACKWARD);
}

static void test_only_the_leading_end_measures_and_the_tail_leads_backwards(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 3.0f, PI);
    mate(&f, 9u, 4.0f, 0.0f, LINE_DOCKING); /* keeps us from sending the move ourselves */
    dock(&f);                               /* we hold the head at x = 1, from x = 1.895 */
    assert_int_equal(fsm(&f), LINE_DOCKED);
    f.nbrs.count = 0u;
    mate(&f, 7u, 1.0f, 0.0f, LINE_HEAD_READY);
    f.s.now_ms = 5000u;
    f.inbox.msg[0] = (bhv_control_msg_t){ .sender_id = 7u, .start = true, .control_state = LINE_MOVE_FWD,
                                          .direction = BHV_DIRECTION_FORWARD, .recipient = BHV_RECIPIENT_BROADCAST };
    f.inbox.count = 1u;
    step(&f);
    f.inbox.count = 0u;
    assert_int_equal(fsm(&f), LINE_MOVE_FWD);
    /* Going forward we are the tail of a pair, not its leading end: our
     * front sensor far over a gap is the head's business. */
    assert_int_equal(ticks_over_gap_until_signal(&f, 100u), 0);
    f.s.gap[HAL_GAP_FRONT] = false;
    /* Going backward we lead: our back sensor measures. */
    f.inbox.msg[0] = (bhv_control_msg_t){ .sender_id = 7u, .start = true, .control_state = LINE_MOVE_BACK,
                                          .direction = BHV_DIRECTION_BACKWARD, .recipient = BHV_RECIPIENT_BROADCAST };
    f.inbox.count = 1u;
    f.s.now_ms += 50u;
    step(&f);
    f.inbox.count = 0u;
    assert_true(line_fsm_backward((int8_t)fsm(&f)));
    f.s.gap[HAL_GAP_BACK] = true;
    unsigned k = 0u;
    for (k = 1u; k <= 100u; ++k) {
        f.s.now_ms += 40u;
        step(&f);
        if (f.out.send_control) {
            break;
        }
    }
    assert_int_equal(k, 75);
    assert_int_equal(f.out.control.direction, BHV_DIRECTION_FORWARD);
}

static void test_a_sensor_already_over_a_gap_counts_its_offset(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 1.0f, PI);
    f.s.gap[HAL_GAP_FRONT] = true; /* alone at an edge: not seen going in */
    step(&f);
    step(&f);
    assert_float_equal(line_gap_depth_m(&f.st.u.bridging_h, false), HAL_GAP_SENSOR_OFFSET_M, EPS);
    assert_float_equal(line_gap_depth_m(&f.st.u.bridging_h, true), 0.0f, EPS);
}

static void test_a_partner_leaving_the_heuristic_is_let_go(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 3.0f, PI);
    mate(&f, 9u, 4.0f, 1.0f, LINE_SEARCH);
    dock(&f);
    assert_int_equal(fsm(&f), LINE_DOCKED);
    f.nbrs.count = 0u;
    const neighbour_t gone = { .id = 7u, .heuristic = (int8_t)BHV_EXPLORING, .state = 0, .x_m = 1.15f, .y_m = 0.0f };
    neighbours_heard(&f.nbrs, &gone, 0u);
    step(&f);
    assert_int_equal(f.fake.disconnect_calls, 1);
    assert_false(f.st.u.bridging_h.holding);
    assert_int_equal(fsm(&f), LINE_SEARCH); /* nobody behind us: a line of one */
}

static void test_a_head_nobody_docks_to_gives_up(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 1.0f, PI);
    mate(&f, 2u, 2.0f, 0.0f, LINE_DOCKING);
    step(&f);
    assert_int_equal(fsm(&f), LINE_HEAD_READY);
    for (uint32_t t = 1000u; t <= 91000u; t += 1000u) {
        f.s.now_ms = t;
        mate(&f, 2u, 2.0f, 0.0f, LINE_DOCKING);
        step(&f);
    }
    assert_int_equal(fsm(&f), LINE_BACKOFF); /* head_timeout 90 s */
    /* Back-off 60 s, then search. (The fake robot never moves, so the
     * dispatch's stall watch backs it off for 1.5 s now and then, without
     * calling the heuristic: step past that.) The other robot has left. */
    f.nbrs.count = 0u;
    for (uint32_t t = 92000u; t <= 91000u + 63000u; t += 500u) {
        f.s.now_ms = t;
        step(&f);
    }
    assert_int_equal(fsm(&f), LINE_SEARCH);
}

static void test_exit_releases_the_gripper_and_turns_the_led_off(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 3.0f, PI);
    mate(&f, 9u, 4.0f, 1.0f, LINE_SEARCH);
    dock(&f);
    assert_int_equal(f.fake.gripper, HAL_GRIPPER_CONNECTED);
    bhv_test_exit(&f.st, &f.ctx);
    assert_int_equal(f.fake.gripper, HAL_GRIPPER_OPEN);
    assert_int_equal(f.fake.disconnect_calls, 1);
    assert_int_equal(f.fake.led, HAL_LED_OFF);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_h0_and_h8_are_implemented_and_named),
        cmocka_unit_test(test_alone_it_searches_with_avoidance_and_beacons_its_state),
        cmocka_unit_test(test_the_least_x_is_head_turns_to_face_minus_x_then_shows_green),
        cmocka_unit_test(test_others_rank_behind_the_line_end_and_only_the_first_closes_in),
        cmocka_unit_test(test_a_docking_robot_that_meets_a_gap_gives_up),
        cmocka_unit_test(test_the_last_to_dock_sends_the_move_signal),
        cmocka_unit_test(test_the_tail_never_sets_off_backwards_into_something_behind),
        cmocka_unit_test(test_with_an_undocked_robot_near_the_line_waits),
        cmocka_unit_test(test_a_member_starts_on_the_move_signal_and_is_locked_over_a_gap),
        cmocka_unit_test(test_the_leading_end_reverses_at_an_obstacle),
        cmocka_unit_test(test_a_line_spans_n_minus_one_spacings_less_the_margin),
        cmocka_unit_test(test_a_pair_turns_back_from_a_gap_wider_than_it_spans),
        cmocka_unit_test(test_a_pair_crosses_a_gap_it_spans),
        cmocka_unit_test(test_a_line_of_three_crosses_what_a_pair_refuses),
        cmocka_unit_test(test_another_lines_members_are_not_counted_as_ours),
        cmocka_unit_test(test_only_the_leading_end_measures_and_the_tail_leads_backwards),
        cmocka_unit_test(test_a_sensor_already_over_a_gap_counts_its_offset),
        cmocka_unit_test(test_a_partner_leaving_the_heuristic_is_let_go),
        cmocka_unit_test(test_a_head_nobody_docks_to_gives_up),
        cmocka_unit_test(test_exit_releases_the_gripper_and_turns_the_led_off),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
