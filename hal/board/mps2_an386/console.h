/* The board's console: whole lines over semihosting. */
#ifndef SWARMHH_BOARD_MPS2_AN386_CONSOLE_H
#define SWARMHH_BOARD_MPS2_AN386_CONSOLE_H

#include "fmt.h"

/* Write the line and a newline (SYS_WRITE0 + SYS_WRITEC). */
void console_line(fmt_line_t *line);

/* Write a literal line and a newline. */
void console_str(const char *text);

#endif /* SWARMHH_BOARD_MPS2_AN386_CONSOLE_H */
