/* Instruction counting on the mps2-an386 image under QEMU, the method of
 * tick_cost.c (whose header says why it is exact): with `qemu-system-arm
 * -icount shift=0` one instruction is one ns of the virtual clock, and the
 * core's SysTick, on the 25 MHz processor clock, counts once per 40
 * instructions. A spin loop of a known count checks the scale. */
#ifndef SWARMHH_BENCH_BOARD_BENCH_CLOCK_H
#define SWARMHH_BENCH_BOARD_BENCH_CLOCK_H

#include <stdbool.h>
#include <stdint.h>

/* The core's SysTick (ARMv7-M ARM, B3.3.2). */
#define BENCH_REG(addr) (*(volatile uint32_t *)(uintptr_t)(addr))
#define BENCH_SYST_CSR BENCH_REG(0xE000E010u)   /* control and status */
#define BENCH_SYST_RVR BENCH_REG(0xE000E014u)   /* reload value */
#define BENCH_SYST_CVR BENCH_REG(0xE000E018u)   /* current value; a write clears it */
#define BENCH_SYST_CSR_ENABLE (1u << 0)
#define BENCH_SYST_CSR_CLKSOURCE_CPU (1u << 2)  /* the processor clock, not the reference clock */
#define BENCH_SYST_MASK 0x00FFFFFFu             /* the counter's 24 bits */

/* QEMU's mps2-an386: SYSCLK 25 MHz (hw/arm/mps2.c); -icount shift=0: one
 * instruction per ns. So one SysTick count is 40 instructions. */
#define BENCH_CPU_HZ 25000000u
#define BENCH_NS_PER_INSTRUCTION 1u
#define BENCH_INSTRUCTIONS_PER_COUNT (1000000000u / BENCH_CPU_HZ / BENCH_NS_PER_INSTRUCTION)

#define BENCH_CALIBRATION_LOOPS 5000000u  /* the spin loop's iterations: 10 M instructions */
#define BENCH_CALIBRATION_TOLERANCE 100u  /* instructions off that still mean -icount shift=0 */

static inline void bench_systick_start(void)
{
    BENCH_SYST_CSR = 0u;
    BENCH_SYST_RVR = BENCH_SYST_MASK;   /* the longest period: 2^24 counts */
    BENCH_SYST_CVR = 0u;                /* reloads on the next count */
    BENCH_SYST_CSR = BENCH_SYST_CSR_CLKSOURCE_CPU | BENCH_SYST_CSR_ENABLE; /* no interrupt */
}

static inline uint32_t bench_now(void) { return BENCH_SYST_CVR; }

/* Instructions between two readings of the down counter; a span must be
 * shorter than one period (2^24 counts: 671 M instructions). */
static inline uint32_t bench_instructions(uint32_t start, uint32_t end)
{
    return ((start - end) & BENCH_SYST_MASK) * BENCH_INSTRUCTIONS_PER_COUNT;
}

/* Exactly 2·n instructions: SUBS and BNE per iteration. */
static inline __attribute__((always_inline)) void bench_spin(uint32_t n)
{
    __asm__ volatile("1:\n\t"
                     "subs %0, %0, #1\n\t"
                     "bne 1b"
                     : "+r"(n)
                     :
                     : "cc");
}

/* The calibration: the spin loop's measured instructions into *measured;
 * true if they are the known count (the run is on -icount shift=0). */
static inline bool bench_calibrate(uint32_t *measured)
{
    const uint32_t expected = 2u * BENCH_CALIBRATION_LOOPS;
    const uint32_t t0 = bench_now();
    bench_spin(BENCH_CALIBRATION_LOOPS);
    *measured = bench_instructions(t0, bench_now());
    const uint32_t off = *measured > expected ? *measured - expected : expected - *measured;
    return off <= BENCH_CALIBRATION_TOLERANCE;
}

#endif /* SWARMHH_BENCH_BOARD_BENCH_CLOCK_H */
