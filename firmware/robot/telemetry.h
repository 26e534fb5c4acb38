/* Telemetry the firmware emits through the HAL: LCM-encoded proto/telemetry
 * messages about what the robot is doing (DESIGN.md invariant 8). */
#ifndef SWARMHH_FIRMWARE_ROBOT_TELEMETRY_H
#define SWARMHH_FIRMWARE_ROBOT_TELEMETRY_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/heuristic.h"
#include "robot/reward.h"
#include "swarmhh/hal/hal.h"

/* The heuristic in use and its lock (swarmhh_telemetry_robot_heuristic_t). */
void telemetry_heuristic(const hal_t *hal, uint32_t now_ms, bhv_id_t id, bool locked);

/* A finished reward interval (swarmhh_telemetry_interval_reward_t). */
void telemetry_interval_reward(const hal_t *hal, const reward_interval_t *done);

#endif /* SWARMHH_FIRMWARE_ROBOT_TELEMETRY_H */
