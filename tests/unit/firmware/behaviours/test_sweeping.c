/* Tests for firmware/behaviours/sweeping.c: H1's LED-led motion, coming
 * apart and the new head's lane change, by hand through the dispatch and
 * the fake HAL. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/heuristic.h"
#include "bhv_test.h"
#include "behaviours/sweeping.h"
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

/* Robot id 1 at (4, y) facing down (−y): a sweeping line's first way. */
static void setup(fx_t *f, float y)
{
    hal_fake_init(&f->fake);
    f->fake.robot_id = 1u;
    f->cfg = bhv_default_config();
    f->drive = diff_drive_default_config();
    f->reach = target_reaching_default_config();
    neighbours_init(&f->nbrs);
    f->inbox = (bhv_inbox_t){ .count = 0u, .dropped = 0u };
    f->s = (sense_t){ 0 };
    f->s.position = (hal_position_t){ 4.0f, y };
    f->s.heading_rad = -0.5f * PI;
    f->ctx = (bhv_test_ctx_t){ &f->fake.hal, &f->s, &f->nbrs, &f->drive, &f->cfg, &f->reach, &f->inbox };
    assert_true(bhv_test_enter(&f->st, BHV_SWEEPING, &f->ctx));
}

static void mate(fx_t *f, uint16_t id, float x, float y, line_fsm_t state)
{
    const neighbour_t n = { .id = id, .heuristic = (int8_t)BHV_SWEEPING, .state = (int8_t)state,
                            .x_m = x, .y_m = y, .heading_rad = -0.5f * PI, .heard_ms = f->s.now_ms };
    neighbours_heard(&f->nbrs, &n, f->s.now_ms);
}

static void step(fx_t *f) { bhv_test_step(&f->st, &f->ctx, &f->out); }

static line_state_t *line(fx_t *f) { return &f->st.u.sweeping.line; }
static sweeping_state_t *sw(fx_t *f) { return &f->st.u.sweeping; }

/* We head a line of two: we stand at y, a docked member 0.745 m behind (up). */
static void head_of_two(fx_t *f, float y)
{
    setup(f, y);
    mate(f, 2u, 4.0f, y + 2.0f, LINE_SEARCH);
    step(f); /* the least y: head, already facing down */
    assert_int_equal(line(f)->fsm, LINE_HEAD_READY);
    f->nbrs.count = 0u;
    mate(f, 2u, 4.0f, y + 0.745f, LINE_DOCKED);
}

/* We are a member holding robot 7 ahead (down) of us. */
static void member(fx_t *f)
{
    setup(f, 4.0f);
    line_set_fsm(line(f), LINE_DOCKED, &f->s);
    line(f)->holding = true;
    f->fake.gripper = HAL_GRIPPER_CONNECTED;
    f->s.gripper = HAL_GRIPPER_CONNECTED;
    mate(f, 7u, 4.0f, 4.0f - 0.745f, LINE_HEAD_READY);
}

static void test_sweeping_makes_a_vertical_line_heading_down(void **state)
{
    (void)state;
    fx_t f;
    setup(&f, 4.0f);
    assert_int_equal(line(&f)->axis, LINE_ALONG_Y); /* §5.4.1: a vertical line */
    assert_int_equal(line(&f)->heuristic, BHV_SWEEPING);
    assert_float_equal(line_heading_rad(line(&f)), -0.5f * PI, EPS);
    const sweeping_config_t c = sweeping_default_config();
    assert_float_equal(c.lane_m, 0.6f, EPS); /* a body width */
}

static void test_the_head_sets_off_blue_once_the_line_is_complete(void **state)
{
    (void)state;
    fx_t f;
    head_of_two(&f, 4.0f);
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_MOVE_FWD); /* Fig. 4.3 transition 4 */
    assert_int_equal(f.fake.led, HAL_LED_BLUE);
    assert_float_equal(f.out.cmd.v_mps, 0.25f, EPS);
    assert_false(f.out.send_control); /* no radio for motion */
    assert_false(f.out.avoid_collisions);
    assert_false(bhv_locked(&f.st));
}

static void test_with_an_undocked_sweeper_near_the_head_waits(void **state)
{
    (void)state;
    fx_t f;
    head_of_two(&f, 4.0f);
    mate(&f, 3u, 5.0f, 6.0f, LINE_DOCKING);
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_HEAD_READY);
    assert_int_equal(f.fake.led, HAL_LED_GREEN);
    assert_float_equal(f.out.cmd.v_mps, 0.0f, EPS);
}

static void test_the_head_comes_apart_at_an_obstacle_and_turns_the_line_round(void **state)
{
    (void)state;
    fx_t f;
    head_of_two(&f, 4.0f);
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_MOVE_FWD);
    f.s.ir[0] = 1.0f - 0.1f / HAL_IR_RANGE_M; /* 0.1 m straight ahead, under clear_m 0.2 m */
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_SPLIT); /* transitions 6, 8 */
    assert_int_equal(f.fake.led, HAL_LED_WHITE);
    assert_float_equal(line(&f)->dir, 1.0f, EPS); /* the next line goes up */
    assert_true(sw(&f)->shift_pending);
    assert_int_equal(sw(&f)->splits, 1);
    f.s.now_ms = 999u; /* white for split_ms (1 s), standing */
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_SPLIT);
    assert_float_equal(f.out.cmd.v_mps, 0.0f, EPS);
    f.s.now_ms = 1000u;
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_SEARCH);
}

static void test_a_gap_ahead_of_the_head_comes_apart_too(void **state)
{
    (void)state;
    fx_t f;
    head_of_two(&f, 4.0f);
    f.s.gap[HAL_GAP_FRONT] = true; /* transition 7: before it sets off */
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_SPLIT);
}

static void test_a_member_copies_the_colour_of_the_robot_it_holds(void **state)
{
    (void)state;
    fx_t f;
    member(&f);
    f.s.gripper_camera = HAL_LED_GREEN;
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_DOCKED);
    assert_int_equal(f.fake.led, HAL_LED_GREEN);
    f.s.gripper_camera = HAL_LED_BLUE;
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_MOVE_FWD);
    assert_int_equal(f.fake.led, HAL_LED_BLUE); /* passed on down the line */
    assert_float_equal(f.out.cmd.v_mps, 0.25f, EPS);
    f.s.gripper_camera = HAL_LED_GREEN;
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_DOCKED);
    assert_float_equal(f.out.cmd.v_mps, 0.0f, EPS);
    f.s.gripper_camera = HAL_LED_WHITE;
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_SPLIT);
    assert_int_equal(f.fake.disconnect_calls, 1);
    assert_false(line(&f)->holding);
    assert_int_equal(f.fake.led, HAL_LED_WHITE);
}

static void test_a_member_whose_robot_ahead_left_the_line_comes_apart(void **state)
{
    (void)state;
    fx_t f;
    member(&f);
    f.s.gripper_camera = HAL_LED_RED; /* the robot ahead is docking or searching again */
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_SPLIT);
}

static void test_a_line_turned_off_its_heading_comes_apart(void **state)
{
    (void)state;
    fx_t f;
    member(&f);
    f.s.gripper_camera = HAL_LED_BLUE;
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_MOVE_FWD);
    f.s.heading_rad = -0.5f * PI + 0.29f; /* within max_turn 0.3 rad */
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_MOVE_FWD);
    f.s.heading_rad = -0.5f * PI + 0.31f;
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_SPLIT);
}

static void test_the_new_head_moves_a_lane_over_to_the_dirtier_side(void **state)
{
    (void)state;
    fx_t f;
    head_of_two(&f, 4.0f);
    f.s.gap[HAL_GAP_FRONT] = true;
    step(&f); /* comes apart: next way up, we were the lowest... */
    f.s.gap[HAL_GAP_FRONT] = false;
    f.s.now_ms = 1000u;
    step(&f); /* search */
    /* ... and now a robot below us in search: going up, we are the head
     * (the greatest y). Dirt on our left (facing down, left is +x). */
    f.nbrs.count = 0u;
    mate(&f, 2u, 4.0f, 3.0f, LINE_SEARCH);
    f.s.dirt[HAL_DIRT_LEFT] = 1.0f;
    f.s.now_ms = 1050u;
    step(&f);
    assert_int_equal(line(&f)->fsm, LINE_HEAD);
    assert_float_equal(sw(&f)->shift_x_m, 4.6f, EPS);
    assert_float_equal(sw(&f)->shift_y_m, 4.0f, 1e-3f);
    assert_true(sw(&f)->shift_pending);
    /* The target is 90° to our left: Eq. 3.3 turns towards it. */
    assert_true(f.out.cmd.omega_radps > 0.0f);
    assert_false(f.out.avoid_collisions);
    assert_true(f.out.avoid_gaps);
    /* There: the lane change ends, and the head turns to face up. */
    f.s.position = (hal_position_t){ 4.6f, 4.0f };
    f.s.now_ms = 5000u;
    step(&f);
    assert_false(sw(&f)->shift_pending);
    assert_float_equal(line_heading_rad(line(&f)), 0.5f * PI, EPS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sweeping_makes_a_vertical_line_heading_down),
        cmocka_unit_test(test_the_head_sets_off_blue_once_the_line_is_complete),
        cmocka_unit_test(test_with_an_undocked_sweeper_near_the_head_waits),
        cmocka_unit_test(test_the_head_comes_apart_at_an_obstacle_and_turns_the_line_round),
        cmocka_unit_test(test_a_gap_ahead_of_the_head_comes_apart_too),
        cmocka_unit_test(test_a_member_copies_the_colour_of_the_robot_it_holds),
        cmocka_unit_test(test_a_member_whose_robot_ahead_left_the_line_comes_apart),
        cmocka_unit_test(test_a_line_turned_off_its_heading_comes_apart),
        cmocka_unit_test(test_the_new_head_moves_a_lane_over_to_the_dirtier_side),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
