# Build check (DESIGN.md invariant 3): fails if any object in the given static
# libraries defines a data object in a writable section (.data, .bss, .tdata,
# .tbss, common), i.e. a mutable global or static. Read-only data (.rodata,
# .data.rel.ro: const tables of pointers in a PIE build) is fine.
#   cmake -DOBJDUMP=<objdump> -DARCHIVES=<a.a;b.a> -P check_no_mutable_statics.cmake
#
# Instrumented builds add compiler-generated objects that are not ours:
# UBSan's source locations (__unnamed_<n>, .L*), ASan's and SanitizerCoverage's
# bookkeeping (__asan_*, ___asan_gen_*, __odr_asan*, __sancov_*, sancov.*).
cmake_policy(VERSION 3.25)
if(NOT OBJDUMP OR NOT ARCHIVES)
  message(FATAL_ERROR "usage: cmake -DOBJDUMP=... -DARCHIVES=... -P ${CMAKE_SCRIPT_MODE_FILE}")
endif()

set(writable "^(\\.data|\\.bss|\\.tdata|\\.tbss|\\*COM\\*|COMMON)")
set(readonly "^\\.data\\.rel\\.ro")
set(generated "^(__unnamed_[0-9]+|\\.L|__asan_|___asan_gen_|__odr_asan|__sancov_|sancov\\.)")

set(offenders "")
set(objects 0)
foreach(archive IN LISTS ARCHIVES)
  execute_process(COMMAND ${OBJDUMP} -t ${archive}
    OUTPUT_VARIABLE table RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${OBJDUMP} -t ${archive} failed: ${err}")
  endif()
  string(REPLACE ";" "\\;" table "${table}")
  string(REPLACE "\n" ";" lines "${table}")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[0-9a-fA-F]+ (.......) +([^ \t]+)[ \t]+[0-9a-fA-F]+[ \t]+(.+)$")
      set(flags "${CMAKE_MATCH_1}")
      set(section "${CMAKE_MATCH_2}")
      string(REGEX REPLACE "^\\.hidden[ \t]+" "" name "${CMAKE_MATCH_3}")
      math(EXPR objects "${objects} + 1")
      if(flags MATCHES "O" AND section MATCHES "${writable}" AND NOT section MATCHES "${readonly}"
         AND NOT name MATCHES "${generated}")
        list(APPEND offenders "${archive}: ${name} (${section})")
      endif()
    endif()
  endforeach()
endforeach()

if(objects EQUAL 0)
  message(FATAL_ERROR "no symbols read from ${ARCHIVES}: objdump output format not understood")
endif()
if(offenders)
  list(JOIN offenders "\n  " report)
  message(FATAL_ERROR "mutable globals/statics found (DESIGN.md invariant 3):\n  ${report}")
endif()
message(STATUS "no mutable statics in ${objects} symbols of ${ARCHIVES}")
