/* The one Q table of the board image, in .noinit (see board_q_table.h). */
#include "board_q_table.h"

#include <stdint.h>

#include "hh/hh_qtable.h"

_Static_assert(BOARD_Q_TABLE_HEURISTICS >= 1u && BOARD_Q_TABLE_HEURISTICS <= HH_QTABLE_HEURISTICS_MAX,
               "the Q table holds 1..HH_QTABLE_HEURISTICS_MAX heuristics");

/* hh_qtable.h's layout: Q(s, h) for every state and heuristic, then N(s). */
typedef struct board_q_table {
    float values[HH_QTABLE_VALUES(BOARD_Q_TABLE_HEURISTICS)];
    uint16_t counts[HH_QTABLE_STATES];
} board_q_table_t;

_Static_assert(sizeof(board_q_table_t) == HH_QTABLE_BYTES(BOARD_Q_TABLE_HEURISTICS),
               "the buffer is exactly the table hh_qtable.h describes");

/* The board's one robot's table (DESIGN.md invariant 3); not zeroed at
 * reset: hh_qtable_init writes all of it (mps2_an386.ld, .noinit). */
static board_q_table_t board_q_table __attribute__((section(".noinit.board_q_table")));

ctrl_storage_t board_q_table_storage(void)
{
    return (ctrl_storage_t){
        .values = board_q_table.values,
        .values_len = sizeof board_q_table.values / sizeof board_q_table.values[0],
        .counts = board_q_table.counts,
        .counts_len = sizeof board_q_table.counts / sizeof board_q_table.counts[0],
    };
}

size_t board_q_table_bytes(void) { return sizeof board_q_table; }
