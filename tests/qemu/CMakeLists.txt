# Board tests under QEMU mps2-an386 (cortex-m4 preset only; added from
# hal/board/mps2_an386/CMakeLists.txt). qemu_smoke (MAB) and qemu_smoke_q
# (Q) are the real ones: the firmware image must exit 0 and print every
# tick and the summary. The others prove the harness rejects a bad run
# (wrong exit status, a hang), that the Q image fails when its controller
# does no updates, that a HardFault is reported and exits non-zero, and
# that the post-build heap check recognises malloc.
find_program(SWARMHH_QEMU_ARM qemu-system-arm)
set(SWARMHH_QEMU_TIMEOUT 30 CACHE STRING "Wall-clock limit of one QEMU board run [s]")

# Tests are given the QEMU path even when it was not found: run_qemu.cmake
# then fails them with a clear message instead of them being skipped.
function(swarmhh_qemu_test name image)
  cmake_parse_arguments(ARG "" "TIMEOUT" "ARGS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT ${SWARMHH_QEMU_TIMEOUT})
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND}
      -DQEMU=${SWARMHH_QEMU_ARM}
      -DELF=$<TARGET_FILE:${image}>
      -DTIMEOUT=${ARG_TIMEOUT}
      ${ARG_ARGS}
      -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/run_qemu.cmake)
  math(EXPR ctest_timeout "${ARG_TIMEOUT} + 30")
  set_tests_properties(${name} PROPERTIES LABELS "board;qemu" TIMEOUT ${ctest_timeout})
endfunction()

swarmhh_qemu_test(qemu_smoke swarmhh_smoke
  ARGS -DEXPECT_EXIT=0 -DEXPECT_TICKS=${SWARMHH_SMOKE_TICKS} -DREPEAT_IDENTICAL=ON)

# The Q image: every tick, and the learner's report (smoke_q.c fails the
# run itself if the table did no updates or learned nothing).
swarmhh_qemu_test(qemu_smoke_q swarmhh_smoke_q
  ARGS -DEXPECT_EXIT=0 -DEXPECT_TICKS=${SWARMHH_SMOKE_Q_TICKS} -DREPEAT_IDENTICAL=ON
       "-DEXPECT_REGEX=q iterations=[1-9][0-9]* table_updates=[1-9][0-9]* visits=[1-9][0-9]* states=[1-9][0-9]* learned_values=[1-9]")

# Its canary: the same image with an interval longer than the run, so the
# controller never iterates; the image must say so and exit 1.
swarmhh_board_image(swarmhh_smoke_q_no_updates
  SOURCES ${SWARMHH_BOARD_SOURCE_DIR}/main.c ${SWARMHH_BOARD_SOURCE_DIR}/smoke_q.c
  LIBS swarmhh_hal_board swarmhh_board_q_table swarmhh_firmware)
target_compile_definitions(swarmhh_smoke_q_no_updates PRIVATE
  SWARMHH_SMOKE_TICKS=${SWARMHH_SMOKE_Q_TICKS}
  SWARMHH_SMOKE_INTERVAL_MS=3600000) # 1 h: no interval ends in the run's 20 s
swarmhh_qemu_test(qemu_smoke_q_fails_without_updates swarmhh_smoke_q_no_updates
  ARGS -DEXPECT_EXIT=1 # BOARD_EXIT_CHECK_FAILED
       "-DEXPECT_REGEX=swarmhh smoke: FAIL at tick ${SWARMHH_SMOKE_Q_TICKS}: the Q controller did no Q updates")

foreach(mode EXIT_STATUS HANG HARDFAULT)
  string(TOLOWER ${mode} lower)
  swarmhh_board_image(swarmhh_qemu_probe_${lower} SOURCES probe.c)
  target_compile_definitions(swarmhh_qemu_probe_${lower} PRIVATE
    QEMU_PROBE_MODE=QEMU_PROBE_${mode}
    QEMU_PROBE_TICKS=${SWARMHH_SMOKE_TICKS})
endforeach()

swarmhh_qemu_test(qemu_smoke_check_rejects_exit_status swarmhh_qemu_probe_exit_status
  ARGS -DEXPECT_EXIT=0 -DEXPECT_TICKS=${SWARMHH_SMOKE_TICKS}
       "-DEXPECT_REJECTED=exit status 3, expected 0")
swarmhh_qemu_test(qemu_smoke_check_rejects_hang swarmhh_qemu_probe_hang
  TIMEOUT 3
  ARGS -DEXPECT_EXIT=0 -DEXPECT_TICKS=${SWARMHH_SMOKE_TICKS}
       "-DEXPECT_REJECTED=timed out")
swarmhh_qemu_test(qemu_hardfault_reported_exit_2 swarmhh_qemu_probe_hardfault
  ARGS -DEXPECT_EXIT=2 # BOARD_EXIT_HARDFAULT
       "-DEXPECT_REGEX=FAULT: HardFault pc=0x[0-9a-f]+ lr=0x[0-9a-f]+ xpsr=0x[0-9a-f]+ cfsr=0x[0-9a-f]+ hfsr=0x40000000")

# The heap check itself: it must name malloc in an image that calls it.
swarmhh_board_image(swarmhh_qemu_probe_malloc SOURCES probe_malloc.c NO_HEAP_CHECK)
add_test(NAME board_heap_check_detects_malloc
  COMMAND ${CMAKE_COMMAND}
    -DNM=${CMAKE_NM}
    -DELF=$<TARGET_FILE:swarmhh_qemu_probe_malloc>
    -DMAP=$<TARGET_FILE_DIR:swarmhh_qemu_probe_malloc>/swarmhh_qemu_probe_malloc.map
    -DEXPECT_FOUND=malloc
    -P ${SWARMHH_BOARD_CMAKE_DIR}/check_no_heap.cmake)
set_tests_properties(board_heap_check_detects_malloc PROPERTIES LABELS "board")

# The DQN inference on the board: the firmware's int8 network (DSP path) on
# the compiled-in model equals the host integer reference on all 8192 states.
swarmhh_qemu_test(qemu_nn_matches_reference swarmhh_nn_check
  ARGS -DEXPECT_EXIT=0 -DREPEAT_IDENTICAL=ON
       "-DEXPECT_REGEX=model blob [0-9]+ B, sequence 1: ok; kernel path dsp.*outputs of 8192 states, FNV-1a [0-9A-Fa-fx]+: equal to the host reference")
