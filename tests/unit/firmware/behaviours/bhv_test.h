/* Test support for the behaviour tests: a ctx in the shape the tests set up
 * (a HAL for randomness and the robot id, the whole configuration), and
 * calls that build the real bhv_ctx_t (bhv.h), run the registry and apply
 * the gripper and LED the output asks for to the HAL, as robot.c does, so
 * a test can check the fake HAL's actuators. */
#ifndef SWARMHH_TESTS_BHV_TEST_H
#define SWARMHH_TESTS_BHV_TEST_H

#include "behaviours/heuristic.h"
#include "util/fw_random.h"

typedef struct bhv_test_ctx {
    const hal_t *hal;
    const sense_t *sense;
    const neighbours_t *neighbours;
    const diff_drive_config_t *drive;
    const bhv_config_t *cfg;
    const target_reaching_config_t *reach;
    const bhv_inbox_t *inbox;
} bhv_test_ctx_t;

/* A random source over `hal`, valid until the next call (tests are single
 * threaded and use it at once). */
static inline const fw_rng_t *bhv_test_rng(const hal_t *hal)
{
    static fw_rng_t rng;
    rng = fw_rng_from_hal(hal);
    return &rng;
}

static inline bhv_ctx_t bhv_test_ctx(const bhv_test_ctx_t *t, bhv_id_t running)
{
    const bhv_ctx_t c = { .sense = t->sense,
                          .neighbours = t->neighbours,
                          .drive = t->drive,
                          .reach = t->reach,
                          .inbox = t->inbox,
                          .rng = bhv_test_rng(t->hal),
                          .robot_id = hal_robot_id(t->hal),
                          .heuristic = (int8_t)running };
    return c;
}

/* What robot.c does with an output's gripper and LED. */
static inline void bhv_test_apply(const hal_t *hal, const bhv_output_t *out)
{
    if (out->gripper == BHV_GRIPPER_CONNECT) {
        (void)hal_gripper_connect(hal);
    } else if (out->gripper == BHV_GRIPPER_RELEASE) {
        hal_gripper_disconnect(hal);
    }
    if (out->led_set) {
        hal_led_set(hal, out->led);
    }
}

static inline bool bhv_test_enter(bhv_state_t *st, bhv_id_t id, const bhv_test_ctx_t *t)
{
    const bhv_ctx_t c = bhv_test_ctx(t, id);
    return bhv_enter(st, id, t->cfg, &c);
}

static inline void bhv_test_step(bhv_state_t *st, const bhv_test_ctx_t *t, bhv_output_t *out)
{
    const bhv_ctx_t c = bhv_test_ctx(t, st->id);
    bhv_step(st, t->cfg, &c, out);
    bhv_test_apply(t->hal, out);
}

static inline void bhv_test_exit(bhv_state_t *st, const bhv_test_ctx_t *t)
{
    const bhv_ctx_t c = bhv_test_ctx(t, st->id);
    bhv_output_t out;
    bhv_exit(st, t->cfg, &c, &out);
    bhv_test_apply(t->hal, &out);
}

#endif /* SWARMHH_TESTS_BHV_TEST_H */
