/* The robot's hardware facts: geometry, limits and sensor layout, defined
 * once on the HAL side (DESIGN.md invariant 9). The firmware's defaults
 * (motion/kinematics.c, behaviours/), the simulator (sim_host: body, sensor
 * and motor models) and the board HAL all read these; none of them may
 * define one of these numbers again.
 *
 * Each fact carries its unit in its name and its source beside it. Values
 * are single-precision literals: the simulator and the firmware both compute
 * in float with them, so changing a literal's spelling or type changes runs.
 *
 * Counts that are enum sentinels live in hal.h with their enum: the dirt
 * cameras are HAL_DIRT_COUNT (4, Fig. 3.5), the gap sensors HAL_GAP_COUNT. */
#ifndef SWARMHH_HAL_ROBOT_FACTS_H
#define SWARMHH_HAL_ROBOT_FACTS_H

/* ---- Body and drive (Table 3.1, §3.2.1) --------------------------------- */

#define HAL_BODY_RADIUS_M 0.3f      /* Table 3.1: radius (a body is 0.6 m wide, §3.3) */
#define HAL_WHEEL_RADIUS_M 0.167f   /* Table 3.1: R */
#define HAL_WHEEL_BASE_M 0.4f       /* Table 3.1: L, distance between the wheels */
#define HAL_V_MAX_MPS 0.5f          /* Table 3.1: V_max */
#define HAL_OMEGA_MAX_RADPS 0.66f   /* Table 3.1: Ω_max */
/* The motor limit hal.h's motor_set clamps to: V_max / R ≈ 2.994 rad/s. */
#define HAL_WHEEL_MAX_RADPS (HAL_V_MAX_MPS / HAL_WHEEL_RADIUS_M)

/* ---- Cleaning (Table 3.1, §3.2.1) --------------------------------------- */

#define HAL_CLEAN_RATE_MAX_M2PS 0.0745f  /* Table 3.1: maximum cleaning speed */
#define HAL_CLEAN_PASS_FRACTION 0.149f   /* §3.2.1: share of the dirt collected per pass at V_max */

/* ---- IR proximity ring (Fig. 3.3(b), Table 3.1) ------------------------- */

#define HAL_IR_COUNT 12u            /* Fig. 3.3(b): 12 IR proximity sensors */
#define HAL_IR_RANGE_M 0.53f        /* Table 3.1: IR sensing range, from the body surface */
/* Bearing step between neighbouring IR sensors [rad], CCW from straight
 * ahead: the 12 are spread evenly around the body, sensor 0 facing forward
 * (Fig. 3.3(b)). 2π/12, the float nearest to it. */
#define HAL_IR_SPACING_RAD 0.52359878f

/* ---- Dirt cameras and gap sensors (§3.2.2, Fig. 3.5) -------------------- */

#define HAL_DIRT_RANGE_M 0.6f       /* §3.2.2: cone radius from the centre */
/* Fig. 3.5: four 90° cones (front, left, back, right); this is each cone's
 * half-angle, π/4. */
#define HAL_DIRT_CONE_HALF_ANGLE_RAD 0.78539816f
/* Fig. 3.5 draws g_f and g_b under the front and back edge; the 0.25 m
 * offset from the centre along the heading is not a number in the thesis. */
#define HAL_GAP_SENSOR_OFFSET_M 0.25f

/* ---- Gripper (§3.2.2; not numbers in the thesis) ------------------------ */

/* The gripper holds a neighbour in front whose body surface is between
 * HAL_GRIPPER_MIN_GAP_M and HAL_GRIPPER_REACH_M from ours, so centres sit
 * 0.55–0.75 m apart. The 0.75 m is more than a gap's 0.67 m (§3.3): a docked
 * pair never has both centres over one gap. The minimum is 5 cm *inside*
 * touching: rigid bodies pressed together by the wheels still count. */
#define HAL_GRIPPER_REACH_M 0.15f
#define HAL_GRIPPER_MIN_GAP_M (-0.05f)
/* ... and whose centre is within this bearing of straight ahead [rad]. */
#define HAL_GRIPPER_ALIGN_RAD 0.2f

/* ---- Radio (Table 3.1, §3.2.3) ------------------------------------------ */

#define HAL_RADIO_RANGE_M 200.0f    /* Table 3.1: wireless communication range */

#endif /* SWARMHH_HAL_ROBOT_FACTS_H */
