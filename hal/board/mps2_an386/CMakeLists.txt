# The mps2-an386 board (QEMU's Cortex-M4F model): bare-metal startup, a
# semihosting console, the board HAL, and the smoke image that runs the
# firmware on it. The root CMakeLists.txt adds this only when
# cross-compiling (preset cortex-m4); the QEMU tests are in tests/qemu/.

set(SWARMHH_BOARD_STACK_SIZE 16384 CACHE STRING "Main stack reserve of the board image [bytes]")
set(SWARMHH_BOARD_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
set(SWARMHH_BOARD_CMAKE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
set(SWARMHH_BOARD_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# Console: semihosting calls, the integer formatter, whole lines.
add_library(swarmhh_board_console STATIC semihost.c fmt.c console.c)
target_include_directories(swarmhh_board_console PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmhh_board_console PRIVATE swarmhh_firmware_warnings)

# Startup: vector table, Reset_Handler, fault handlers. An object library,
# so its objects (the vector table above all) are linked into every image
# directly instead of being pulled from an archive on demand. It carries the
# image's link options:
#   -nostartfiles   our Reset_Handler is the entry, not newlib's crt0
#   nano.specs      newlib-nano: small memcpy/memset, libm
#   nosys.specs     stub syscalls, so a stray stdio or malloc call links and
#                   is then named by the heap check instead of failing as an
#                   unresolved _sbrk or `end`
add_library(swarmhh_board_startup OBJECT startup.c)
target_link_libraries(swarmhh_board_startup
  PUBLIC swarmhh_board_console
  PRIVATE swarmhh_firmware_warnings)
target_link_options(swarmhh_board_startup INTERFACE
  -nostartfiles
  --specs=nano.specs
  --specs=nosys.specs
  -T${SWARMHH_BOARD_LINKER_SCRIPT}
  -Wl,--defsym=__stack_size=${SWARMHH_BOARD_STACK_SIZE}
  -Wl,--print-memory-usage)

# The board HAL: every hal_ops_t entry (hal_board.c).
add_library(swarmhh_hal_board STATIC hal_board.c)
# The swarm's radio key in the board's default configuration (hal.h
# radio_key, docs/security.md): 32 hex digits, or empty for none (v1 frames).
set(SWARMHH_BOARD_RADIO_KEY "" CACHE STRING "The board's radio key: 32 hex digits (16 bytes), empty for none")
if(NOT SWARMHH_BOARD_RADIO_KEY STREQUAL "")
  if(NOT SWARMHH_BOARD_RADIO_KEY MATCHES "^[0-9A-Fa-f]+$")
    message(FATAL_ERROR "SWARMHH_BOARD_RADIO_KEY must be 32 hex digits")
  endif()
  string(LENGTH "${SWARMHH_BOARD_RADIO_KEY}" key_digits)
  if(NOT key_digits EQUAL 32)
    message(FATAL_ERROR "SWARMHH_BOARD_RADIO_KEY must be 32 hex digits, not ${key_digits}")
  endif()
  set(key_bytes "")
  foreach(i RANGE 0 30 2)
    string(SUBSTRING "${SWARMHH_BOARD_RADIO_KEY}" ${i} 2 byte)
    list(APPEND key_bytes "0x${byte}")
  endforeach()
  list(JOIN key_bytes "," key_bytes)
  target_compile_definitions(swarmhh_hal_board PRIVATE "SWARMHH_BOARD_RADIO_KEY_BYTES=${key_bytes}")
endif()
target_include_directories(swarmhh_hal_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmhh_hal_board
  PUBLIC swarmhh_hal swarmhh_board_console m
  PRIVATE swarmhh_firmware_warnings)

# swarmhh_board_image(<name> SOURCES <src>... [LIBS <target>...] [NO_HEAP_CHECK])
# A bare-metal ELF <name>.elf for mps2-an386, with a link map <name>.map.
# After linking it prints the image's size and fails the build (deleting
# the ELF) if the image references malloc & co. or newlib stdio.
# NO_HEAP_CHECK is for the one test image that must contain malloc.
function(swarmhh_board_image name)
  cmake_parse_arguments(ARG "NO_HEAP_CHECK" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES
    SUFFIX ".elf"
    LINK_DEPENDS ${SWARMHH_BOARD_LINKER_SCRIPT})
  target_link_libraries(${name} PRIVATE swarmhh_board_startup swarmhh_firmware_warnings ${ARG_LIBS})
  target_link_options(${name} PRIVATE
    "-Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map,--cref")
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND}
      -DSIZE=${CMAKE_SIZE}
      -DELF=$<TARGET_FILE:${name}>
      -DSTACK_SIZE=${SWARMHH_BOARD_STACK_SIZE}
      -P ${SWARMHH_BOARD_CMAKE_DIR}/report_size.cmake
    VERBATIM)
  if(NOT ARG_NO_HEAP_CHECK)
    add_custom_command(TARGET ${name} POST_BUILD
      COMMAND ${CMAKE_COMMAND}
        -DNM=${CMAKE_NM}
        -DELF=$<TARGET_FILE:${name}>
        -DMAP=$<TARGET_FILE_DIR:${name}>/${name}.map
        -P ${SWARMHH_BOARD_CMAKE_DIR}/check_no_heap.cmake
      VERBATIM)
  endif()
endfunction()

# The board's storage for the Q controller's table (board_q_table.h): one
# static buffer in .noinit, linked only into images that run Q.
set(SWARMHH_BOARD_Q_HEURISTICS 8 CACHE STRING "Heuristics the board's Q table has room for (q's default set: 8)")
add_library(swarmhh_board_q_table STATIC board_q_table.c)
target_include_directories(swarmhh_board_q_table PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(swarmhh_board_q_table PUBLIC BOARD_Q_TABLE_HEURISTICS=${SWARMHH_BOARD_Q_HEURISTICS}u)
target_link_libraries(swarmhh_board_q_table
  PUBLIC swarmhh_firmware
  PRIVATE swarmhh_firmware_warnings)

# The smoke images: the firmware, bound to the board HAL, for a fixed
# number of control ticks (the QEMU tests expect exactly that many), one
# per controller (smoke_controller.h): MAB, and Q on the board's table.
set(SWARMHH_SMOKE_TICKS 50)
swarmhh_board_image(swarmhh_smoke
  SOURCES main.c smoke_mab.c
  LIBS swarmhh_hal_board swarmhh_firmware)
target_compile_definitions(swarmhh_smoke PRIVATE SWARMHH_SMOKE_TICKS=${SWARMHH_SMOKE_TICKS})

# 20 s: 19 Q iterations of 1 s.
set(SWARMHH_SMOKE_Q_TICKS 400)
swarmhh_board_image(swarmhh_smoke_q
  SOURCES main.c smoke_q.c
  LIBS swarmhh_hal_board swarmhh_board_q_table swarmhh_firmware)
target_compile_definitions(swarmhh_smoke_q PRIVATE SWARMHH_SMOKE_TICKS=${SWARMHH_SMOKE_Q_TICKS})

# The DQN inference check (nn_check.c): the firmware's nn/ on a compiled-in
# model (board_nn_model.c, generated by tools/train's swarmhh-nn-board-model),
# its outputs against the host reference's.
swarmhh_board_image(swarmhh_nn_check
  SOURCES nn_check.c board_nn_model.c
  LIBS swarmhh_board_console swarmhh_nn)

add_subdirectory(${PROJECT_SOURCE_DIR}/tests/qemu ${CMAKE_BINARY_DIR}/tests/qemu)
add_subdirectory(${PROJECT_SOURCE_DIR}/bench/board ${CMAKE_BINARY_DIR}/bench/board)
