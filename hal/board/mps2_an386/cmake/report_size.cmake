# Post-build: print the board image's size the way `size` reports it and
# what that means for the part: flash holds .text and the .data load image,
# RAM holds .data, .bss and .noinit (storage left unzeroed at reset: the Q
# table, mps2_an386.ld), plus the main stack reserve. `size`'s Berkeley
# table counts .noinit in bss; the report names it apart (from `size -A`).
#   cmake -DSIZE=<arm-none-eabi-size> -DELF=<image> [-DSTACK_SIZE=<bytes>] -P report_size.cmake
cmake_minimum_required(VERSION 3.25) # script mode: set policies (IN_LIST)
foreach(var SIZE ELF)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "report_size.cmake: -D${var}=... is required")
  endif()
endforeach()

execute_process(COMMAND ${SIZE} --format=berkeley ${ELF}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "report_size.cmake: ${SIZE} failed (${rc}): ${err}")
endif()
string(STRIP "${out}" out)
message("${out}")

# Second line: "   text    data     bss     dec     hex filename"
string(REGEX MATCH "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" row "${out}")
if(NOT row)
  message(FATAL_ERROR "report_size.cmake: cannot read the size table above")
endif()
set(text ${CMAKE_MATCH_1})
set(data ${CMAKE_MATCH_2})
set(bss ${CMAKE_MATCH_3})

# The .noinit row of the System V table ("<name> <size> <addr>"), if any.
execute_process(COMMAND ${SIZE} -A ${ELF}
  RESULT_VARIABLE rc OUTPUT_VARIABLE sections ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "report_size.cmake: ${SIZE} -A failed (${rc}): ${err}")
endif()
set(noinit 0)
if(sections MATCHES "\n\.noinit[ \t]+([0-9]+)[ \t]")
  set(noinit ${CMAKE_MATCH_1})
endif()
if(noinit GREATER bss)
  message(FATAL_ERROR "report_size.cmake: .noinit (${noinit} B) is larger than bss (${bss} B)")
endif()
math(EXPR bss "${bss} - ${noinit}")

math(EXPR flash "${text} + ${data}")
math(EXPR ram "${data} + ${bss} + ${noinit}")
set(ram_parts "data ${data} + bss ${bss}")
if(noinit GREATER 0)
  string(APPEND ram_parts " + noinit ${noinit}")
endif()
get_filename_component(image "${ELF}" NAME)
if(DEFINED STACK_SIZE)
  math(EXPR ram_total "${ram} + ${STACK_SIZE}")
  message("${image}: flash ${flash} B (text ${text} + data ${data}), "
          "RAM ${ram} B (${ram_parts}) + stack ${STACK_SIZE} B = ${ram_total} B")
else()
  message("${image}: flash ${flash} B (text ${text} + data ${data}), "
          "RAM ${ram} B (${ram_parts})")
endif()
