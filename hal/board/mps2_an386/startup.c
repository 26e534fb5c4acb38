/* Reset and exception entry for the Cortex-M4F on mps2-an386: the vector
 * table, Reset_Handler (FPU on, .data copied, .bss zeroed, stack painted,
 * main) and fault handlers that report over semihosting and exit non-zero.
 * Handler names follow CMSIS so debuggers and readers recognise them. */
#include "startup.h"

#include <stddef.h>
#include <stdint.h>

#include "console.h"
#include "fmt.h"
#include "semihost.h"

int main(void);

/* Symbols defined by mps2_an386.ld. */
extern uint32_t __data_start__[];
extern uint32_t __data_end__[];
extern const uint32_t __data_load__[];
extern uint32_t __bss_start__[];
extern uint32_t __bss_end__[];
extern uint32_t __stack_limit[];
extern uint32_t __stack_top[];

/* System Control Block registers (ARMv7-M ARM, B3.2.2). */
#define BOARD_REG(addr) (*(volatile uint32_t *)(uintptr_t)(addr))
#define BOARD_SCB_CFSR BOARD_REG(0xE000ED28u)  /* configurable fault status */
#define BOARD_SCB_HFSR BOARD_REG(0xE000ED2Cu)  /* HardFault status */
#define BOARD_SCB_MMFAR BOARD_REG(0xE000ED34u) /* MemManage fault address */
#define BOARD_SCB_BFAR BOARD_REG(0xE000ED38u)  /* BusFault address */
#define BOARD_SCB_CPACR BOARD_REG(0xE000ED88u) /* coprocessor access control */
#define BOARD_CPACR_CP10_CP11_FULL (0xFu << 20) /* FPU: full access, both privilege levels */

#define BOARD_STACK_PAINT 0xC0FFEE55u /* an unlikely stack word */
#define BOARD_STACK_PAINT_MARGIN_WORDS 16u /* left unpainted below the live frame */

/* Exception numbers (ARMv7-M ARM, B1.5.2) and the external IRQ lines QEMU
 * wires on AN385/AN386 (hw/arm/mps2.c: num-irq 32). */
enum board_exception {
    BOARD_EXC_RESET = 1,
    BOARD_EXC_NMI = 2,
    BOARD_EXC_HARDFAULT = 3,
    BOARD_EXC_MEMMANAGE = 4,
    BOARD_EXC_BUSFAULT = 5,
    BOARD_EXC_USAGEFAULT = 6,
    BOARD_EXC_SVCALL = 11,
    BOARD_EXC_DEBUGMON = 12,
    BOARD_EXC_PENDSV = 14,
    BOARD_EXC_SYSTICK = 15,
    BOARD_EXC_FIRST_IRQ = 16,
};
#define BOARD_IRQ_COUNT 32u
#define BOARD_VECTOR_COUNT (16u + BOARD_IRQ_COUNT)

/* Basic exception frame the core stacks (ARMv7-M ARM, B1.5.6); with the
 * FPU active the FP part follows it and is not needed here. */
enum board_frame_word {
    BOARD_FRAME_R0 = 0,
    BOARD_FRAME_R1,
    BOARD_FRAME_R2,
    BOARD_FRAME_R3,
    BOARD_FRAME_R12,
    BOARD_FRAME_LR,
    BOARD_FRAME_PC,
    BOARD_FRAME_XPSR,
    BOARD_FRAME_WORD_COUNT
};

_Noreturn void Reset_Handler(void);
void HardFault_Handler(void);
_Noreturn void board_unexpected_handler(void);
/* Extern only so HardFault_Handler's branch names a symbol no compiler
 * clone can rename. */
_Noreturn void board_fault_report(const uint32_t *frame);

/* Word 0 is the initial main stack pointer, the rest are handlers. */
typedef union board_vector {
    const uint32_t *stack_top;
    void (*handler)(void);
} board_vector_t;

#define BOARD_UNEXPECTED { .handler = board_unexpected_handler }
#define BOARD_UNEXPECTED_X4 BOARD_UNEXPECTED, BOARD_UNEXPECTED, BOARD_UNEXPECTED, BOARD_UNEXPECTED
#define BOARD_UNEXPECTED_X16 BOARD_UNEXPECTED_X4, BOARD_UNEXPECTED_X4, BOARD_UNEXPECTED_X4, BOARD_UNEXPECTED_X4

__attribute__((section(".isr_vector"), used))
const board_vector_t board_vector_table[BOARD_VECTOR_COUNT] = {
    [0] = { .stack_top = __stack_top },
    [BOARD_EXC_RESET] = { .handler = Reset_Handler },
    [BOARD_EXC_NMI] = BOARD_UNEXPECTED,
    [BOARD_EXC_HARDFAULT] = { .handler = HardFault_Handler },
    /* The configurable faults are disabled at reset and escalate to
     * HardFault; should code enable them, they report the same way. */
    [BOARD_EXC_MEMMANAGE] = { .handler = HardFault_Handler },
    [BOARD_EXC_BUSFAULT] = { .handler = HardFault_Handler },
    [BOARD_EXC_USAGEFAULT] = { .handler = HardFault_Handler },
    [BOARD_EXC_SVCALL] = BOARD_UNEXPECTED,
    [BOARD_EXC_DEBUGMON] = BOARD_UNEXPECTED,
    [BOARD_EXC_PENDSV] = BOARD_UNEXPECTED,
    [BOARD_EXC_SYSTICK] = BOARD_UNEXPECTED,
    [BOARD_EXC_FIRST_IRQ] = BOARD_UNEXPECTED_X16, BOARD_UNEXPECTED_X16,
};
_Static_assert(sizeof board_vector_table == 4u * BOARD_VECTOR_COUNT,
               "one 32-bit word per vector");
_Static_assert(BOARD_EXIT_COUNT <= 256, "host exit statuses are 8 bits wide");

static uint32_t board_ipsr(void)
{
    uint32_t ipsr;
    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    return ipsr & 0x1FFu;
}

static const char *board_exception_name(uint32_t number)
{
    switch (number) {
    case BOARD_EXC_NMI: return "NMI";
    case BOARD_EXC_HARDFAULT: return "HardFault";
    case BOARD_EXC_MEMMANAGE: return "MemManage";
    case BOARD_EXC_BUSFAULT: return "BusFault";
    case BOARD_EXC_USAGEFAULT: return "UsageFault";
    case BOARD_EXC_SVCALL: return "SVCall";
    case BOARD_EXC_DEBUGMON: return "DebugMonitor";
    case BOARD_EXC_PENDSV: return "PendSV";
    case BOARD_EXC_SYSTICK: return "SysTick";
    default: return number >= BOARD_EXC_FIRST_IRQ ? "IRQ" : "reserved";
    }
}

/* Builds the run's data image and hands over to main. Kept apart from
 * Reset_Handler so no compiled code runs before the FPU is enabled. */
__attribute__((noinline, noreturn)) static void board_start(void)
{
    /* GCC may turn these two loops into memcpy / memset calls; newlib's
     * are stateless, so they are safe before .data and .bss exist. */
    const uint32_t *src = __data_load__;
    for (uint32_t *dst = __data_start__; dst < __data_end__; ++dst) {
        *dst = *src++;
    }
    for (uint32_t *dst = __bss_start__; dst < __bss_end__; ++dst) {
        *dst = 0u;
    }

    /* Paint the unused stack so board_stack_used_bytes can find the
     * high-water mark. */
    uint32_t *sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    for (uint32_t *w = __stack_limit; w < sp - BOARD_STACK_PAINT_MARGIN_WORDS; ++w) {
        *w = BOARD_STACK_PAINT;
    }

    const int status = main();
    semihost_exit((uint32_t)status);
}

void Reset_Handler(void)
{
    /* The FPU resets disabled, so the first floating-point instruction
     * would fault: grant CP10/CP11 access and let the write take effect
     * (DSB, ISB) before anything compiled with -mfloat-abi=hard runs. */
    BOARD_SCB_CPACR |= BOARD_CPACR_CP10_CP11_FULL;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    board_start();
}

/* Called from HardFault_Handler with the stacked frame. */
void board_fault_report(const uint32_t *frame)
{
    const uint32_t exception = board_ipsr();
    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, "FAULT: ");
    fmt_str(&line, board_exception_name(exception));
    fmt_str(&line, " pc=");
    fmt_hex32(&line, frame[BOARD_FRAME_PC]);
    fmt_str(&line, " lr=");
    fmt_hex32(&line, frame[BOARD_FRAME_LR]);
    fmt_str(&line, " xpsr=");
    fmt_hex32(&line, frame[BOARD_FRAME_XPSR]);
    fmt_str(&line, " cfsr=");
    fmt_hex32(&line, BOARD_SCB_CFSR);
    fmt_str(&line, " hfsr=");
    fmt_hex32(&line, BOARD_SCB_HFSR);
    fmt_str(&line, " mmfar=");
    fmt_hex32(&line, BOARD_SCB_MMFAR);
    fmt_str(&line, " bfar=");
    fmt_hex32(&line, BOARD_SCB_BFAR);
    console_line(&line);
    semihost_exit(BOARD_EXIT_HARDFAULT);
}

/* Picks the stack the faulting code used (EXC_RETURN bit 2: 0 = MSP,
 * 1 = PSP) and passes its exception frame to board_fault_report. */
__attribute__((naked)) void HardFault_Handler(void)
{
    __asm__ volatile("tst lr, #4\n\t"
                     "ite eq\n\t"
                     "mrseq r0, msp\n\t"
                     "mrsne r0, psp\n\t"
                     "b board_fault_report");
}

void board_unexpected_handler(void)
{
    const uint32_t exception = board_ipsr();
    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, "FAULT: unexpected exception ");
    fmt_u32(&line, exception);
    fmt_str(&line, " (");
    fmt_str(&line, board_exception_name(exception));
    fmt_str(&line, ")");
    console_line(&line);
    semihost_exit(BOARD_EXIT_UNEXPECTED_EXCEPTION);
}

size_t board_stack_size_bytes(void)
{
    return (size_t)((uintptr_t)__stack_top - (uintptr_t)__stack_limit);
}

size_t board_stack_used_bytes(void)
{
    const uint32_t *w = __stack_limit;
    while (w < __stack_top && *w == BOARD_STACK_PAINT) {
        ++w;
    }
    return (size_t)((uintptr_t)__stack_top - (uintptr_t)w);
}
