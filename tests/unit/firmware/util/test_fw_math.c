/* Tests for firmware/util/fw_math.c. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "util/fw_math.h"

#define EPS 1e-5f

static void test_wrap_angle_lands_in_minus_pi_to_pi(void **state)
{
    (void)state;
    assert_float_equal(fw_wrap_angle(0.5f), 0.5f, EPS);
    assert_float_equal(fw_wrap_angle(3.0f * FW_HALF_PI), -FW_HALF_PI, EPS);
    assert_float_equal(fw_wrap_angle(-3.0f * FW_HALF_PI), FW_HALF_PI, EPS);
    assert_float_equal(fw_wrap_angle(7.0f), 7.0f - FW_TWO_PI, EPS);
    assert_float_equal(fw_wrap_angle(-FW_PI), FW_PI, EPS); /* −π maps to +π */
    assert_float_equal(fw_wrap_angle(FW_PI), FW_PI, EPS);
    assert_float_equal(fw_wrap_angle(10.0f * FW_TWO_PI + 0.25f), 0.25f, 1e-4f);
}

static void test_clamp_and_abs(void **state)
{
    (void)state;
    assert_float_equal(fw_clampf(2.0f, -1.0f, 1.0f), 1.0f, EPS);
    assert_float_equal(fw_clampf(-2.0f, -1.0f, 1.0f), -1.0f, EPS);
    assert_float_equal(fw_clampf(0.3f, -1.0f, 1.0f), 0.3f, EPS);
    assert_float_equal(fw_absf(-0.7f), 0.7f, EPS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_wrap_angle_lands_in_minus_pi_to_pi),
        cmocka_unit_test(test_clamp_and_abs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
