# Post-build: print the board image's size the way `size` reports it and
# what that means for the part: flash holds .text and the .data load image,
# RAM holds .data and .bss, plus the main stack reserve.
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
math(EXPR flash "${text} + ${data}")
math(EXPR ram "${data} + ${bss}")
get_filename_component(image "${ELF}" NAME)
if(DEFINED STACK_SIZE)
  math(EXPR ram_total "${ram} + ${STACK_SIZE}")
  message("${image}: flash ${flash} B (text ${text} + data ${data}), "
          "RAM ${ram} B (data ${data} + bss ${bss}) + stack ${STACK_SIZE} B = ${ram_total} B")
else()
  message("${image}: flash ${flash} B (text ${text} + data ${data}), "
          "RAM ${ram} B (data ${data} + bss ${bss})")
endif()
