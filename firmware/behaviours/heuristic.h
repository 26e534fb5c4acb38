/* The heuristic repository: one list (BHV_REPOSITORY) yields the id enum,
 * the names, each heuristic's configuration and state, and the const ops
 * table the robot dispatches through (bhv.h). Numbering follows Table 7.1
 * (the 9-heuristic repository); the hyper-heuristic layer sees only
 * indices. The stall watch and edge escape (stall_watch.h) run here around
 * the heuristics that ask for them.
 *
 * Adding a heuristic: its own file pair (a state type, a config type and
 * its default-config function, and a `const bhv_ops_t`), its #include and
 * one line below, and its tests (firmware/README.md). */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_H

#include <stdbool.h>

#include "behaviours/action.h"
#include "behaviours/bhv.h"
#include "behaviours/bridging.h"
#include "behaviours/circling.h"
#include "behaviours/exploring.h"
#include "behaviours/flocking.h"
#include "behaviours/neighbourhood.h"
#include "behaviours/raster_scan.h"
#include "behaviours/stall_watch.h"
#include "behaviours/sweeping.h"
/* A unit-test build may register more heuristics: BHV_REPOSITORY_TEST_INCLUDE
 * names their header, BHV_REPOSITORY_TEST_EXTRA(X) their lines (see
 * tests/unit/firmware/behaviours/CMakeLists.txt). */
#ifdef BHV_REPOSITORY_TEST_INCLUDE
#include BHV_REPOSITORY_TEST_INCLUDE
#endif

/* X(ID, name, config type, default config, state type, ops), in Table 7.1's
 * order: the position is the id. After the nine, the action primitive
 * (action.h): no heuristic, the behaviour a controller over actions drives
 * (q:actions), which no set or fixed:NAME may name. */
#define BHV_REPOSITORY(X)                                                                                  \
    X(BRIDGING_H, bridging_h, bridging_config_t, bridging_default_config, bridging_state_t,              \
      bhv_bridging_h_ops)                                                                                  \
    X(SWEEPING, sweeping, sweeping_config_t, sweeping_default_config, sweeping_state_t, bhv_sweeping_ops) \
    X(EXPLORING, exploring, exploring_config_t, exploring_default_config, exploring_state_t,             \
      bhv_exploring_ops)                                                                                   \
    X(FLOCKING, flocking, flocking_config_t, flocking_default_config, flocking_state_t, bhv_flocking_ops) \
    X(CIRCLING, circling, circling_config_t, circling_default_config, circling_state_t, bhv_circling_ops) \
    X(RASTER_H, raster_h, raster_scan_config_t, raster_scan_default_config, raster_scan_state_t,         \
      bhv_raster_h_ops)                                                                                    \
    X(RASTER_V, raster_v, raster_scan_config_t, raster_scan_default_config, raster_scan_state_t,         \
      bhv_raster_v_ops)                                                                                    \
    X(NEIGHBOURHOOD, neighbourhood, neighbourhood_config_t, neighbourhood_default_config,                 \
      neighbourhood_state_t, bhv_neighbourhood_ops)                                                        \
    X(BRIDGING_V, bridging_v, bridging_config_t, bridging_default_config, bridging_state_t,              \
      bhv_bridging_v_ops)                                                                                  \
    X(ACTION, action, action_config_t, action_default_config, action_state_t, bhv_action_ops)            \
    BHV_REPOSITORY_TEST_EXTRA(X)

#ifndef BHV_REPOSITORY_TEST_EXTRA
#define BHV_REPOSITORY_TEST_EXTRA(X)
#endif

#define BHV_X_ENUM(ID, name, cfg_t, cfg_default, state_t, ops) BHV_##ID,
typedef enum bhv_id {
    BHV_REPOSITORY(BHV_X_ENUM)
    BHV_COUNT
} bhv_id_t;
#undef BHV_X_ENUM

/* Configuration of every heuristic (a member per heuristic, by name), and
 * of the stall watch. */
#define BHV_X_CONFIG(ID, name, cfg_t, cfg_default, state_t, ops) cfg_t name;
typedef struct bhv_config {
    BHV_REPOSITORY(BHV_X_CONFIG)
    stall_watch_config_t stall;
} bhv_config_t;
#undef BHV_X_CONFIG

/* The running heuristic's own state; one at a time. */
#define BHV_X_STATE(ID, name, cfg_t, cfg_default, state_t, ops) state_t name;
typedef struct bhv_state {
    bhv_id_t id;
    union {
        BHV_REPOSITORY(BHV_X_STATE)
    } u;
    stall_watch_t stall;                 /* the stall watch */
} bhv_state_t;
#undef BHV_X_STATE

bhv_config_t bhv_default_config(void);

/* The heuristic's name ("exploring"), or NULL for an id out of range. */
const char *bhv_name(bhv_id_t id);

/* The id named `name`, or BHV_COUNT if none is (or name is NULL). */
bhv_id_t bhv_from_name(const char *name);

/* The heuristic's ops table, or NULL for an id out of range. */
const bhv_ops_t *bhv_ops_of(bhv_id_t id);

/* Whether the repository has behaviour `id` (a heuristic or a primitive):
 * it can be entered and stepped. */
bool bhv_implemented(bhv_id_t id);

/* Whether `id` is a heuristic a controller may choose by id or name: it is
 * implemented and no primitive (BHV_FLAG_PRIMITIVE). */
bool bhv_heuristic(bhv_id_t id);

/* The ctx a heuristic call gets: `base` with the running heuristic's id. */
bhv_ctx_t bhv_ctx_for(const bhv_state_t *st, const bhv_ctx_t *base);

/* Start heuristic `id`; returns false (state untouched) if there is none. */
bool bhv_enter(bhv_state_t *st, bhv_id_t id, const bhv_config_t *cfg, const bhv_ctx_t *ctx);

/* One tick of the running heuristic: *out is filled whole. */
void bhv_step(bhv_state_t *st, const bhv_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out);

/* Leave the running heuristic: *out (filled whole) releases what it holds
 * (the gripper, the LED); the robot applies it before the next enter. */
void bhv_exit(bhv_state_t *st, const bhv_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out);

/* True while the heuristic must not be switched away from (an organism
 * over a gap, §5.4.2). */
bool bhv_locked(const bhv_state_t *st);

/* True while the heuristic is committed to a joint action (its ops'
 * engaged, bhv.h): a bridging line assembling or crossing. */
bool bhv_engaged(const bhv_state_t *st);

/* Whether heuristic `id` is cooperative (BHV_FLAG_COOPERATIVE). */
bool bhv_cooperative(bhv_id_t id);

/* Whether the running heuristic has the robot in organism mode (its ops'
 * organism; the gripper alone cannot tell: a line's head holds nobody). */
bool bhv_organism(const bhv_state_t *st);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_H */
