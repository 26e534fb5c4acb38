/* What the board's startup code offers the rest of the image: the process
 * exit statuses it uses and the main-stack high-water mark. */
#ifndef SWARMHH_BOARD_MPS2_AN386_STARTUP_H
#define SWARMHH_BOARD_MPS2_AN386_STARTUP_H

#include <stddef.h>

/* Exit statuses the image hands the host (semihost_exit). */
typedef enum board_exit {
    BOARD_EXIT_OK = 0,
    BOARD_EXIT_CHECK_FAILED = 1,   /* main's own checks found something wrong */
    BOARD_EXIT_HARDFAULT = 2,      /* HardFault (or an escalated fault) */
    BOARD_EXIT_UNEXPECTED_EXCEPTION = 3, /* an exception or IRQ nobody handles */
    BOARD_EXIT_COUNT
} board_exit_t;

/* Main stack reserved by the linker script [bytes]. */
size_t board_stack_size_bytes(void);

/* Deepest main-stack use since reset [bytes]: startup paints the reserve
 * with a pattern and this finds the lowest overwritten word. */
size_t board_stack_used_bytes(void);

#endif /* SWARMHH_BOARD_MPS2_AN386_STARTUP_H */
