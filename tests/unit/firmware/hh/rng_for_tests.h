/* The hh tests' own random numbers and a binomial bound: a generator that is
 * not the firmware's (xorshift32, Marsaglia 2003), uniforms, normals, and
 * |count − n p| ≤ 4.5 σ of Binomial(n, p) (a false failure has p ≈ 7e-6 per
 * count). Include after cmocka.h. */
#ifndef SWARMHH_TESTS_UNIT_FIRMWARE_HH_RNG_FOR_TESTS_H
#define SWARMHH_TESTS_UNIT_FIRMWARE_HH_RNG_FOR_TESTS_H

#include <math.h>
#include <stdint.h>

static inline uint32_t xorshift32(uint32_t *s)
{
    uint32_t x = *s;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *s = x;
    return x;
}

static inline double unit01(uint32_t *s)
{
    return (double)xorshift32(s) / 4294967296.0;
}

/* Standard normal by Irwin-Hall: the sum of 12 uniforms minus 6. */
static inline double normal01(uint32_t *s)
{
    double z = -6.0;
    for (int i = 0; i < 12; ++i) {
        z += unit01(s);
    }
    return z;
}

static inline void assert_binomial(unsigned count, unsigned n, double p)
{
    const double mean = (double)n * p;
    const double sd = sqrt((double)n * p * (1.0 - p));
    assert_true(fabs((double)count - mean) <= 4.5 * sd + 1e-9);
}

#endif /* SWARMHH_TESTS_UNIT_FIRMWARE_HH_RNG_FOR_TESTS_H */
