/* Arm semihosting calls (BKPT 0xAB, operation in r0, argument in r1). */
#include "semihost.h"

#include <stdint.h>

/* Operation numbers (Semihosting v2.0, "Semihosting operations"). */
enum semihost_op {
    SEMIHOST_SYS_WRITEC = 0x03,
    SEMIHOST_SYS_WRITE0 = 0x04,
    SEMIHOST_SYS_EXIT = 0x18,
    SEMIHOST_SYS_EXIT_EXTENDED = 0x20,
};

/* Reason codes for SYS_EXIT (Semihosting v2.0, SYS_EXIT). */
#define SEMIHOST_ADP_STOPPED_APPLICATION_EXIT 0x20026u
#define SEMIHOST_ADP_STOPPED_RUN_TIME_ERROR_UNKNOWN 0x20023u

#define SEMIHOST_EXIT_STATUS_MASK 0xffu /* what a host process status keeps */

static uint32_t semihost_call(uint32_t op, uintptr_t arg)
{
    uint32_t ret;
    /* The host reads the argument block through r1, so memory the caller
     * wrote must be visible: hence the "memory" clobber. */
    __asm__ volatile("mov r0, %1\n\t"
                     "mov r1, %2\n\t"
                     "bkpt 0xab\n\t"
                     "mov %0, r0"
                     : "=r"(ret)
                     : "r"(op), "r"(arg)
                     : "r0", "r1", "memory");
    return ret;
}

void semihost_write0(const char *text)
{
    (void)semihost_call(SEMIHOST_SYS_WRITE0, (uintptr_t)text);
}

void semihost_writec(char c)
{
    (void)semihost_call(SEMIHOST_SYS_WRITEC, (uintptr_t)&c);
}

void semihost_exit(uint32_t status)
{
    if (status == 0u) {
        /* A32/T32 SYS_EXIT takes the reason code itself in r1. */
        (void)semihost_call(SEMIHOST_SYS_EXIT, SEMIHOST_ADP_STOPPED_APPLICATION_EXIT);
    } else {
        if ((status & SEMIHOST_EXIT_STATUS_MASK) == 0u) {
            status = 1u; /* would read as success on the host */
        }
        const uint32_t block[2] = { SEMIHOST_ADP_STOPPED_APPLICATION_EXIT, status };
        (void)semihost_call(SEMIHOST_SYS_EXIT_EXTENDED, (uintptr_t)block);
        /* A host without SYS_EXIT_EXTENDED: any reason other than
         * ApplicationExit still ends the run with a failure status. */
        (void)semihost_call(SEMIHOST_SYS_EXIT, SEMIHOST_ADP_STOPPED_RUN_TIME_ERROR_UNKNOWN);
    }
    for (;;) {
        /* No host answered: park the core. */
        __asm__ volatile("wfi");
    }
}
