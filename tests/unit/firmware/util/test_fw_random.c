/* Tests for firmware/util/fw_random.c over scripted HAL words. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "hal_fake.h"
#include "util/fw_random.h"

/* A random source over the fake HAL (fw_rng_from_hal), kept for the call. */
static const fw_rng_t *rng(hal_fake_t *fake)
{
    static fw_rng_t r;
    r = fw_rng_from_hal(&fake->hal);
    return &r;
}

static void test_a_source_from_the_hal_draws_the_hal_s_words_in_order(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    const uint32_t words[2] = { 7u, 0xFFFFFFFFu };
    hal_fake_script_random(&fake, words, 2u);
    const fw_rng_t r = fw_rng_from_hal(&fake.hal);
    assert_int_equal(fw_random_u32(&r), 7u);
    assert_int_equal(fw_random_u32(&r), 0xFFFFFFFFu);
    assert_int_equal(fake.random_calls, 2);
}

static void test_unit_maps_the_top_24_bits_into_zero_one(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    const uint32_t words[3] = { 0u, 0xFFFFFFFFu, 0x80000000u };
    hal_fake_script_random(&fake, words, 3);
    assert_float_equal(fw_random_unit(rng(&fake)), 0.0f, 0.0f);
    const float top = fw_random_unit(rng(&fake));
    assert_true(top < 1.0f);
    assert_float_equal(top, 16777215.0f / 16777216.0f, 0.0f);
    assert_float_equal(fw_random_unit(rng(&fake)), 0.5f, 0.0f);
}

static void test_range_scales_and_offsets(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    const uint32_t w = 0x80000000u;
    hal_fake_script_random(&fake, &w, 1);
    assert_float_equal(fw_random_range(rng(&fake), 2.0f, 4.0f), 3.0f, 1e-6f);
}

static void test_stream_mean_is_near_one_half(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    double sum = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const float u = fw_random_unit(rng(&fake));
        assert_true(u >= 0.0f && u < 1.0f);
        sum += u;
    }
    /* sd of the mean of n uniforms is 1/sqrt(12 n) ≈ 0.002; allow 5 sd */
    assert_true(sum / n > 0.49 && sum / n < 0.51);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_source_from_the_hal_draws_the_hal_s_words_in_order),
        cmocka_unit_test(test_unit_maps_the_top_24_bits_into_zero_one),
        cmocka_unit_test(test_range_scales_and_offsets),
        cmocka_unit_test(test_stream_mean_is_near_one_half),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
