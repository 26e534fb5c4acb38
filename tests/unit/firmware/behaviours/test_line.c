/* Tests for firmware/behaviours/line.c: the line machinery by itself —
 * rules 1–7 of §5.4.2 through H0's dispatch are in test_bridging.c; here
 * what every line heuristic shares, by hand through the fake HAL. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/heuristic.h"
#include "bhv_test.h"
#include "behaviours/line.h"
#include "hal_fake.h"

#define EPS 1e-4f
#define PI 3.14159265f

typedef struct fx {
    hal_fake_t fake;
    bhv_config_t cfg;
    diff_drive_config_t drive;
    target_reaching_config_t reach;
    neighbours_t nbrs;
    sense_t s;
    bhv_test_ctx_t ctx;
    line_state_t st;
    bhv_output_t out;
} fx_t;

static void setup(fx_t *f, line_axis_t axis, float dir)
{
    hal_fake_init(&f->fake);
    f->fake.robot_id = 1u;
    f->cfg = bhv_default_config();
    f->drive = diff_drive_default_config();
    f->reach = target_reaching_default_config();
    neighbours_init(&f->nbrs);
    f->s = (sense_t){ 0 };
    f->s.position = (hal_position_t){ 2.0f, 2.0f };
    f->ctx = (bhv_test_ctx_t){ &f->fake.hal, &f->s, &f->nbrs, &f->drive, &f->cfg, &f->reach, NULL };
    const bhv_ctx_t c = bhv_test_ctx(&f->ctx, BHV_SWEEPING);
    line_enter(&f->st, axis, dir, &c);
}

static const line_config_t *lcfg(const fx_t *f) { return &f->cfg.sweeping.line; }

/* One tick of the machinery as a line heuristic runs it (line.h). */
static void tick(fx_t *f)
{
    const bhv_ctx_t c = bhv_test_ctx(&f->ctx, BHV_SWEEPING);
    f->out = (bhv_output_t){ .gripper = BHV_GRIPPER_KEEP };
    const line_view_t g = line_begin(&f->st, lcfg(f), &c, &f->out);
    if (line_fsm_connected((int8_t)f->st.fsm)) {
        (void)line_connected_step(&f->st, lcfg(f), &c, &g, &f->out);
    } else if (line_free_step(&f->st, lcfg(f), &c, &g, &f->out) == LINE_FREE_HEAD) {
        line_head_turn(&f->st, lcfg(f), &c, &f->out);
    }
    line_end(&f->st, &c, &f->out);
    bhv_test_apply(&f->fake.hal, &f->out);
}

static const neighbour_t *mate_of(fx_t *f, uint16_t id)
{
    const bhv_ctx_t c = bhv_test_ctx(&f->ctx, BHV_SWEEPING);
    return line_mate(&f->st, lcfg(f), &c, id);
}

static void mate(fx_t *f, uint16_t id, float x, float y, int state, int8_t heuristic)
{
    const neighbour_t n = { .id = id, .heuristic = heuristic, .state = (int8_t)state,
                            .x_m = x, .y_m = y, .heading_rad = 0.0f, .heard_ms = 0u };
    neighbours_heard(&f->nbrs, &n, 0u);
}

static void test_defaults_and_headings(void **state)
{
    (void)state;
    const line_config_t c = line_default_config();
    assert_int_equal(c.expected_group, 0); /* §5.4: the group size is unknown */
    assert_true(c.head_timeout_ms < 120000u && c.stand_timeout_ms < 120000u); /* under the watchdog */
    assert_float_equal(line_axis_heading_rad(LINE_ALONG_X), PI, EPS);
    fx_t f;
    setup(&f, LINE_ALONG_Y, 1.0f); /* mirrored: members face +y */
    assert_float_equal(line_heading_rad(&f.st), 0.5f * PI, EPS);
}

static void test_mirrored_the_head_has_the_greatest_coordinate_and_ranks_count_down(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, LINE_ALONG_Y, 1.0f);
    /* The line's end (its head) up there, its beacon saying "the way up"
     * (bit 6): we adopt its way. */
    mate(&f, 2u, 2.0f, 5.0f, LINE_HEAD_READY | LINE_BEACON_DIR_BIT, (int8_t)BHV_SWEEPING);
    mate(&f, 3u, 2.0f, 3.0f, LINE_SEARCH, (int8_t)BHV_SWEEPING);     /* nearer the head than us */
    f.s.heading_rad = 0.5f * PI;
    tick(&f);
    assert_int_equal(f.st.fsm, LINE_DOCKING);
    assert_int_equal(f.st.rank, 2);
    /* Rank 2 docks behind where rank 1 will be: 5 − 0.745. */
    assert_float_equal(f.st.dock.partner_y_m, 5.0f - 0.745f, EPS);
    assert_float_equal(f.st.dock.heading_rad, 0.5f * PI, EPS);
    assert_int_equal(f.out.beacon_state, LINE_DOCKING | LINE_BEACON_DIR_BIT); /* the way up */
}

static void test_other_heuristics_and_backing_off_robots_are_not_groupmates(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, LINE_ALONG_Y, -1.0f);
    mate(&f, 2u, 2.0f, 3.0f, LINE_SEARCH, (int8_t)BHV_BRIDGING_V);
    mate(&f, 3u, 2.0f, 3.5f, LINE_BACKOFF, (int8_t)BHV_SWEEPING);
    mate(&f, 4u, 2.0f, 9.0f, LINE_SEARCH, (int8_t)BHV_SWEEPING); /* 7 m off: beyond group_radius 4 m */
    tick(&f);
    assert_int_equal(f.st.fsm, LINE_SEARCH);
    assert_null(mate_of(&f, 2u));
    assert_null(mate_of(&f, 3u));
    assert_null(mate_of(&f, 4u));
    mate(&f, 5u, 2.0f, 3.0f, LINE_SEARCH, (int8_t)BHV_SWEEPING);
    assert_non_null(mate_of(&f, 5u));
}

static void test_the_track_steers_back_to_the_line(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, LINE_ALONG_Y, -1.0f); /* members face −y */
    f.s.heading_rad = -0.5f * PI;
    line_set_fsm(&f.st, LINE_MOVE_FWD, &f.s); /* the track: x = 2 */
    assert_float_equal(f.st.lateral_m, 2.0f, EPS);
    f.s.position.x_m = 2.1f; /* drifted 0.1 m to +x: steer back to −x, i.e. turn right (ω < 0) */
    const bhv_ctx_t c = bhv_test_ctx(&f.ctx, BHV_SWEEPING);
    const body_twist_t t = line_track_twist(&f.st, lcfg(&f), &c, false, 0.25f);
    assert_float_equal(t.v_mps, 0.25f, EPS);
    assert_true(t.omega_radps < 0.0f);
    /* atan2(0.1, 1) = 0.0997 rad of error; Eq. 3.3: 6 · 0.0997. */
    assert_float_equal(t.omega_radps, -6.0f * 0.0996687f, 1e-3f);
}

static void test_exit_lets_go_and_turns_the_led_off(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, LINE_ALONG_X, -1.0f);
    f.s.gripper = HAL_GRIPPER_CONNECTED;
    f.fake.gripper = HAL_GRIPPER_CONNECTED;
    hal_led_set(&f.fake.hal, HAL_LED_GREEN);
    const bhv_ctx_t c = bhv_test_ctx(&f.ctx, BHV_SWEEPING);
    bhv_output_t out = { .gripper = BHV_GRIPPER_KEEP };
    line_exit(&f.st, &c, &out);
    bhv_test_apply(&f.fake.hal, &out);
    assert_int_equal(f.fake.gripper, HAL_GRIPPER_OPEN);
    assert_int_equal(f.fake.led, HAL_LED_OFF);
}

/* The beacon's state byte: the FSM in six bits, the way in bit 6, the gap
 * sensor in bit 7; a byte with bit 7 set travels as a negative int8_t. */
/* Our own line is the chain of connected mates on our track, a spacing
 * (0.745 m ± half) from one to the next: what is off the track, past a
 * break in the chain or not connected is not ours. */
static void test_the_view_counts_our_own_line_ahead_and_behind(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, LINE_ALONG_X, -1.0f); /* the head at the least x; we are at (2, 2) */
    const int8_t h = (int8_t)BHV_SWEEPING;
    mate(&f, 2u, 1.255f, 2.0f, LINE_DOCKED, h);      /* ahead, one spacing */
    mate(&f, 3u, 0.51f, 2.02f, LINE_HEAD_READY, h);  /* ahead, two */
    mate(&f, 4u, 2.75f, 1.98f, LINE_MOVE_FWD, h);    /* behind, one */
    mate(&f, 5u, 4.0f, 2.0f, LINE_DOCKED, h);        /* 1.25 m past 4: a break, not ours */
    mate(&f, 6u, 2.745f, 3.0f, LINE_DOCKED, h);      /* beside the track */
    mate(&f, 7u, 3.49f, 2.0f, LINE_DOCKING, h);      /* a spacing past 4, not connected */
    const bhv_ctx_t c = bhv_test_ctx(&f.ctx, BHV_SWEEPING);
    f.out = (bhv_output_t){ .gripper = BHV_GRIPPER_KEEP };
    const line_view_t g = line_begin(&f.st, lcfg(&f), &c, &f.out);
    assert_int_equal(g.connected, 5);  /* every connected mate near */
    assert_int_equal(g.ahead, 2);
    assert_int_equal(g.behind, 1);
    assert_true(g.behind_me);
}

static void test_beacon_state_encodes_and_decodes_every_bit(void **state)
{
    (void)state;
    for (unsigned fsm = 0; fsm < LINE_FSM_COUNT; ++fsm) {
        for (unsigned bits = 0; bits < 4u; ++bits) {
            const bool dir = (bits & 1u) != 0u, gap = (bits & 2u) != 0u;
            const int8_t b = line_beacon_state((line_fsm_t)fsm, dir, gap);
            assert_int_equal(line_beacon_fsm(b), (int)fsm);
            assert_int_equal(line_beacon_dir_positive(b), dir);
            assert_int_equal(line_beacon_gap(b), gap);
            assert_int_equal(b < 0, gap); /* bit 7: the sign */
            assert_int_equal(line_beacon_byte(b), fsm | (dir ? LINE_BEACON_DIR_BIT : 0u) | (gap ? LINE_BEACON_GAP_BIT : 0u));
        }
    }
    assert_int_equal(line_beacon_state(LINE_CROSS_FWD, true, true), (int8_t)-57); /* 0xC7 = 199 = 256 − 57 */
}

/* Waiting its turn to dock (docking has its own bounds) does not count as
 * standing on the spot: a docker that waited 100 s and then docks must not
 * give up on its first docked tick. */
/* Engaged (line.h): out of the search until the first crossing since the
 * heuristic was entered, or while crossing; not searching, not backing off. */
static void test_engaged_is_assembly_up_to_the_first_crossing(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, LINE_ALONG_X, -1.0f);
    assert_false(line_engaged(&f.st)); /* searching alone */
    const line_fsm_t assembling[] = { LINE_HEAD, LINE_HEAD_READY, LINE_DOCKING, LINE_DOCKED, LINE_MOVE_FWD,
                                      LINE_MOVE_BACK };
    for (size_t i = 0; i < sizeof assembling / sizeof assembling[0]; ++i) {
        f.st.fsm = assembling[i];
        assert_true(line_engaged(&f.st));
    }
    f.st.fsm = LINE_BACKOFF;
    assert_false(line_engaged(&f.st)); /* gave up */
    f.st.fsm = LINE_CROSS_FWD;
    f.st.crossings = 1u;
    assert_true(line_engaged(&f.st)); /* crossing: locked */
    f.st.fsm = LINE_MOVE_FWD;
    assert_false(line_engaged(&f.st)); /* across: the commitment is kept */
    const bhv_ctx_t c = bhv_test_ctx(&f.ctx, BHV_SWEEPING);
    line_enter(&f.st, LINE_ALONG_X, -1.0f, &c);
    f.st.fsm = LINE_DOCKED;
    assert_true(line_engaged(&f.st)); /* a new entry starts a new commitment */
}

static void test_waiting_to_dock_does_not_count_as_standing(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, LINE_ALONG_Y, 1.0f);
    mate(&f, 2u, 2.0f, 5.0f, LINE_HEAD_READY | LINE_BEACON_DIR_BIT, (int8_t)BHV_SWEEPING);
    mate(&f, 3u, 2.0f, 3.0f, LINE_SEARCH, (int8_t)BHV_SWEEPING);
    f.s.heading_rad = 0.5f * PI;
    for (uint32_t t = 0u; t <= 100000u; t += 1000u) {
        f.s.now_ms = t;
        mate(&f, 2u, 2.0f, 5.0f, LINE_HEAD_READY | LINE_BEACON_DIR_BIT, (int8_t)BHV_SWEEPING);
        mate(&f, 3u, 2.0f, 3.0f, LINE_SEARCH, (int8_t)BHV_SWEEPING);
        f.st.dock.start_ms = t; /* the docking attempt's own timeout is not what is tested */
        f.st.dock.best_ms = t;
        tick(&f);
        assert_int_equal(f.st.fsm, LINE_DOCKING);
        assert_int_equal(f.st.stand_since_ms, t);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults_and_headings),
        cmocka_unit_test(test_beacon_state_encodes_and_decodes_every_bit),
        cmocka_unit_test(test_engaged_is_assembly_up_to_the_first_crossing),
        cmocka_unit_test(test_waiting_to_dock_does_not_count_as_standing),
        cmocka_unit_test(test_mirrored_the_head_has_the_greatest_coordinate_and_ranks_count_down),
        cmocka_unit_test(test_other_heuristics_and_backing_off_robots_are_not_groupmates),
        cmocka_unit_test(test_the_track_steers_back_to_the_line),
        cmocka_unit_test(test_the_view_counts_our_own_line_ahead_and_behind),
        cmocka_unit_test(test_exit_lets_go_and_turns_the_led_off),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
