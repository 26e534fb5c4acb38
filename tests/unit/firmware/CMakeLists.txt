# One cmocka test per firmware source file, mirroring firmware/. A firmware
# .c without its test_<name>.c here fails the configure step.
file(GLOB_RECURSE _fw_sources RELATIVE ${PROJECT_SOURCE_DIR}/firmware
     CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/firmware/*.c)
foreach(_src IN LISTS _fw_sources)
  get_filename_component(_dir ${_src} DIRECTORY)
  get_filename_component(_name ${_src} NAME_WE)
  set(_test ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/test_${_name}.c)
  if(NOT EXISTS ${_test})
    message(FATAL_ERROR "firmware/${_src} has no unit test: expected tests/unit/firmware/${_dir}/test_${_name}.c")
  endif()
  if(_dir MATCHES "^hh")
    # The domain barrier: hh tests see the hh library and nothing else.
    set(_libs swarmhh_hh)
  elseif(_dir MATCHES "^nn")
    # nn/ is domain-free too: its tests see the nn library (and hh's CRC).
    set(_libs swarmhh_nn)
  else()
    set(_libs swarmhh_firmware swarmhh_hal_fake)
  endif()
  swarmhh_add_cmocka_test(test_fw_${_dir}_${_name}
    SOURCES ${_test}
    LIBS ${_libs})
endforeach()

# Adding a heuristic, shown (firmware/README.md): the test-only Standing
# heuristic is its file pair under behaviours/extra/ and its #include and
# one line in behaviours/extra/repository_extra.h (what BHV_REPOSITORY would
# get), in a build of the firmware of its own; nothing else changes.
get_target_property(_fw_lib_sources swarmhh_firmware SOURCES)
list(TRANSFORM _fw_lib_sources PREPEND ${PROJECT_SOURCE_DIR}/firmware/)
add_library(swarmhh_firmware_with_standing STATIC ${_fw_lib_sources}
            ${CMAKE_CURRENT_SOURCE_DIR}/behaviours/extra/standing.c)
target_include_directories(swarmhh_firmware_with_standing PUBLIC ${PROJECT_SOURCE_DIR}/firmware
                           ${CMAKE_CURRENT_SOURCE_DIR}/behaviours/extra)
target_compile_definitions(swarmhh_firmware_with_standing PUBLIC
  [[BHV_REPOSITORY_TEST_INCLUDE="repository_extra.h"]])
target_link_libraries(swarmhh_firmware_with_standing PUBLIC swarmhh_hal swarmhh_proto swarmhh_hh swarmhh_nn m
                      PRIVATE swarmhh_firmware_warnings)
swarmhh_add_cmocka_test(test_fw_behaviours_registry_extra
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/behaviours/extra/test_standing.c
  LIBS swarmhh_firmware_with_standing swarmhh_hal_fake)
