/* H5 / H6 Raster Scan (§4.3.6, Alg. 8): a boustrophedon sweep over a map
 * of visited cells, one cell at a time, trying north, south, east, west
 * (vertical, H6) or east, west, north, south (horizontal, H5). */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_RASTER_SCAN_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_RASTER_SCAN_H

#include <stdbool.h>
#include <stdint.h>

#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "perception/sense.h"
#include "behaviours/bhv.h"
#include "swarmhh/hal/hal.h"
#include "util/fw_random.h"

/* The visited map (Alg. 8's M_i): RASTER_SCAN_MAP_SIDE² cells, one bit
 * each, centred on where the heuristic was entered. */
#define RASTER_SCAN_MAP_SIDE 64
#define RASTER_SCAN_MAP_HALF (RASTER_SCAN_MAP_SIDE / 2)
#define RASTER_SCAN_MAP_BYTES ((RASTER_SCAN_MAP_SIDE * RASTER_SCAN_MAP_SIDE) / 8)

/* World directions (hal.h frame: north = +y, east = +x). */
typedef enum raster_scan_dir {
    RASTER_SCAN_NORTH = 0,
    RASTER_SCAN_SOUTH,
    RASTER_SCAN_EAST,
    RASTER_SCAN_WEST,
    RASTER_SCAN_DIR_COUNT
} raster_scan_dir_t;

/* Which way the lanes run. */
typedef enum raster_scan_axis {
    RASTER_SCAN_HORIZONTAL = 0,   /* H5: east, west, north, south */
    RASTER_SCAN_VERTICAL,         /* H6: north, south, east, west (§4.3.6) */
    RASTER_SCAN_AXIS_COUNT
} raster_scan_axis_t;

typedef struct raster_scan_config {
    float cell_m;                 /* side of a map cell = lane spacing */
    float obstacle_clear_m;       /* a direction is blocked by IR nearer than this */
    float sector_half_rad;        /* IR sensors within this of a direction look along it */
    float arrive_m;               /* a cell is reached within this of its centre */
    float drive_heading_rad;      /* above this heading error, turn on the spot first */
    uint32_t move_timeout_ms;     /* a move that takes longer is given up */
} raster_scan_config_t;

typedef struct raster_scan_state {
    raster_scan_axis_t axis;
    hal_position_t origin;        /* world position of cell (0, 0)'s centre */
    uint8_t visited[RASTER_SCAN_MAP_BYTES];
    uint32_t visited_count;
    bool moving;                  /* a target cell is set */
    int32_t cell_x, cell_y;       /* the cell the robot was last in */
    int32_t target_x, target_y;   /* the cell being moved to */
    raster_scan_dir_t dir;        /* the direction of the current move */
    bool random_run;              /* the current move is Alg. 8 line 11's */
    uint8_t failed;               /* bit d: a move in direction d was given up ... */
    int32_t failed_x, failed_y;   /* ... from this cell (cleared on leaving it) */
    uint32_t move_start_ms;
    uint32_t moves;               /* moves started since enter (for tests) */
    uint32_t random_moves;        /* of them, line 11's */
} raster_scan_state_t;

raster_scan_config_t raster_scan_default_config(void);

/* Alg. 8 line 1: the map empty, centred on the robot's position. */
void raster_scan_enter(raster_scan_state_t *st, raster_scan_axis_t axis, const sense_t *s);

/* The cell holding world point p (cell (0, 0) is centred on the origin). */
void raster_scan_cell_of(const raster_scan_state_t *st, const raster_scan_config_t *cfg,
                         hal_position_t p, int32_t *cx, int32_t *cy);

/* Whether cell (cx, cy) is visited; every cell outside the map is. */
bool raster_scan_visited(const raster_scan_state_t *st, int32_t cx, int32_t cy);

/* Mark a cell visited; cells outside the map are ignored. */
void raster_scan_mark(raster_scan_state_t *st, int32_t cx, int32_t cy);

/* The checking order of Alg. 8 line 6 for `axis`, position k in 0..3. */
raster_scan_dir_t raster_scan_order(raster_scan_axis_t axis, unsigned k);

/* The robot has made no progress (the dispatch's stall watch, after its
 * back-off): the move is given up and its cell marked visited; a robot
 * waiting boxed in tries every direction again. */
void raster_scan_blocked(raster_scan_state_t *st);

/* One control step: the body twist to command (before avoidance). Draws
 * line 11's random direction through `rng`. */
body_twist_t raster_scan_step(raster_scan_state_t *st, const raster_scan_config_t *cfg,
                              const target_reaching_config_t *reach,
                              const diff_drive_config_t *drive, const fw_rng_t *rng, const sense_t *s);

/* H5 and H6 Raster Scan for the registry (heuristic.h). */
extern const bhv_ops_t bhv_raster_h_ops;
extern const bhv_ops_t bhv_raster_v_ops;

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_RASTER_SCAN_H */
