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
  else()
    set(_libs swarmhh_firmware swarmhh_hal_fake)
  endif()
  swarmhh_add_cmocka_test(test_fw_${_dir}_${_name}
    SOURCES ${_test}
    LIBS ${_libs})
endforeach()
