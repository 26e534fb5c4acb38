# Post-build: fail if a board image references the heap allocator
# (DESIGN.md invariant 5: no heap in firmware) or newlib's stdio, which
# would bring the allocator with it. Reads the symbol table with nm, so it
# sees defined symbols and any that are still (weakly) undefined; with the
# link map it also names the object whose reference pulled each library
# member in. On failure it deletes the image so nothing runs it.
#   cmake -DNM=<arm-none-eabi-nm> -DELF=<image> [-DMAP=<map>] -P check_no_heap.cmake
# Self-test mode: -DEXPECT_FOUND=<symbol> passes only if that symbol is
# found, and keeps the image.
cmake_minimum_required(VERSION 3.25) # script mode: set policies (IN_LIST)
foreach(var NM ELF)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_no_heap.cmake: -D${var}=... is required")
  endif()
endforeach()

# The allocator: newlib and newlib-nano entry points, their reentrant _r
# forms, sbrk, and the allocator's internal state (__malloc_*).
set(heap_symbols
  malloc calloc realloc free reallocf reallocarray
  memalign aligned_alloc posix_memalign valloc pvalloc
  malloc_usable_size mallinfo malloc_stats mallopt
  _malloc_r _calloc_r _realloc_r _free_r _reallocf_r _reallocarray_r
  _memalign_r _valloc_r _pvalloc_r _malloc_usable_size_r _mallinfo_r
  _malloc_stats_r _mallopt_r _malloc_trim_r
  sbrk _sbrk _sbrk_r)
set(heap_prefix_regex "^__malloc_")
# newlib stdio: the formatted-output family and the FILE machinery.
set(stdio_symbols
  printf fprintf sprintf snprintf asprintf vprintf vfprintf vsprintf vsnprintf
  iprintf fiprintf siprintf sniprintf
  _printf_r _fprintf_r _sprintf_r _snprintf_r _vfprintf_r _svfprintf_r
  _vfiprintf_r _svfiprintf_r _iprintf_r _siprintf_r
  puts putchar fputs fputc fwrite fflush fopen
  _puts_r _putchar_r _fputs_r _fputc_r _fwrite_r _fflush_r _fopen_r
  __sinit __sfp __swsetup_r __sflush_r)

execute_process(COMMAND ${NM} ${ELF}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_no_heap.cmake: ${NM} ${ELF} failed (${rc}): ${err}")
endif()

get_filename_component(image "${ELF}" NAME)
string(REPLACE "\n" ";" lines "${out}")
set(scanned 0)
set(found "")
set(found_names "")
foreach(line IN LISTS lines)
  # "<address> <type> <name>" for defined symbols, "         <type> <name>"
  # for undefined (U) or weak undefined (w, v) ones.
  if(NOT line MATCHES "^[0-9a-fA-F]*[ \t]+([A-Za-z?-])[ \t]+([^ \t]+)$")
    continue()
  endif()
  set(type ${CMAKE_MATCH_1})
  set(name ${CMAKE_MATCH_2})
  math(EXPR scanned "${scanned} + 1")
  if(name IN_LIST heap_symbols OR name MATCHES "${heap_prefix_regex}")
    list(APPEND found "  heap:  ${type} ${name}")
    list(APPEND found_names ${name})
  elseif(name IN_LIST stdio_symbols)
    list(APPEND found "  stdio: ${type} ${name}")
    list(APPEND found_names ${name})
  endif()
endforeach()

if(scanned EQUAL 0)
  message(FATAL_ERROR "check_no_heap.cmake: ${NM} listed no symbols for ${ELF}; cannot check it")
endif()

if(NOT found)
  if(DEFINED EXPECT_FOUND)
    message(FATAL_ERROR "check_no_heap.cmake: ${image}: expected to find ${EXPECT_FOUND}, "
                        "found no heap or stdio symbol among ${scanned}")
  endif()
  message("heap check: ${image}: OK, no heap allocator or stdio symbol among ${scanned} symbols")
  return()
endif()

# Why each forbidden library member is in the image: the map's "Archive
# member included to satisfy reference by file (symbol)" section pairs the
# member with the object and symbol that pulled it in.
set(why "")
if(DEFINED MAP AND EXISTS "${MAP}")
  file(STRINGS "${MAP}" map_lines)
  set(member "")
  foreach(line IN LISTS map_lines)
    if(line MATCHES "^(Allocating common symbols|Discarded input sections|Memory Configuration)")
      break()
    endif()
    if(line MATCHES "^[^ \t]")
      set(member "${line}")
    elseif(line MATCHES "^[ \t]+(.+) \\(([^)]+)\\)$")
      set(by "${CMAKE_MATCH_1}") # saved: the MATCHES below resets CMAKE_MATCH_*
      set(symbol "${CMAKE_MATCH_2}")
      if(symbol IN_LIST heap_symbols OR symbol MATCHES "${heap_prefix_regex}"
         OR symbol IN_LIST stdio_symbols)
        get_filename_component(member_name "${member}" NAME)
        get_filename_component(by_name "${by}" NAME)
        list(APPEND why "  ${symbol}: ${member_name} pulled in by ${by_name}")
      endif()
    endif()
  endforeach()
endif()

list(JOIN found "\n" found_text)
set(report "${image} references the heap allocator or stdio:\n${found_text}")
if(why)
  list(JOIN why "\n" why_text)
  string(APPEND report "\nwhy they were linked (from the map):\n${why_text}")
endif()

if(DEFINED EXPECT_FOUND)
  if(EXPECT_FOUND IN_LIST found_names)
    message("heap check self-test: ${report}\nheap check self-test: OK, ${EXPECT_FOUND} was detected")
    return()
  endif()
  message(FATAL_ERROR "check_no_heap.cmake: expected ${EXPECT_FOUND} among the findings:\n${report}")
endif()

file(REMOVE "${ELF}")
message(FATAL_ERROR "heap check FAILED: ${report}\n"
                    "No heap in firmware (DESIGN.md invariant 5); ${image} was deleted.")
