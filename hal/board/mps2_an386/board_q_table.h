/* The board's storage for the Q controller's table (controller/q.h: the
 * platform provides it, ctrl_env_t.storage). The board runs exactly one
 * robot (DESIGN.md invariant 3), so there is exactly one table: a static
 * buffer the linker script places in .noinit, the image's only large
 * object, sized at build time for BOARD_Q_TABLE_HEURISTICS heuristics. A
 * robot on another controller does not link this file and costs no table.
 *
 * It lives in the board layer, not in firmware/: the firmware has no
 * mutable statics (the firmware_library_has_no_mutable_statics check), and
 * how much RAM a controller gets, and where, is the platform's choice. */
#ifndef SWARMHH_BOARD_MPS2_AN386_BOARD_Q_TABLE_H
#define SWARMHH_BOARD_MPS2_AN386_BOARD_Q_TABLE_H

#include <stddef.h>

#include "controller/controller_ops.h"

#ifndef BOARD_Q_TABLE_HEURISTICS
#define BOARD_Q_TABLE_HEURISTICS 8u /* CMake's SWARMHH_BOARD_Q_HEURISTICS: q's default set, Table 7.2 */
#endif

/* The table's memory, for robot_init_with: room for any set of up to
 * BOARD_Q_TABLE_HEURISTICS heuristics (robot_q_storage_values(k) values,
 * robot_q_storage_counts() counts). Every call returns the same buffer:
 * hand it to one robot at a time. Its contents are undefined until the
 * controller's init fills them. */
ctrl_storage_t board_q_table_storage(void);

/* Bytes the buffer takes (HH_QTABLE_BYTES(BOARD_Q_TABLE_HEURISTICS)). */
size_t board_q_table_bytes(void);

#endif /* SWARMHH_BOARD_MPS2_AN386_BOARD_Q_TABLE_H */
