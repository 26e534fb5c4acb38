/* Small float helpers shared by the firmware: constants, clamping, angle
 * wrapping. Single precision throughout (the Cortex-M4 FPU). */
#ifndef SWARMHH_FIRMWARE_UTIL_FW_MATH_H
#define SWARMHH_FIRMWARE_UTIL_FW_MATH_H

#define FW_PI 3.14159265f
#define FW_TWO_PI 6.28318531f
#define FW_HALF_PI 1.57079633f

static inline float fw_clampf(float x, float lo, float hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

static inline float fw_absf(float x) { return x < 0.0f ? -x : x; }

/* Wrap an angle [rad] into (-π, π]. Exact for any finite input reachable by
 * adding a few turns; loops at most a handful of times for |a| < 100 rad. */
float fw_wrap_angle(float a_rad);

#endif /* SWARMHH_FIRMWARE_UTIL_FW_MATH_H */
