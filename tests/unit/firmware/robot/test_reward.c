/* Tests for firmware/robot/reward.c: Eq. 3.4 by hand under each reading of
 * L_t (GPS steps, odometry, odometry checked by GPS), a standing and a
 * driving robot with the simulator's sensor noise, and the credit of a
 * heuristic that started within an interval. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>

#include "robot/reward.h"

static const wheel_speeds_t kStill = { 0.0f, 0.0f };
static const wheel_speeds_t kFull = { HAL_WHEEL_MAX_RADPS, HAL_WHEEL_MAX_RADPS }; /* V_max straight */

/* The old reading, on which the Eq. 3.4 tests below by GPS positions rest. */
static reward_config_t gps_config(void)
{
    reward_config_t cfg = reward_default_config();
    cfg.motion = REWARD_MOTION_GPS_STEP;
    return cfg;
}

static sense_t at(uint32_t t_ms, float x, float dirt_each)
{
    sense_t s = { 0 };
    s.now_ms = t_ms;
    s.position.x_m = x;
    for (unsigned i = 0; i < HAL_DIRT_COUNT; ++i) {
        s.dirt[i] = dirt_each;
    }
    return s;
}

static void test_default_interval_is_table_4_2(void **state)
{
    (void)state;
    const reward_config_t cfg = reward_default_config();
    assert_int_equal(cfg.interval_ms, 40000u);
    assert_float_equal(cfg.cleaned_m2_per_m, 0.149f, 1e-6f);
    assert_int_equal(cfg.motion, REWARD_MOTION_ODOMETRY_GPS);
    assert_int_equal(cfg.check_updates, 20u); /* 1 s at 20 Hz */
    assert_true(cfg.check_updates <= REWARD_CHECK_MAX);
}

static void test_f_is_distance_times_dirt_over_time(void **state)
{
    (void)state;
    reward_config_t cfg = gps_config();
    cfg.interval_ms = 1000u;
    reward_t r;
    reward_init(&r, 0u);
    reward_interval_t done;
    /* 0.2 m at D = 0.5, then 0.3 m at D = 1.0: Σ L·D = 0.1 + 0.3 = 0.4 m */
    assert_false(reward_update(&r, &cfg, &(sense_t){ 0 }, kStill, &done));
    sense_t s1 = at(500u, 0.2f, 0.5f);
    assert_false(reward_update(&r, &cfg, &s1, kStill, &done));
    sense_t s2 = at(1000u, 0.5f, 1.0f);
    assert_true(reward_update(&r, &cfg, &s2, kStill, &done));
    assert_int_equal(done.interval, 0);
    assert_float_equal(done.f_mps, 0.4f, 1e-5f);          /* 0.4 m / 1 s */
    assert_float_equal(done.cleaned_m2, 0.4f * 0.149f, 1e-5f);
    assert_int_equal(r.interval, 1);
    assert_float_equal(r.sum_ld_m, 0.0f, 0.0f);
}

static void test_gps_jump_is_not_travel(void **state)
{
    (void)state;
    const reward_config_t cfg = gps_config();
    reward_t r;
    reward_init(&r, 0u);
    reward_interval_t done;
    sense_t s0 = at(0u, 0.0f, 1.0f);
    sense_t s1 = at(50u, 3.0f, 1.0f);
    reward_update(&r, &cfg, &s0, kStill, &done);
    reward_update(&r, &cfg, &s1, kStill, &done);
    assert_float_equal(r.sum_ld_m, 0.0f, 0.0f);
}

/* One interval of T = 10 s at 0.5 m/s over fully dirty ground except for
 * `still_from_ms`..`still_to_ms`, with a switch reported at `switch_ms`
 * (0: none); returns the closed interval. */
static reward_interval_t run_interval(reward_t *r, const reward_config_t *cfg, uint32_t switch_ms,
                                      uint32_t still_from_ms, uint32_t still_to_ms)
{
    reward_interval_t done = { 0 };
    float x_m = 0.0f;
    reward_init(r, 0u);
    for (uint32_t t_ms = 0u; t_ms <= cfg->interval_ms; t_ms += 50u) {
        if (t_ms > 0u && (t_ms <= still_from_ms || t_ms > still_to_ms)) {
            x_m += 0.025f;
        }
        if (switch_ms != 0u && t_ms == switch_ms) {
            reward_heuristic_switched(r, t_ms);
        }
        const sense_t s = at(t_ms, x_m, 1.0f);
        if (reward_update(r, cfg, &s, kStill, &done)) {
            break;
        }
    }
    return done;
}

static void test_a_heuristic_started_mid_interval_is_credited_with_its_own_part(void **state)
{
    (void)state;
    reward_config_t cfg = gps_config();
    cfg.interval_ms = 10000u;
    reward_t r;
    /* Still for the first 3 s (the previous heuristic's), then 0.5 m/s:
     * the interval's f is 0.35 m/s, the one that started at 3 s earned
     * 0.5 m/s over its 7 s. */
    const reward_interval_t done = run_interval(&r, &cfg, 3000u, 0u, 3000u);
    assert_float_equal(done.f_mps, 0.35f, 1e-4f);
    assert_float_equal(done.credited_f_mps, 0.5f, 1e-4f);
    /* Eq. by hand, as the credit reads it: (f·T − Σ L·D at 3 s) / 7 s. */
    const float want = (done.f_mps * 10000.0f * 0.001f - 0.0f) / (7000.0f * 0.001f);
    assert_float_equal(done.credited_f_mps, want, 0.0f);
    /* The next interval starts credited to the one running. */
    assert_int_equal(r.credit_start_ms, 0u);
    assert_float_equal(r.credit_start_ld_m, 0.0f, 0.0f);
}

/* At the Q learners' 1 s the bound is an eighth of the interval (125 ms),
 * not credit_min_ms: a heuristic applied 150 ms in is credited with its own
 * 850 ms; one applied 100 ms before the end is not scored on that alone. */
static void test_at_a_1_s_interval_a_switch_150_ms_in_is_credited_with_its_own_part(void **state)
{
    (void)state;
    reward_config_t cfg = gps_config();
    cfg.interval_ms = 1000u;
    assert_true(cfg.credit_min_ms > 150u);
    reward_t r;
    /* Still for the first 150 ms (the previous heuristic's), then 0.5 m/s. */
    const reward_interval_t done = run_interval(&r, &cfg, 150u, 0u, 150u);
    assert_float_equal(done.credited_f_mps, 0.5f, 1e-4f);
    assert_true(done.f_mps < 0.45f);
    const reward_interval_t late = run_interval(&r, &cfg, 900u, 0u, 150u);
    assert_float_equal(late.credited_f_mps, late.f_mps, 0.0f);
}

static void test_a_heuristic_that_ran_too_little_gets_the_whole_interval(void **state)
{
    (void)state;
    reward_config_t cfg = gps_config();
    cfg.interval_ms = 10000u;
    reward_t r;
    /* Switched 1 s before the end: under credit_min_ms (5 s). */
    const reward_interval_t late = run_interval(&r, &cfg, 9000u, 0u, 3000u);
    assert_true(10000u - 9000u < cfg.credit_min_ms);
    assert_float_equal(late.credited_f_mps, late.f_mps, 0.0f);
    /* No switch: the whole interval's f. */
    const reward_interval_t whole = run_interval(&r, &cfg, 0u, 0u, 3000u);
    assert_float_equal(whole.credited_f_mps, whole.f_mps, 0.0f);
    /* One that stood still all of its part (from 3 s) earns nothing,
     * although the interval's f does not. */
    const reward_interval_t idle = run_interval(&r, &cfg, 3000u, 2950u, 10000u);
    assert_true(idle.f_mps > 0.1f);
    assert_float_equal(idle.credited_f_mps, 0.0f, 1e-5f);
}

/* ---- The readings of L_t, with the simulator's noise ------------------- */

/* A deterministic normal source (xorshift32, Box–Muller) for sensor noise. */
typedef struct noise {
    uint32_t x;
} noise_t;

static float uniform01(noise_t *n)
{
    n->x ^= n->x << 13;
    n->x ^= n->x >> 17;
    n->x ^= n->x << 5;
    return ((float)(n->x >> 8) + 0.5f) * (1.0f / 16777216.0f);
}

static float normal(noise_t *n, float sigma)
{
    const float u1 = uniform01(n), u2 = uniform01(n);
    return sigma * sqrtf(-2.0f * logf(u1)) * cosf(6.2831853f * u2);
}

/* The simulator's noise (sim_host/sensors/sensing.hpp SensorNoise): GPS
 * σ = 1 cm per axis, dirt σ = 0.02 clamped to [0, 1]. */
#define GPS_SIGMA_M 0.01f
#define DIRT_SIGMA 0.02f

/* One interval of T = 40 s at 20 Hz: the robot's true x advances by
 * `step_m` a tick while its wheels are commanded `wheels`, over ground of
 * dirt fraction `dirt`; GPS and cameras noisy when `noisy`. Returns f. */
static float run_noisy(reward_motion_t motion, wheel_speeds_t wheels, float step_m, float dirt, bool noisy,
                       uint32_t seed)
{
    reward_config_t cfg = reward_default_config();
    cfg.motion = motion;
    noise_t n = { seed };
    reward_t r;
    reward_init(&r, 0u);
    reward_interval_t done = { 0 };
    for (uint32_t k = 0; k <= cfg.interval_ms / 50u; ++k) {
        sense_t s = { 0 };
        s.now_ms = k * 50u;
        s.position.x_m = 1.0f + step_m * (float)k + (noisy ? normal(&n, GPS_SIGMA_M) : 0.0f);
        s.position.y_m = 1.0f + (noisy ? normal(&n, GPS_SIGMA_M) : 0.0f);
        for (unsigned i = 0; i < HAL_DIRT_COUNT; ++i) {
            const float d = dirt + (noisy ? normal(&n, DIRT_SIGMA) : 0.0f);
            s.dirt[i] = d < 0.0f ? 0.0f : (d > 1.0f ? 1.0f : d);
        }
        if (reward_update(&r, &cfg, &s, wheels, &done)) {
            return done.f_mps;
        }
    }
    fail_msg("the interval did not close");
    return 0.0f;
}

/* A robot standing on fully dirty ground, its wheels still, with GPS and
 * camera noise. Fix-to-fix, GPS shows |Δp| ≈ σ√2·√(π/2) = 1.77 cm per tick,
 * 0.355 m/s, so the old reading pays it ≈ 0.355 × D ≈ 0.35 m/s (asserted in
 * (0.3, 0.4)) — 70 % of V_max, for standing. The odometric readings pay
 * exactly 0: the wheels were commanded 0, so L_t = 0 whatever GPS says (the
 * bound asserted is exact, not a tolerance: no noise reaches L_t). */
static void test_a_standing_robot_with_gps_noise_earns_nothing(void **state)
{
    (void)state;
    for (uint32_t seed = 1u; seed <= 5u; ++seed) {
        assert_float_equal(run_noisy(REWARD_MOTION_ODOMETRY_GPS, kStill, 0.0f, 1.0f, true, seed), 0.0f, 0.0f);
        assert_float_equal(run_noisy(REWARD_MOTION_ODOMETRY, kStill, 0.0f, 1.0f, true, seed), 0.0f, 0.0f);
        const float old = run_noisy(REWARD_MOTION_GPS_STEP, kStill, 0.0f, 1.0f, true, seed);
        assert_true(old > 0.3f && old < 0.4f);
    }
}

/* Driving straight at V_max over ground of D = 0.8: f = V_max · D = 0.4 m/s
 * (800 ticks of 25 mm in the 40 s; the 801st update, at t = 0, has no
 * command before it). With noise, the GPS check docks a tick only when 1 s
 * of GPS displacement falls 3 cm short of 0.5 m (≈ 2 % of ticks, by ≈ 1 %)
 * and the cameras' clamp at 1 moves D by < 0.1 %: within 1 % of V_max · D.
 * The old reading, on the same input, is paid for the noise: |0.025 m +
 * noise| per tick averages 0.0294 m, 0.59 m/s, so f ≈ 0.47 (asserted > 0.44). */
static void test_driving_at_v_max_over_dirty_ground_earns_v_max_times_d(void **state)
{
    (void)state;
    const float want = HAL_V_MAX_MPS * 0.8f;
    const float step_m = HAL_V_MAX_MPS * 0.05f;
    assert_float_equal(run_noisy(REWARD_MOTION_ODOMETRY_GPS, kFull, step_m, 0.8f, false, 1u), want, 1e-4f);
    assert_float_equal(run_noisy(REWARD_MOTION_ODOMETRY, kFull, step_m, 0.8f, false, 1u), want, 1e-4f);
    for (uint32_t seed = 1u; seed <= 5u; ++seed) {
        const float f = run_noisy(REWARD_MOTION_ODOMETRY_GPS, kFull, step_m, 0.8f, true, seed);
        assert_float_equal(f, want, 0.01f * want);
        const float old = run_noisy(REWARD_MOTION_GPS_STEP, kFull, step_m, 0.8f, true, seed);
        assert_true(old > 0.44f);
    }
}

/* Wheels turning at V_max while the body stays put (a robot pushing a wall):
 * odometry alone is paid V_max · D; checked by GPS, 1 s of displacement is
 * ≈ 1.8 cm of noise + 3 cm slack against 0.5 m of odometry, so it is paid
 * ≈ 10 % (asserted < 15 % of V_max · D). */
static void test_wheels_turning_against_a_wall_are_not_paid(void **state)
{
    (void)state;
    for (uint32_t seed = 1u; seed <= 5u; ++seed) {
        const float pure = run_noisy(REWARD_MOTION_ODOMETRY, kFull, 0.0f, 1.0f, true, seed);
        assert_true(pure > 0.48f);
        const float checked = run_noisy(REWARD_MOTION_ODOMETRY_GPS, kFull, 0.0f, 1.0f, true, seed);
        assert_true(checked < 0.15f * HAL_V_MAX_MPS);
    }
}

/* L_t at an update is the speed commanded at the previous one × Δt, as the
 * motors run it: clamped to HAL_WHEEL_MAX_RADPS, v = R (l + r) / 2; turning
 * on the spot is no travel. */
static void test_odometry_is_the_last_command_as_the_motors_run_it(void **state)
{
    (void)state;
    reward_config_t cfg = reward_default_config();
    cfg.motion = REWARD_MOTION_ODOMETRY;
    reward_t r;
    reward_init(&r, 0u);
    reward_interval_t done;
    sense_t s = at(0u, 0.0f, 1.0f);
    const wheel_speeds_t twice = { 2.0f * HAL_WHEEL_MAX_RADPS, 2.0f * HAL_WHEEL_MAX_RADPS };
    const wheel_speeds_t spin = { -HAL_WHEEL_MAX_RADPS, HAL_WHEEL_MAX_RADPS };
    const wheel_speeds_t back_half = { -0.5f * HAL_WHEEL_MAX_RADPS, -0.5f * HAL_WHEEL_MAX_RADPS };
    /* Each update counts the command of the one before it. */
    reward_update(&r, &cfg, &s, twice, &done);          /* no command before the first */
    assert_float_equal(r.sum_ld_m, 0.0f, 0.0f);
    s.now_ms = 100u;
    reward_update(&r, &cfg, &s, spin, &done);           /* `twice`: V_max (clamped) for 0.1 s */
    assert_float_equal(r.sum_ld_m, 0.05f, 1e-6f);
    s.now_ms = 200u;
    reward_update(&r, &cfg, &s, back_half, &done);      /* `spin`: on the spot, no travel */
    assert_float_equal(r.sum_ld_m, 0.05f, 1e-6f);
    s.now_ms = 300u;
    reward_update(&r, &cfg, &s, kStill, &done);         /* `back_half`: backwards at V_max / 2 */
    assert_float_equal(r.sum_ld_m, 0.075f, 1e-6f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_interval_is_table_4_2),
        cmocka_unit_test(test_f_is_distance_times_dirt_over_time),
        cmocka_unit_test(test_gps_jump_is_not_travel),
        cmocka_unit_test(test_at_a_1_s_interval_a_switch_150_ms_in_is_credited_with_its_own_part),
        cmocka_unit_test(test_a_heuristic_started_mid_interval_is_credited_with_its_own_part),
        cmocka_unit_test(test_a_heuristic_that_ran_too_little_gets_the_whole_interval),
        cmocka_unit_test(test_a_standing_robot_with_gps_noise_earns_nothing),
        cmocka_unit_test(test_driving_at_v_max_over_dirty_ground_earns_v_max_times_d),
        cmocka_unit_test(test_wheels_turning_against_a_wall_are_not_paid),
        cmocka_unit_test(test_odometry_is_the_last_command_as_the_motors_run_it),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
