/* Linker script for the swarmhh image on QEMU's mps2-an386 (Cortex-M4F).
 *
 * Memory map (QEMU 7.2 hw/arm/mps2.c, AN385/AN386 layout; confirmed with
 * `info mtree` on `-M mps2-an386`):
 *   0x00000000..0x003fffff  ZBT SSRAM1, 4 MiB  - code, read-only data, the
 *                           vector table (VTOR resets to 0) and the .data
 *                           load image; stands in for the MCU's flash
 *   0x20000000..0x203fffff  ZBT SSRAM2&3, 4 MiB - .data, .bss and the stack
 * (each is mirrored 4 MiB higher; block RAM at 0x01000000 and PSRAM at
 * 0x21000000 are not used.)
 *
 * QEMU loads the ELF by its load (physical) addresses, so .data sits in
 * FLASH like it would on a real part and Reset_Handler copies it.
 *
 * There is deliberately no heap: DESIGN.md invariant 5. The post-build
 * check (check_no_heap.cmake) rejects an image that references malloc.
 *
 * RAM, bottom-up: .data, .bss, .noinit (the platform's storage for the
 * robot's controller: board_q_table.c), free RAM, the main stack reserve
 * at the top. */

MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* Main stack reserve [bytes]; the robot context lives in main's frame.
 * Override with -Wl,--defsym=__stack_size=N. */
__stack_size = DEFINED(__stack_size) ? __stack_size : 0x4000;

ENTRY(Reset_Handler)

SECTIONS
{
    .isr_vector :
    {
        . = ALIGN(4);
        KEEP(*(.isr_vector))
    } > FLASH

    .text :
    {
        . = ALIGN(4);
        *(.text .text.*)
        *(.rodata .rodata.*)
        *(.glue_7) *(.glue_7t) *(.vfp11_veneer) *(.v4_bx)
        . = ALIGN(4);
    } > FLASH

    /* Unwind tables that libgcc's objects may carry. */
    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
    .ARM.exidx :
    {
        __exidx_start = .;
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
        __exidx_end = .;
    } > FLASH

    /* Startup runs no constructors; the ASSERTs below make one loud. */
    .preinit_array : { *(.preinit_array*) } > FLASH
    .init_array    : { *(.init_array* .ctors*) } > FLASH
    .fini_array    : { *(.fini_array* .dtors*) } > FLASH

    .data :
    {
        . = ALIGN(4);
        __data_start__ = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end__ = .;
    } > RAM AT > FLASH
    __data_load__ = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        __bss_start__ = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        __bss_end__ = .;
    } > RAM

    /* Storage whose owner writes every byte before reading one (the Q
     * table: hh_qtable_init fills every Q and N(s)), so startup does not
     * zero it: for the 272 KiB table that would be 69632 stores at every
     * reset. Placed explicitly, after .bss, so the map and the size report
     * (report_size.cmake) show it on its own. NOLOAD: nothing of it is in
     * the flash image. */
    .noinit (NOLOAD) :
    {
        . = ALIGN(4);
        __noinit_start__ = .;
        *(.noinit .noinit.*)
        . = ALIGN(4);
        __noinit_end__ = .;
    } > RAM

    /* libnosys's _sbrk needs `end` to link. Nothing may use it: a stray
     * allocator call links and is then reported by name by the post-build
     * heap check instead of failing as an unresolved `end`. */
    PROVIDE(end = __noinit_end__);
    PROVIDE(_end = __noinit_end__);

    /* The stack grows down from the top of RAM; the reserve below it is
     * what the linker checks .data + .bss against, and what startup paints
     * to measure the high-water mark. */
    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    __stack_limit = __stack_top - __stack_size;
}

ASSERT(__noinit_end__ <= __stack_limit, "mps2_an386.ld: .data + .bss + .noinit overlap the stack reserve")
ASSERT(SIZEOF(.preinit_array) == 0, "mps2_an386.ld: startup runs no .preinit_array entries")
ASSERT(SIZEOF(.init_array) == 0, "mps2_an386.ld: startup runs no constructors (.init_array)")
ASSERT(SIZEOF(.fini_array) == 0, "mps2_an386.ld: startup runs no destructors (.fini_array)")
ASSERT((__stack_top % 8) == 0, "mps2_an386.ld: AAPCS needs an 8-byte aligned stack")
