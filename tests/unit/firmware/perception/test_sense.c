/* Tests for firmware/perception/sense.c: the snapshot holds what the HAL reads. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "hal_fake.h"
#include "perception/sense.h"

static void test_snapshot_copies_every_sensor(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    f.now_ms = 777u;
    f.ir[2] = 0.4f;
    f.gap[HAL_GAP_BACK] = true;
    f.dirt[HAL_DIRT_RIGHT] = 0.9f;
    f.position = (hal_position_t){ 3.0f, 4.0f };
    f.heading_rad = -1.0f;
    f.gripper = HAL_GRIPPER_CONNECTED;
    f.camera = HAL_LED_GREEN;
    sense_t s;
    sense_read(&f.hal, &s);
    assert_int_equal(s.now_ms, 777u);
    assert_float_equal(s.ir[2], 0.4f, 0.0f);
    assert_false(s.gap[HAL_GAP_FRONT]);
    assert_true(s.gap[HAL_GAP_BACK]);
    assert_float_equal(s.dirt[HAL_DIRT_RIGHT], 0.9f, 0.0f);
    assert_float_equal(s.position.y_m, 4.0f, 0.0f);
    assert_float_equal(s.heading_rad, -1.0f, 0.0f);
    assert_int_equal(s.gripper, HAL_GRIPPER_CONNECTED);
    assert_int_equal(s.gripper_camera, HAL_LED_GREEN);
}

static void test_total_dirt_sums_the_four_cameras(void **state)
{
    (void)state;
    sense_t s = { 0 };
    s.dirt[0] = 0.1f;
    s.dirt[1] = 0.2f;
    s.dirt[2] = 0.3f;
    s.dirt[3] = 0.4f;
    assert_float_equal(sense_total_dirt(&s), 1.0f, 1e-6f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_snapshot_copies_every_sensor),
        cmocka_unit_test(test_total_dirt_sums_the_four_cameras),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
