/* Tests for firmware/perception/q_state.c: every bit of Table 5.1 against a
 * hand-built snapshot, its threshold from both sides, and combined states
 * whose index is worked out by hand. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "behaviours/collision_avoidance.h"
#include "perception/q_state.h"

/* A robot at the origin on a clean, empty, gap-free surface, alone. */
static sense_t empty_snapshot(void)
{
    sense_t s;
    memset(&s, 0, sizeof s);
    s.gripper = HAL_GRIPPER_OPEN;
    s.gripper_camera = HAL_LED_OFF;
    return s;
}

static neighbours_t alone(void)
{
    neighbours_t nb;
    neighbours_init(&nb);
    return nb;
}

static void add_neighbour(neighbours_t *nb, uint16_t id, float x_m, float y_m)
{
    const neighbour_t b = { .id = id, .heuristic = 0, .state = 0, .x_m = x_m, .y_m = y_m,
                            .heading_rad = 0.0f, .heard_ms = 0u };
    neighbours_heard(nb, &b, 0u);
}

/* The proximity an IR sensor reads for an object distance_m from the body (hal.h). */
static float proximity_at(float distance_m)
{
    return 1.0f - distance_m / HAL_IR_RANGE_M;
}

static uint16_t encode(const sense_t *s, const neighbours_t *nb, bool held)
{
    const q_state_config_t cfg = q_state_default_config();
    return q_state_encode(&cfg, s, nb, held);
}

static void test_defaults_are_r_avoid_and_the_radio_range(void **state)
{
    (void)state;
    const q_state_config_t cfg = q_state_default_config();
    assert_true(cfg.obstacle_within_m == collision_avoidance_default_config().r_avoid_m);
    assert_true(cfg.range_m == HAL_RADIO_RANGE_M);
    assert_true(cfg.dirt_min == 0.5f);
    assert_int_equal(Q_STATE_BITS, 13);
    assert_int_equal(Q_STATE_COUNT, 8192);
}

static void test_an_empty_snapshot_is_state_zero(void **state)
{
    (void)state;
    const sense_t s = empty_snapshot();
    const neighbours_t nb = alone();
    assert_int_equal(encode(&s, &nb, false), 0);
}

static void test_each_dirt_camera_sets_its_bit_above_the_threshold(void **state)
{
    (void)state;
    const neighbours_t nb = alone();
    const struct { hal_dirt_camera_t camera; q_state_bit_t bit; } cases[] = {
        { HAL_DIRT_FRONT, Q_STATE_DIRT_FRONT }, { HAL_DIRT_LEFT, Q_STATE_DIRT_LEFT },
        { HAL_DIRT_RIGHT, Q_STATE_DIRT_RIGHT }, { HAL_DIRT_BACK, Q_STATE_DIRT_BACK },
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        sense_t s = empty_snapshot();
        s.dirt[cases[c].camera] = 0.5f; /* exactly the threshold: not dirty */
        assert_int_equal(encode(&s, &nb, false), 0);
        s.dirt[cases[c].camera] = 0.51f;
        assert_int_equal(encode(&s, &nb, false), 1u << (unsigned)cases[c].bit);
    }
    assert_int_equal(Q_STATE_DIRT_FRONT, 0);
    assert_int_equal(Q_STATE_DIRT_LEFT, 1);
    assert_int_equal(Q_STATE_DIRT_RIGHT, 2);
    assert_int_equal(Q_STATE_DIRT_BACK, 3);
}

static void test_ir_rays_group_into_four_sectors_of_three(void **state)
{
    (void)state;
    /* Ray i faces i·30° CCW from ahead: front 330..30°, left 60..120°,
     * back 150..210°, right 240..300°. */
    const q_state_dir_t expected[HAL_IR_COUNT] = {
        Q_STATE_FRONT, Q_STATE_FRONT, Q_STATE_LEFT, Q_STATE_LEFT, Q_STATE_LEFT, Q_STATE_BACK,
        Q_STATE_BACK, Q_STATE_BACK, Q_STATE_RIGHT, Q_STATE_RIGHT, Q_STATE_RIGHT, Q_STATE_FRONT,
    };
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) {
        assert_int_equal(q_state_ir_sector(i), expected[i]);
    }
}

static void test_each_ir_ray_sets_its_sectors_obstacle_bit_within_r_avoid(void **state)
{
    (void)state;
    const neighbours_t nb = alone();
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) {
        const unsigned bit = (unsigned)Q_STATE_OBSTACLE_FRONT + (unsigned)q_state_ir_sector(i);
        sense_t s = empty_snapshot();
        s.ir[i] = proximity_at(0.47f); /* beyond R_avoid = 0.46 m */
        assert_int_equal(encode(&s, &nb, false), 0);
        s.ir[i] = proximity_at(0.45f);
        assert_int_equal(encode(&s, &nb, false), 1u << bit);
        s.ir[i] = 1.0f; /* touching */
        assert_int_equal(encode(&s, &nb, false), 1u << bit);
    }
    assert_int_equal(Q_STATE_OBSTACLE_FRONT, 4);
    assert_int_equal(Q_STATE_OBSTACLE_BACK, 7);
}

static void test_each_gap_sensor_sets_its_bit(void **state)
{
    (void)state;
    const neighbours_t nb = alone();
    sense_t s = empty_snapshot();
    s.gap[HAL_GAP_FRONT] = true;
    assert_int_equal(encode(&s, &nb, false), 1u << 8);
    s.gap[HAL_GAP_FRONT] = false;
    s.gap[HAL_GAP_BACK] = true;
    assert_int_equal(encode(&s, &nb, false), 1u << 9);
}

static void test_connection_is_our_gripper_or_being_held(void **state)
{
    (void)state;
    const neighbours_t nb = alone();
    sense_t s = empty_snapshot();
    assert_false(q_state_has(encode(&s, &nb, false), Q_STATE_CONNECTED));
    assert_int_equal(encode(&s, &nb, true), 1u << 10); /* a line's head: held, gripper open */
    s.gripper = HAL_GRIPPER_CONNECTED;
    assert_int_equal(encode(&s, &nb, false), 1u << 10);
    assert_int_equal(encode(&s, &nb, true), 1u << 10);
}

static void test_neighbours_code_zero_one_two_and_more_than_two(void **state)
{
    (void)state;
    const sense_t s = empty_snapshot();
    neighbours_t nb = alone();
    const unsigned expected[] = { 0u, 1u, 2u, 3u, 3u, 3u };
    for (uint16_t n = 0; n < 6u; ++n) {
        if (n > 0u) {
            add_neighbour(&nb, n, 1.0f * (float)n, -2.0f);
        }
        const uint16_t st = encode(&s, &nb, false);
        assert_int_equal(q_state_neighbours(st), expected[n]);
        assert_int_equal(st, expected[n] << 11); /* bits 11-12, 11 the low bit */
    }
}

static void test_neighbours_beyond_radio_range_do_not_count(void **state)
{
    (void)state;
    sense_t s = empty_snapshot();
    s.position = (hal_position_t){ .x_m = 10.0f, .y_m = 10.0f };
    neighbours_t nb = alone();
    add_neighbour(&nb, 1, 10.0f + 150.0f, 10.0f - 100.0f);   /* 180.3 m away */
    add_neighbour(&nb, 2, 10.0f + 160.0f, 10.0f + 130.0f);   /* 206.2 m away */
    assert_int_equal(q_state_neighbours(encode(&s, &nb, false)), 1);
}

static void test_combined_states_pack_as_table_5_1_orders_them(void **state)
{
    (void)state;
    sense_t s = empty_snapshot();
    neighbours_t nb = alone();
    /* Dirt ahead and behind, a wall on the left, a gap ahead, connected, two
     * neighbours: bits 0, 3, 5, 8, 10 and 2 << 11. */
    s.dirt[HAL_DIRT_FRONT] = 0.9f;
    s.dirt[HAL_DIRT_BACK] = 0.7f;
    s.dirt[HAL_DIRT_LEFT] = 0.2f;
    s.ir[3] = proximity_at(0.1f);
    s.ir[6] = proximity_at(0.5f); /* seen, but beyond R_avoid */
    s.gap[HAL_GAP_FRONT] = true;
    s.gripper = HAL_GRIPPER_CONNECTED;
    add_neighbour(&nb, 4, 0.7f, 0.0f);
    add_neighbour(&nb, 5, 1.4f, 0.0f);
    assert_int_equal(encode(&s, &nb, false), 1 + 8 + 32 + 256 + 1024 + 2 * 2048);

    /* Obstacles right and back, a gap behind, alone in the radio's reach. */
    s = empty_snapshot();
    nb = alone();
    s.ir[9] = proximity_at(0.2f);
    s.ir[7] = proximity_at(0.3f);
    s.gap[HAL_GAP_BACK] = true;
    assert_int_equal(encode(&s, &nb, false), 64 + 128 + 512);

    /* Everything at once is the last state. */
    for (unsigned d = 0; d < HAL_DIRT_COUNT; ++d) {
        s.dirt[d] = 1.0f;
    }
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) {
        s.ir[i] = 1.0f;
    }
    s.gap[HAL_GAP_FRONT] = true;
    s.gripper = HAL_GRIPPER_CONNECTED;
    for (uint16_t n = 1; n <= 4u; ++n) {
        add_neighbour(&nb, n, 0.0f, (float)n);
    }
    assert_int_equal(encode(&s, &nb, false), Q_STATE_COUNT - 1u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults_are_r_avoid_and_the_radio_range),
        cmocka_unit_test(test_an_empty_snapshot_is_state_zero),
        cmocka_unit_test(test_each_dirt_camera_sets_its_bit_above_the_threshold),
        cmocka_unit_test(test_ir_rays_group_into_four_sectors_of_three),
        cmocka_unit_test(test_each_ir_ray_sets_its_sectors_obstacle_bit_within_r_avoid),
        cmocka_unit_test(test_each_gap_sensor_sets_its_bit),
        cmocka_unit_test(test_connection_is_our_gripper_or_being_held),
        cmocka_unit_test(test_neighbours_code_zero_one_two_and_more_than_two),
        cmocka_unit_test(test_neighbours_beyond_radio_range_do_not_count),
        cmocka_unit_test(test_combined_states_pack_as_table_5_1_orders_them),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
