# LCM message code generation: swarmhh_lcm_generate() turns .lcm files into a
# static C library at build time, swarmhh_lcm_generate_python() turns the same
# files into a Python package for host tools, and (run with `cmake -P`) this
# same file is the post-processing step that strips lcm-gen's mutable statics
# and the check that the Python output has the expected files.
#
#   swarmhh_lcm_generate(<target> LCM_FILES <file.lcm>...)
#   swarmhh_lcm_generate_python(<target> PACKAGE <name> OUTPUT_DIR <dir> LCM_FILES <file.lcm>...)
#
# For each .lcm file, lcm-gen runs at BUILD time (`--c --c-no-pubsub`, no
# publish/subscribe so nothing depends on liblcm) and rewrites the C only when
# the .lcm changes. The output names (<package with _>_<struct>.c/.h) come
# from parsing the .lcm files at configure time; editing a .lcm re-runs the
# configure step (CMAKE_CONFIGURE_DEPENDS), so a renamed struct is picked up.
#
# <target> is a static library that any layer may link: firmware (it
# cross-compiles, C11, freestanding-friendly) and host. Its include directory
# holds the generated headers and a private copy of lcm/lcm_coretypes.h; it
# is a SYSTEM include so code that includes the headers keeps its own full
# warning set while the generated inline code is not judged by it.
#
# Why the post-processing: lcm-gen 1.3.1 caches each type's fingerprint in
# two mutable file-scope statics (`static int __X_hash_computed;
# static uint64_t __X_hash;`, filled by `__X_get_hash()`). The firmware has
# no mutable globals (DESIGN.md invariant 3), so each generated .c is
# rewritten to drop the cache and recompute the fingerprint on every call (a
# handful of additions for our flat types). The rewrite fails the build if it
# does not find exactly the expected code, or if any `_hash_computed` or other
# file-scope static variable survives: an lcm-gen change must be loud, never a
# silent global.
#
# Heap: the generated `_copy()` / `_destroy()` call malloc/free. We never call
# them, and our types have no strings or variable-length arrays, so decoding
# never allocates. That is acceptable only because the board image links with
# --gc-sections (unused functions vanish) and has a build check that fails if
# malloc or free are linked at all (DESIGN.md invariant 5).

include_guard(GLOBAL)

# ---- Script mode: check the generated Python package ---------------------------
#   cmake -DLCM_PY_DIR=<package dir> -DLCM_PY_EXPECTED=<list file> -P LcmGen.cmake
# The .py files under <package dir> must be exactly those named (one relative
# path a line) in <list file>, which configure wrote from the .lcm files: an
# lcm-gen that names or places its Python output differently fails the build.
if(CMAKE_SCRIPT_MODE_FILE AND DEFINED LCM_PY_DIR)
  cmake_policy(VERSION 3.25)
  get_filename_component(LCM_PY_DIR "${LCM_PY_DIR}" ABSOLUTE)  # GLOB RELATIVE needs it
  file(STRINGS "${LCM_PY_EXPECTED}" expected)
  file(GLOB_RECURSE found RELATIVE "${LCM_PY_DIR}" "${LCM_PY_DIR}/*.py")
  list(SORT expected)
  list(SORT found)
  if(NOT found STREQUAL expected)
    set(missing ${expected})
    list(REMOVE_ITEM missing ${found})
    set(unexpected ${found})
    list(REMOVE_ITEM unexpected ${expected})
    message(FATAL_ERROR "LcmGen: lcm-gen --python wrote a different package in ${LCM_PY_DIR}: "
      "missing [${missing}], unexpected [${unexpected}]. lcm-gen's output changed; "
      "update swarmhh_lcm_generate_python() in cmake/LcmGen.cmake.")
  endif()
  return()
endif()

# ---- Script mode: post-process one generated .c file -------------------------
#   cmake -DLCM_IN=<raw.c> -DLCM_OUT=<final.c> -DLCM_TYPE=<c type name> -P LcmGen.cmake
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_policy(VERSION 3.25)
  foreach(var LCM_IN LCM_OUT LCM_TYPE)
    if(NOT DEFINED ${var})
      message(FATAL_ERROR "LcmGen.cmake -P: ${var} is required")
    endif()
  endforeach()
  file(READ "${LCM_IN}" src)
  set(t "${LCM_TYPE}")
  set(ws "[ \t\r\n]*")

  # The two cache statics.
  set(decl_re "static int __${t}_hash_computed;[ \t\r]*\n${ws}static uint64_t __${t}_hash;[ \t\r]*\n")
  # The caching body of __X_get_hash(). (string(CONCAT): the pieces contain
  # ';', which a CMake list would split on.)
  string(CONCAT body_re "int64_t __${t}_get_hash\\(void\\)${ws}{${ws}if \\(!__${t}_hash_computed\\)${ws}{"
              "${ws}__${t}_hash = \\(int64_t\\)__${t}_hash_recursive\\(NULL\\);"
              "${ws}__${t}_hash_computed = 1;${ws}}${ws}return __${t}_hash;${ws}}")
  string(CONCAT body_new
    "int64_t __${t}_get_hash(void)\n"
    "{\n"
    "    /* swarmhh (cmake/LcmGen.cmake): recomputed on every call; lcm-gen's\n"
    "     * cached copy was a mutable static (DESIGN.md invariant 3). */\n"
    "    return (int64_t)__${t}_hash_recursive(NULL);\n"
    "}")

  # Each pattern must match exactly once. (Count through a marker: the
  # matched C contains ';', which would split a CMake list.)
  set(marker "@SWARMHH_LCMGEN_MATCH@")
  foreach(re decl_re body_re)
    string(REGEX REPLACE "${${re}}" "${marker}" src "${src}")
    string(REGEX MATCHALL "${marker}" found "${src}")
    list(LENGTH found n)
    if(NOT n EQUAL 1)
      message(FATAL_ERROR
        "LcmGen: ${LCM_IN}: expected exactly one match of the lcm-gen fingerprint "
        "cache (${re}), found ${n}. lcm-gen's output changed; update the "
        "post-processing in cmake/LcmGen.cmake so no mutable static remains.")
    endif()
    if(re STREQUAL "decl_re")
      string(REPLACE "${marker}" "" src "${src}")
    else()
      string(REPLACE "${marker}" "${body_new}" src "${src}")
    endif()
  endforeach()

  # Nothing mutable may remain at file scope.
  if(src MATCHES "_hash_computed")
    message(FATAL_ERROR "LcmGen: ${LCM_IN}: a _hash_computed cache survived post-processing")
  endif()
  string(REGEX MATCHALL "(^|\n)static[^(\n]*;" leftovers "${src}")
  if(leftovers)
    message(FATAL_ERROR "LcmGen: ${LCM_IN}: file-scope static variable(s) remain: ${leftovers}")
  endif()

  file(WRITE "${LCM_OUT}" "${src}")
  return()
endif()

# ---- Configure mode -----------------------------------------------------------

find_program(SWARMHH_LCM_GEN lcm-gen DOC "lcm-gen, the LCM type compiler (host program)")

# lcm_coretypes.h is the only header the generated code needs. It is copied
# into the build tree so a cross build never adds the host's /usr/include to
# its include path; NO_CMAKE_FIND_ROOT_PATH because it is a host file.
find_file(SWARMHH_LCM_CORETYPES_H lcm_coretypes.h
  HINTS ${LCM_INCLUDE_DIRS}
  PATHS /usr/include /usr/local/include
  PATH_SUFFIXES lcm
  NO_CMAKE_FIND_ROOT_PATH
  DOC "lcm/lcm_coretypes.h from liblcm-dev, copied into the build tree")

# _swarmhh_lcm_parse_names(<file> <out_package> <out_structs>): the package a
# .lcm file declares (dotted, empty if none) and the structs it defines.
function(_swarmhh_lcm_parse_names file out_package out_structs)
  file(READ "${file}" text)
  # Comments may mention "struct"; drop them (block comments first).
  string(REGEX REPLACE "/\\*([^*]|\\*+[^*/])*\\*+/" "" text "${text}")
  string(REGEX REPLACE "//[^\n]*" "" text "${text}")
  set(package "")
  if(text MATCHES "(^|[^A-Za-z0-9_])package[ \t\r\n]+([A-Za-z0-9_.]+)[ \t\r\n]*;")
    set(package "${CMAKE_MATCH_2}")
  endif()
  string(REGEX MATCHALL "(^|[^A-Za-z0-9_])struct[ \t\r\n]+[A-Za-z_][A-Za-z0-9_]*" decls "${text}")
  set(structs "")
  foreach(decl IN LISTS decls)
    string(REGEX REPLACE ".*struct[ \t\r\n]+" "" name "${decl}")
    list(APPEND structs "${name}")
  endforeach()
  if(NOT structs)
    message(FATAL_ERROR "LcmGen: ${file} defines no struct")
  endif()
  if(text MATCHES "(^|[^A-Za-z0-9_])enum[ \t\r\n]")
    message(FATAL_ERROR "LcmGen: ${file}: LCM enums are not supported; use int8_t with constants")
  endif()
  set(${out_package} "${package}" PARENT_SCOPE)
  set(${out_structs} "${structs}" PARENT_SCOPE)
endfunction()

# _swarmhh_lcm_parse(<file> <out_types>): the C type names a .lcm file
# defines, <package with . replaced by _>_<struct>.
function(_swarmhh_lcm_parse file out_types)
  _swarmhh_lcm_parse_names("${file}" package structs)
  set(prefix "")
  if(package)
    string(REPLACE "." "_" prefix "${package}_")
  endif()
  set(types "")
  foreach(name IN LISTS structs)
    list(APPEND types "${prefix}${name}")
  endforeach()
  set(${out_types} "${types}" PARENT_SCOPE)
endfunction()

function(swarmhh_lcm_generate target)
  cmake_parse_arguments(ARG "" "" "LCM_FILES" ${ARGN})
  if(NOT ARG_LCM_FILES)
    message(FATAL_ERROR "swarmhh_lcm_generate(${target}): LCM_FILES is empty")
  endif()
  if(NOT SWARMHH_LCM_GEN)
    message(FATAL_ERROR "lcm-gen not found (Debian: apt install liblcm-bin / lcm)")
  endif()
  if(NOT SWARMHH_LCM_CORETYPES_H)
    message(FATAL_ERROR "lcm/lcm_coretypes.h not found (Debian: apt install liblcm-dev)")
  endif()

  set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_lcmgen")
  set(raw_dir "${gen_dir}/raw")       # lcm-gen's .c, before post-processing
  set(src_dir "${gen_dir}/src")       # post-processed .c, compiled
  set(inc_dir "${gen_dir}/include")   # generated .h and lcm/lcm_coretypes.h
  file(MAKE_DIRECTORY "${raw_dir}" "${src_dir}" "${inc_dir}/lcm")
  configure_file("${SWARMHH_LCM_CORETYPES_H}" "${inc_dir}/lcm/lcm_coretypes.h" COPYONLY)

  set(all_sources "")
  set(all_headers "")
  foreach(lcm IN LISTS ARG_LCM_FILES)
    get_filename_component(lcm "${lcm}" ABSOLUTE)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${lcm}")
    _swarmhh_lcm_parse("${lcm}" types)

    set(raw_sources "")
    set(sources "")
    set(headers "")
    set(post_commands "")
    foreach(type IN LISTS types)
      list(APPEND raw_sources "${raw_dir}/${type}.c")
      list(APPEND sources "${src_dir}/${type}.c")
      list(APPEND headers "${inc_dir}/${type}.h")
      list(APPEND post_commands
        COMMAND ${CMAKE_COMMAND} -DLCM_IN=${raw_dir}/${type}.c -DLCM_OUT=${src_dir}/${type}.c
                -DLCM_TYPE=${type} -P ${CMAKE_CURRENT_FUNCTION_LIST_FILE})
    endforeach()

    file(RELATIVE_PATH lcm_rel "${PROJECT_SOURCE_DIR}" "${lcm}")
    add_custom_command(
      OUTPUT ${raw_sources} ${sources} ${headers}
      COMMAND ${SWARMHH_LCM_GEN} --c --c-no-pubsub --c-cpath ${raw_dir} --c-hpath ${inc_dir} ${lcm}
      ${post_commands}
      DEPENDS ${lcm} ${CMAKE_CURRENT_FUNCTION_LIST_FILE}
      COMMENT "lcm-gen ${lcm_rel}"
      VERBATIM)
    list(APPEND all_sources ${sources})
    list(APPEND all_headers ${headers})
  endforeach()

  add_library(${target} STATIC ${all_sources} ${all_headers})
  target_include_directories(${target} SYSTEM PUBLIC "${inc_dir}")
  target_compile_features(${target} PUBLIC c_std_11)
  # Generated code gets the firmware warning set, minus what it cannot pass:
  #   -Wno-pedantic         __X_hash_recursive() compares and casts a function
  #                         pointer to void * (lcm_coretypes.h's __lcm_hash_ptr).
  #   -Wno-unused-parameter the _decode_array_cleanup() of a type without
  #                         strings or variable arrays ignores its argument.
  # and -fno-strict-aliasing because lcm_coretypes.h encodes a float by
  # reading it through a uint32_t pointer. Source-file options come after the
  # target's, so these win over swarmhh_firmware_warnings.
  target_link_libraries(${target} PRIVATE swarmhh_firmware_warnings)
  set_source_files_properties(${all_sources} PROPERTIES
    COMPILE_OPTIONS "-Wno-pedantic;-Wno-unused-parameter;-fno-strict-aliasing")
endfunction()

# swarmhh_lcm_generate_python(<target> PACKAGE <name> OUTPUT_DIR <dir> LCM_FILES <file.lcm>...)
#
# lcm-gen --python for the same .lcm files as the C library: the package
# <dir>/<name>/<lcm package path>/<struct>.py (e.g. python/swarmhh_lcm/
# swarmhh/telemetry/robot_pose_t.py, imported as
# swarmhh_lcm.swarmhh.telemetry.robot_pose_t with <dir> on sys.path), made at
# build time by the ALL target <target>, never checked in. <name> is lcm-gen's
# --package-prefix; it does not enter a type's fingerprint, so the Python
# types decode what the C types encode. The generated code needs only the
# Python standard library (struct); reading a log file needs LCM's Python
# module (tools/python-requirements.txt).
#
# lcm-gen merges import lines into an existing package __init__.py, so the
# package is removed and made whole by one lcm-gen call over every file; the
# build then checks that it holds exactly the files named here (script mode
# above).
function(swarmhh_lcm_generate_python target)
  cmake_parse_arguments(ARG "" "PACKAGE;OUTPUT_DIR" "LCM_FILES" ${ARGN})
  if(NOT ARG_LCM_FILES OR NOT ARG_PACKAGE OR NOT ARG_OUTPUT_DIR)
    message(FATAL_ERROR "swarmhh_lcm_generate_python(${target}): PACKAGE, OUTPUT_DIR and LCM_FILES are required")
  endif()
  if(NOT SWARMHH_LCM_GEN)
    message(FATAL_ERROR "lcm-gen not found (Debian: apt install liblcm-bin / lcm)")
  endif()

  set(pkg_dir "${ARG_OUTPUT_DIR}/${ARG_PACKAGE}")
  set(lcm_files "")
  set(expected "__init__.py")  # relative to pkg_dir
  foreach(lcm IN LISTS ARG_LCM_FILES)
    get_filename_component(lcm "${lcm}" ABSOLUTE)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${lcm}")
    list(APPEND lcm_files "${lcm}")
    _swarmhh_lcm_parse_names("${lcm}" package structs)
    # Every level of the package gets an __init__.py.
    string(REPLACE "." "/" package_path "${package}")
    set(level "")
    string(REPLACE "." ";" parts "${package}")
    foreach(part IN LISTS parts)
      string(APPEND level "${part}/")
      list(APPEND expected "${level}__init__.py")
    endforeach()
    foreach(name IN LISTS structs)
      if(package_path)
        list(APPEND expected "${package_path}/${name}.py")
      else()
        list(APPEND expected "${name}.py")
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES expected)
  set(expected_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_files.txt")
  list(JOIN expected "\n" expected_text)
  file(CONFIGURE OUTPUT "${expected_file}" CONTENT "${expected_text}\n" @ONLY)

  set(outputs "")
  foreach(rel IN LISTS expected)
    list(APPEND outputs "${pkg_dir}/${rel}")
  endforeach()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${pkg_dir}
    COMMAND ${SWARMHH_LCM_GEN} --python --ppath ${ARG_OUTPUT_DIR} --package-prefix ${ARG_PACKAGE} ${lcm_files}
    COMMAND ${CMAKE_COMMAND} -DLCM_PY_DIR=${pkg_dir} -DLCM_PY_EXPECTED=${expected_file}
            -P ${CMAKE_CURRENT_FUNCTION_LIST_FILE}
    DEPENDS ${lcm_files} ${expected_file} ${CMAKE_CURRENT_FUNCTION_LIST_FILE}
    COMMENT "lcm-gen --python: ${ARG_PACKAGE} in ${ARG_OUTPUT_DIR}"
    VERBATIM)
  add_custom_target(${target} ALL DEPENDS ${outputs})
endfunction()
