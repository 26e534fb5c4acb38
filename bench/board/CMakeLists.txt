# Benchmarks on the board (cortex-m4 preset; added from
# hal/board/mps2_an386/CMakeLists.txt): they print figures and are never
# pass/fail on time (CONVENTIONS.md).
#
# swarmhh-bench-ticks: instructions per control tick of each controller,
# counted by QEMU's -icount shift=0 (tick_cost.c says how).
#   cmake --build --preset cortex-m4 --target swarmhh-bench-ticks
set(SWARMHH_BENCH_TICKS 2000 CACHE STRING "Control ticks per controller in the tick-cost benchmark")
swarmhh_board_image(swarmhh_bench_ticks
  SOURCES tick_cost.c
  LIBS swarmhh_hal_board swarmhh_board_q_table swarmhh_firmware)
target_compile_definitions(swarmhh_bench_ticks PRIVATE SWARMHH_BENCH_TICKS=${SWARMHH_BENCH_TICKS})

set(SWARMHH_BENCH_QEMU_ARGS
  -M mps2-an386 -icount shift=0 -nographic -monitor none -nic none
  -semihosting-config enable=on,target=native)
add_custom_target(swarmhh-bench-ticks
  COMMAND ${SWARMHH_QEMU_ARM} ${SWARMHH_BENCH_QEMU_ARGS} -kernel $<TARGET_FILE:swarmhh_bench_ticks>
  DEPENDS swarmhh_bench_ticks
  USES_TERMINAL
  VERBATIM)

# Not a figure: that the benchmark still runs every controller (exit 0),
# measures on the scale it states, and prints the same twice.
swarmhh_qemu_test(bench_ticks_runs swarmhh_bench_ticks
  ARGS -DEXPECT_EXIT=0 -DICOUNT_SHIFT=0 -DREPEAT_IDENTICAL=ON
       "-DEXPECT_REGEX=OK: instruction counts")
set_tests_properties(bench_ticks_runs PROPERTIES LABELS "board;qemu;bench")

# swarmhh-bench-nn: instructions per inference of Fig. 6.1's int8 network
# on the DSP kernel, the plain-C kernel and a naive loop (nn_cost.c), and
# the kernel's code size from the image's symbols.
#   cmake --build --preset cortex-m4 --target swarmhh-bench-nn
swarmhh_board_image(swarmhh_bench_nn
  SOURCES nn_cost.c
  LIBS swarmhh_hal_board swarmhh_nn)
target_include_directories(swarmhh_bench_nn PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/firmware/nn)
add_custom_target(swarmhh-bench-nn
  COMMAND ${SWARMHH_QEMU_ARM} ${SWARMHH_BENCH_QEMU_ARGS} -kernel $<TARGET_FILE:swarmhh_bench_nn>
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:swarmhh_bench_nn>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/nn_code_size.cmake
  DEPENDS swarmhh_bench_nn
  USES_TERMINAL
  VERBATIM)

# Not a figure: the DSP path equals the plain-C path on the board (the
# image exits 1 otherwise), the scale is instruction counts, and the same
# binary prints the same twice.
swarmhh_qemu_test(bench_nn_runs swarmhh_bench_nn TIMEOUT 90
  ARGS -DEXPECT_EXIT=0 -DICOUNT_SHIFT=0 -DREPEAT_IDENTICAL=ON
       "-DEXPECT_REGEX=OK: instruction counts.*on all 8192 states, dsp and c on 1 in 32: identical.*every 8th of 8192 states.*identical.*random networks.*identical")
set_tests_properties(bench_nn_runs PROPERTIES LABELS "board;qemu;bench")

# swarmhh-bench-frames: instructions per radio frame, v1 (CRC) against v2
# (SipHash-2-4 tag and replay window, docs/security.md), encode and decode,
# for the smallest and largest radio message (frame_cost.c).
#   cmake --build --preset cortex-m4 --target swarmhh-bench-frames
swarmhh_board_image(swarmhh_bench_frames
  SOURCES frame_cost.c
  LIBS swarmhh_hal_board swarmhh_proto)
add_custom_target(swarmhh-bench-frames
  COMMAND ${SWARMHH_QEMU_ARM} ${SWARMHH_BENCH_QEMU_ARGS} -kernel $<TARGET_FILE:swarmhh_bench_frames>
  DEPENDS swarmhh_bench_frames
  USES_TERMINAL
  VERBATIM)

# Not a figure: that the benchmark runs, its frames decode, it measures on
# the scale it states, and prints the same twice.
swarmhh_qemu_test(bench_frames_runs swarmhh_bench_frames
  ARGS -DEXPECT_EXIT=0 -DICOUNT_SHIFT=0 -DREPEAT_IDENTICAL=ON
       "-DEXPECT_REGEX=OK: instruction counts.*open v2.*q_score.*frame cost: done")
set_tests_properties(bench_frames_runs PROPERTIES LABELS "board;qemu;bench")
