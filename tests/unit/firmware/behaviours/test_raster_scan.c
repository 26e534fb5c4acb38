/* Tests for firmware/behaviours/raster_scan.c: Alg. 8's visited map, the
 * checking orders, blocked and visited directions, the random fallback,
 * arrival and the move timeout. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/heuristic.h"
#include "bhv_test.h"
#include "behaviours/raster_scan.h"
#include "hal_fake.h"
#include "util/fw_math.h"

#define EPS 1e-5f
#define TICK_MS 50u
#define X0 3.0f /* where the heuristic is entered */
#define Y0 4.0f

typedef struct fixture {
    hal_fake_t fake;
    raster_scan_config_t cfg;
    target_reaching_config_t reach;
    diff_drive_config_t drive;
    raster_scan_state_t st;
    sense_t s;
} fixture_t;

static void setup(fixture_t *f, raster_scan_axis_t axis)
{
    hal_fake_init(&f->fake);
    f->cfg = raster_scan_default_config();
    f->reach = target_reaching_default_config();
    f->drive = diff_drive_default_config();
    f->s = (sense_t){ 0 };
    f->s.position = (hal_position_t){ X0, Y0 };
    raster_scan_enter(&f->st, axis, &f->s);
}

static body_twist_t step(fixture_t *f)
{
    f->s.now_ms += TICK_MS;
    return raster_scan_step(&f->st, &f->cfg, &f->reach, &f->drive, bhv_test_rng(&f->fake.hal), &f->s);
}

/* Put the robot on the centre of cell (cx, cy). */
static void place(fixture_t *f, int32_t cx, int32_t cy)
{
    f->s.position = (hal_position_t){ X0 + 0.5f * (float)cx, Y0 + 0.5f * (float)cy };
}

static void test_the_first_step_marks_the_robots_cell_and_only_it(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    assert_int_equal(f.st.visited_count, 0);
    step(&f);
    assert_true(raster_scan_visited(&f.st, 0, 0));
    assert_false(raster_scan_visited(&f.st, 0, 1));
    assert_int_equal(f.st.visited_count, 1);
}

static void test_cells_are_half_metre_squares_centred_on_the_entry_point(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    int32_t cx, cy;
    raster_scan_cell_of(&f.st, &f.cfg, (hal_position_t){ X0 + 0.24f, Y0 - 0.24f }, &cx, &cy);
    assert_int_equal(cx, 0);
    assert_int_equal(cy, 0);
    raster_scan_cell_of(&f.st, &f.cfg, (hal_position_t){ X0 + 0.26f, Y0 - 0.26f }, &cx, &cy);
    assert_int_equal(cx, 1);
    assert_int_equal(cy, -1);
    raster_scan_cell_of(&f.st, &f.cfg, (hal_position_t){ X0 - 10.1f, Y0 + 1e9f }, &cx, &cy);
    assert_int_equal(cx, -20);
    assert_true(cy > RASTER_SCAN_MAP_SIDE); /* clamped, not overflowed */
}

static void test_cells_outside_the_map_count_as_visited_and_are_never_marked(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    assert_false(raster_scan_visited(&f.st, 31, 31));   /* the map's corners */
    assert_false(raster_scan_visited(&f.st, -32, -32));
    assert_true(raster_scan_visited(&f.st, 32, 0));     /* just outside */
    assert_true(raster_scan_visited(&f.st, 0, -33));
    assert_true(raster_scan_visited(&f.st, -100000, 7));
    raster_scan_mark(&f.st, 40, 40);
    assert_int_equal(f.st.visited_count, 0);
    raster_scan_mark(&f.st, 31, -32);
    raster_scan_mark(&f.st, 31, -32);
    assert_true(raster_scan_visited(&f.st, 31, -32));
    assert_int_equal(f.st.visited_count, 1);
}

static void test_the_orders_are_north_south_east_west_and_east_west_north_south(void **state)
{
    (void)state;
    const raster_scan_dir_t v[4] = { RASTER_SCAN_NORTH, RASTER_SCAN_SOUTH, RASTER_SCAN_EAST, RASTER_SCAN_WEST };
    const raster_scan_dir_t h[4] = { RASTER_SCAN_EAST, RASTER_SCAN_WEST, RASTER_SCAN_NORTH, RASTER_SCAN_SOUTH };
    for (unsigned k = 0; k < 4u; ++k) {
        assert_int_equal(raster_scan_order(RASTER_SCAN_VERTICAL, k), v[k]);
        assert_int_equal(raster_scan_order(RASTER_SCAN_HORIZONTAL, k), h[k]);
    }
}

static void test_vertical_scan_goes_north_first_turning_on_the_spot(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL); /* heading 0: facing east */
    const body_twist_t t = step(&f);
    assert_true(f.st.moving);
    assert_int_equal(f.st.dir, RASTER_SCAN_NORTH);
    assert_int_equal(f.st.target_x, 0);
    assert_int_equal(f.st.target_y, 1);
    /* Target 0.5 m to the left (bearing π/2 > 20°): turn first, at Ω_max. */
    assert_float_equal(t.v_mps, 0.0f, EPS);
    assert_float_equal(t.omega_radps, 0.66f, EPS);
    /* Facing north, Eq. 3.3 drives: v = min(10 · 0.5, V_max). */
    f.s.heading_rad = FW_HALF_PI;
    const body_twist_t t2 = step(&f);
    assert_float_equal(t2.v_mps, 0.5f, EPS);
    assert_float_equal(t2.omega_radps, 0.0f, 1e-4f);
}

static void test_horizontal_scan_goes_east_first(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_HORIZONTAL);
    const body_twist_t t = step(&f);
    assert_int_equal(f.st.dir, RASTER_SCAN_EAST);
    assert_int_equal(f.st.target_x, 1);
    assert_int_equal(f.st.target_y, 0);
    assert_float_equal(t.v_mps, 0.5f, EPS);
    assert_float_equal(t.omega_radps, 0.0f, EPS);
}

static void test_an_obstacle_to_the_north_sends_a_vertical_scan_south(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    f.s.ir[3] = 0.7f; /* bearing 90° = north at heading 0; 0.159 m < 0.25 m */
    step(&f);
    assert_int_equal(f.st.dir, RASTER_SCAN_SOUTH);
    assert_int_equal(f.st.target_y, -1);
}

static void test_an_obstacle_beyond_the_clearance_does_not_block(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    f.s.ir[3] = 0.4f; /* 0.318 m > 0.25 m */
    step(&f);
    assert_int_equal(f.st.dir, RASTER_SCAN_NORTH);
}

static void test_visited_cells_are_skipped_in_order(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    raster_scan_mark(&f.st, 0, 1);  /* north */
    raster_scan_mark(&f.st, 0, -1); /* south */
    step(&f);
    assert_int_equal(f.st.dir, RASTER_SCAN_EAST);
    setup(&f, RASTER_SCAN_VERTICAL);
    raster_scan_mark(&f.st, 0, 1);
    raster_scan_mark(&f.st, 0, -1);
    f.s.ir[0] = 0.7f; /* east blocked at heading 0 */
    step(&f);
    assert_int_equal(f.st.dir, RASTER_SCAN_WEST);
    assert_int_equal(f.fake.random_calls, 0);
}

static void test_reaching_the_cell_centre_moves_on_to_the_next_cell(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    f.s.heading_rad = FW_HALF_PI;
    step(&f);
    f.s.position.y_m = Y0 + 0.42f; /* 8 cm short of (0, 1)'s centre: reached */
    step(&f);
    assert_true(raster_scan_visited(&f.st, 0, 1));
    assert_int_equal(f.st.target_y, 2);
    assert_int_equal(f.st.moves, 2);
    f.s.position.y_m = Y0 + 0.8f; /* 0.2 m short of (0, 2)'s centre: on its way */
    step(&f);
    assert_int_equal(f.st.target_y, 2);
    f.s.position.y_m = Y0 + 1.05f; /* past the centre line inside the cell */
    f.s.position.x_m = X0 + 0.15f;
    step(&f);
    assert_int_equal(f.st.target_y, 3);
}

/* Teleport the robot to each move's target and record the directions. */
static void test_an_open_map_is_swept_in_a_boustrophedon_up_to_its_edges(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    step(&f);
    unsigned north = 0, east = 0, south = 0;
    for (;;) { /* up to the map's top row, y = 31 */
        if (f.st.dir != RASTER_SCAN_NORTH) break;
        north++;
        place(&f, f.st.target_x, f.st.target_y);
        step(&f);
    }
    assert_int_equal(north, 31);
    assert_int_equal(f.st.dir, RASTER_SCAN_EAST); /* north off the map, south visited */
    place(&f, f.st.target_x, f.st.target_y);
    step(&f);
    east++;
    while (f.st.dir == RASTER_SCAN_SOUTH) { /* down the whole next column */
        south++;
        place(&f, f.st.target_x, f.st.target_y);
        step(&f);
    }
    assert_int_equal(south, 63);
    assert_int_equal(f.st.dir, RASTER_SCAN_EAST);
    assert_int_equal(f.st.target_x, 2);
    place(&f, f.st.target_x, f.st.target_y);
    step(&f);
    assert_int_equal(f.st.dir, RASTER_SCAN_NORTH); /* and up the third */
    assert_int_equal(east, 1);
    assert_int_equal(f.fake.random_calls, 0);
    assert_int_equal(f.st.visited_count, 32u + 64u + 1u);
}

static void test_a_gap_ahead_gives_the_move_up_and_marks_its_cell(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_HORIZONTAL);
    step(&f); /* east, facing it */
    assert_int_equal(f.st.dir, RASTER_SCAN_EAST);
    f.s.gap[HAL_GAP_FRONT] = true;
    step(&f);
    assert_true(raster_scan_visited(&f.st, 1, 0));
    assert_int_equal(f.st.dir, RASTER_SCAN_WEST);
    assert_int_equal(f.st.target_x, -1);
}

static void test_a_gap_behind_blocks_the_direction_behind(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_HORIZONTAL);
    f.s.heading_rad = FW_PI; /* facing west; east is behind */
    f.s.gap[HAL_GAP_BACK] = true;
    step(&f);
    assert_true(raster_scan_visited(&f.st, 1, 0));
    assert_int_equal(f.st.dir, RASTER_SCAN_WEST);
}

static void test_with_no_direction_available_it_draws_a_random_free_one_and_keeps_it(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    raster_scan_mark(&f.st, 0, 1);
    raster_scan_mark(&f.st, 0, -1);
    raster_scan_mark(&f.st, 1, 0);
    raster_scan_mark(&f.st, -1, 0);
    f.s.ir[3] = 0.7f; /* north blocked: candidates south, east, west */
    const uint32_t word = 0x99999900u; /* unit 0.6 → index 1 of 3: east */
    hal_fake_script_random(&f.fake, &word, 1u);
    step(&f);
    assert_int_equal(f.fake.random_calls, 1);
    assert_int_equal(f.st.dir, RASTER_SCAN_EAST);
    assert_true(f.st.random_run);
    assert_int_equal(f.st.random_moves, 1);
    /* At (1, 0), with its neighbours visited, it carries on east undrawn. */
    f.s.ir[3] = 0.0f;
    raster_scan_mark(&f.st, 1, 1);
    raster_scan_mark(&f.st, 1, -1);
    raster_scan_mark(&f.st, 2, 0);
    place(&f, 1, 0);
    step(&f);
    assert_int_equal(f.fake.random_calls, 1);
    assert_int_equal(f.st.dir, RASTER_SCAN_EAST);
    assert_int_equal(f.st.target_x, 2);
    assert_int_equal(f.st.random_moves, 2);
    /* Unvisited cells again: the ordered check wins over the random run. */
    place(&f, 2, 0);
    step(&f);
    assert_int_equal(f.st.dir, RASTER_SCAN_NORTH);
    assert_false(f.st.random_run);
}

static void test_boxed_in_on_every_side_it_waits_without_drawing(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    f.s.ir[0] = 0.7f; /* east  */
    f.s.ir[3] = 0.7f; /* north */
    f.s.ir[6] = 0.7f; /* west  */
    f.s.ir[9] = 0.7f; /* south */
    const body_twist_t t = step(&f);
    assert_false(f.st.moving);
    assert_int_equal(f.st.moves, 0);
    assert_int_equal(f.fake.random_calls, 0);
    assert_float_equal(t.v_mps, 0.0f, 0.0f);
    assert_float_equal(t.omega_radps, 0.0f, 0.0f);
    f.s.ir[3] = 0.0f; /* north clears: it goes */
    step(&f);
    assert_int_equal(f.st.dir, RASTER_SCAN_NORTH);
}

static void test_a_wall_beside_a_lane_does_not_block_it(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    f.s.heading_rad = FW_HALF_PI; /* facing north, a wall 0.16 m to the east */
    f.s.ir[9] = 0.7f;             /* abeam right */
    f.s.ir[10] = 0.6f;            /* 60° right, 0.21 m */
    step(&f);
    assert_int_equal(f.st.dir, RASTER_SCAN_NORTH);
}

static void test_a_direction_given_up_is_not_drawn_again_from_the_same_cell(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    raster_scan_mark(&f.st, 0, 1);
    raster_scan_mark(&f.st, 0, -1);
    raster_scan_mark(&f.st, 1, 0);
    raster_scan_mark(&f.st, -1, 0);
    const uint32_t words[2] = { 0xC0000000u, 0xC0000000u }; /* unit 0.75 */
    hal_fake_script_random(&f.fake, words, 2u);
    step(&f); /* of N, S, E, W: index 3, west */
    assert_int_equal(f.st.dir, RASTER_SCAN_WEST);
    f.s.ir[6] = 0.7f; /* something appears to the west: given up */
    step(&f);
    f.s.ir[6] = 0.0f; /* and goes, but west has failed from this cell */
    step(&f);
    assert_int_equal(f.fake.random_calls, 2);
    assert_int_equal(f.st.dir, RASTER_SCAN_EAST); /* of N, S, E: index 2 */
    assert_int_equal(f.st.failed, 1u << RASTER_SCAN_WEST);
}

static void test_a_move_that_cannot_finish_is_given_up_after_its_timeout(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    step(&f); /* north, at 50 ms; the robot never moves */
    const unsigned n = f.cfg.move_timeout_ms / TICK_MS;
    for (unsigned k = 1; k < n; ++k) {
        step(&f);
        assert_int_equal(f.st.dir, RASTER_SCAN_NORTH);
    }
    step(&f);
    assert_true(raster_scan_visited(&f.st, 0, 1)); /* unreachable: not tried again */
    assert_int_equal(f.st.dir, RASTER_SCAN_SOUTH);
    assert_int_equal(f.st.moves, 2);
}

static void test_an_obstacle_appearing_on_the_way_gives_the_move_up_and_marks_its_cell(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    f.s.heading_rad = FW_HALF_PI;
    step(&f);
    f.s.ir[0] = 0.7f; /* something ahead, 0.159 m */
    step(&f);
    assert_true(raster_scan_visited(&f.st, 0, 1));
    assert_int_equal(f.st.dir, RASTER_SCAN_SOUTH);
}

static void test_blocked_gives_the_move_up_and_after_a_wait_retries_every_way(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f, RASTER_SCAN_VERTICAL);
    step(&f); /* north */
    raster_scan_blocked(&f.st);
    assert_false(f.st.moving);
    assert_true(raster_scan_visited(&f.st, 0, 1));
    assert_int_equal(f.st.failed, 1u << RASTER_SCAN_NORTH);
    raster_scan_blocked(&f.st); /* a stall while waiting: every way again */
    assert_int_equal(f.st.failed, 0u);
}

static void test_dispatch_runs_both_raster_scans(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    const bhv_config_t cfg = bhv_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    sense_t s = { 0 };
    const neighbours_t none = { .count = 0u, .replaced = 0u };
    const target_reaching_config_t reach = target_reaching_default_config();
    const bhv_test_ctx_t ctx = { &fake.hal, &s, &none, &drive, &cfg, &reach, NULL };
    bhv_state_t st;
    bhv_output_t out;
    assert_true(bhv_implemented(BHV_RASTER_H));
    assert_true(bhv_implemented(BHV_RASTER_V));
    assert_true(bhv_test_enter(&st, BHV_RASTER_H, &ctx));
    bhv_test_step(&st, &ctx, &out);
    assert_int_equal(st.u.raster_h.dir, RASTER_SCAN_EAST);
    assert_float_equal(out.cmd.v_mps, 0.5f, EPS);
    assert_true(out.avoid_collisions);
    assert_true(out.avoid_gaps);
    assert_true(bhv_test_enter(&st, BHV_RASTER_V, &ctx));
    bhv_test_step(&st, &ctx, &out);
    assert_int_equal(st.u.raster_v.dir, RASTER_SCAN_NORTH);
    assert_float_equal(out.cmd.v_mps, 0.0f, EPS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_first_step_marks_the_robots_cell_and_only_it),
        cmocka_unit_test(test_cells_are_half_metre_squares_centred_on_the_entry_point),
        cmocka_unit_test(test_cells_outside_the_map_count_as_visited_and_are_never_marked),
        cmocka_unit_test(test_the_orders_are_north_south_east_west_and_east_west_north_south),
        cmocka_unit_test(test_vertical_scan_goes_north_first_turning_on_the_spot),
        cmocka_unit_test(test_horizontal_scan_goes_east_first),
        cmocka_unit_test(test_an_obstacle_to_the_north_sends_a_vertical_scan_south),
        cmocka_unit_test(test_an_obstacle_beyond_the_clearance_does_not_block),
        cmocka_unit_test(test_visited_cells_are_skipped_in_order),
        cmocka_unit_test(test_reaching_the_cell_centre_moves_on_to_the_next_cell),
        cmocka_unit_test(test_an_open_map_is_swept_in_a_boustrophedon_up_to_its_edges),
        cmocka_unit_test(test_a_gap_ahead_gives_the_move_up_and_marks_its_cell),
        cmocka_unit_test(test_a_gap_behind_blocks_the_direction_behind),
        cmocka_unit_test(test_with_no_direction_available_it_draws_a_random_free_one_and_keeps_it),
        cmocka_unit_test(test_boxed_in_on_every_side_it_waits_without_drawing),
        cmocka_unit_test(test_a_wall_beside_a_lane_does_not_block_it),
        cmocka_unit_test(test_a_direction_given_up_is_not_drawn_again_from_the_same_cell),
        cmocka_unit_test(test_a_move_that_cannot_finish_is_given_up_after_its_timeout),
        cmocka_unit_test(test_an_obstacle_appearing_on_the_way_gives_the_move_up_and_marks_its_cell),
        cmocka_unit_test(test_blocked_gives_the_move_up_and_after_a_wait_retries_every_way),
        cmocka_unit_test(test_dispatch_runs_both_raster_scans),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
