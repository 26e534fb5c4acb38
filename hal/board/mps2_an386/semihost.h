/* Arm semihosting (Semihosting for AArch32 and AArch64, v2.0) on the
 * Cortex-M: console output and process exit through the debugger or, here,
 * QEMU's `-semihosting-config enable=on,target=native`.
 *
 * Without a semihosting host the BKPT 0xAB these calls execute escalates to
 * HardFault, so this module is for the QEMU image and debug builds only. */
#ifndef SWARMHH_BOARD_MPS2_AN386_SEMIHOST_H
#define SWARMHH_BOARD_MPS2_AN386_SEMIHOST_H

#include <stdint.h>

/* SYS_WRITE0: write a NUL-terminated string to the host console. */
void semihost_write0(const char *text);

/* SYS_WRITEC: write one character to the host console. */
void semihost_writec(char c);

/* End the run with a process exit status for the host. Status 0 uses
 * SYS_EXIT with ADP_Stopped_ApplicationExit, which QEMU maps to exit 0 on
 * AArch32. The A32/T32 SYS_EXIT cannot carry a status, so a non-zero one
 * uses SYS_EXIT_EXTENDED {ADP_Stopped_ApplicationExit, status}, which QEMU
 * (>= 5.0) maps to exit(status). Host exit statuses are 8 bits wide, so a
 * non-zero status whose low byte is 0 is sent as 1. Never returns. */
_Noreturn void semihost_exit(uint32_t status);

#endif /* SWARMHH_BOARD_MPS2_AN386_SEMIHOST_H */
