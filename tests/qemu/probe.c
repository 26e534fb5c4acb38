/* Probe images that prove the QEMU test harness and the board runtime
 * catch a bad run. QEMU_PROBE_MODE selects one:
 *   QEMU_PROBE_EXIT_STATUS - prints a perfect smoke transcript, then exits 3
 *   QEMU_PROBE_HANG        - prints a perfect smoke transcript, never exits
 *   QEMU_PROBE_HARDFAULT   - executes an undefined instruction */
#include <stdint.h>

#include "console.h"
#include "fmt.h"

#define QEMU_PROBE_EXIT_STATUS 1
#define QEMU_PROBE_HANG 2
#define QEMU_PROBE_HARDFAULT 3

#ifndef QEMU_PROBE_TICKS
#error "define QEMU_PROBE_TICKS (the smoke test's tick count)"
#endif
#define QEMU_PROBE_FAILURE_STATUS 3   /* what the exit-status probe returns */

#ifndef QEMU_PROBE_MODE
#error "define QEMU_PROBE_MODE"
#endif

#if QEMU_PROBE_MODE == QEMU_PROBE_EXIT_STATUS || QEMU_PROBE_MODE == QEMU_PROBE_HANG
static void probe_fake_transcript(void)
{
    fmt_line_t line;
    for (uint32_t tick = 1u; tick <= (uint32_t)QEMU_PROBE_TICKS; ++tick) {
        fmt_init(&line);
        fmt_str(&line, "tick ");
        fmt_u32(&line, tick);
        fmt_str(&line, " wheels L=0 R=0 mrad/s");
        console_line(&line);
    }
    fmt_init(&line);
    fmt_str(&line, "swarmhh smoke: ");
    fmt_u32(&line, (uint32_t)QEMU_PROBE_TICKS);
    fmt_str(&line, " ticks OK");
    console_line(&line);
}
#endif

int main(void)
{
#if QEMU_PROBE_MODE == QEMU_PROBE_EXIT_STATUS
    probe_fake_transcript();
    return QEMU_PROBE_FAILURE_STATUS;
#elif QEMU_PROBE_MODE == QEMU_PROBE_HANG
    probe_fake_transcript();
    for (;;) {
        __asm__ volatile("" ::: "memory"); /* spin: no exit, no WFI sleep */
    }
#elif QEMU_PROBE_MODE == QEMU_PROBE_HARDFAULT
    console_str("probe: executing UDF");
    __asm__ volatile("udf #0");
    console_str("probe: UDF did not fault");
    return 0;
#else
#error "unknown QEMU_PROBE_MODE"
#endif
}
