# Build checks of the firmware's shape (issue 10; DESIGN.md invariants 1-3),
# each with a canary that proves it can fail:
#   - no mutable statics in the firmware, hh and nn libraries (objdump over the
#     archives; the check and its canary library live in tests/unit/proto/);
#   - no include cycle among firmware units or folders (tools/checks/include_cycles.py);
#   - behaviours call no hal_*() and hold no HAL handle; hh/ includes only
#     hh/ and C standard headers, nn/ only nn/, hh/ and C standard headers
#     (tools/checks/no_hal_in_behaviours.py).
# The canaries run the scripts on fixture trees under fixtures/ and pass only
# when the check names the planted offence (PASS_REGULAR_EXPRESSION), not on
# any other failure; the clean fixture proves the checks accept allowed use.

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(checks ${PROJECT_SOURCE_DIR}/tools/checks)
set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

# --- No mutable statics (invariant 3) in the firmware and hh libraries. The
# proto canary (proto_mutable_static_check_catches_a_canary) runs this same
# script on a library with one .bss and one .data static and must see both.
set(statics_check ${PROJECT_SOURCE_DIR}/tests/unit/proto/check_no_mutable_statics.cmake)
add_test(NAME firmware_library_has_no_mutable_statics
  COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP}
          -DARCHIVES=$<TARGET_FILE:swarmhh_firmware> -P ${statics_check})
add_test(NAME hh_library_has_no_mutable_statics
  COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP}
          -DARCHIVES=$<TARGET_FILE:swarmhh_hh> -P ${statics_check})
add_test(NAME nn_library_has_no_mutable_statics
  COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP}
          -DARCHIVES=$<TARGET_FILE:swarmhh_nn> -P ${statics_check})

# --- No include cycle among firmware units or folders.
add_test(NAME firmware_has_no_include_cycles
  COMMAND ${Python3_EXECUTABLE} ${checks}/include_cycles.py --root ${PROJECT_SOURCE_DIR}/firmware)
add_test(NAME include_cycle_check_passes_a_clean_tree
  COMMAND ${Python3_EXECUTABLE} ${checks}/include_cycles.py --root ${fixtures}/clean/firmware)
add_test(NAME include_cycle_check_catches_a_unit_cycle
  COMMAND ${Python3_EXECUTABLE} ${checks}/include_cycles.py --root ${fixtures}/unit_cycle/firmware)
set_tests_properties(include_cycle_check_catches_a_unit_cycle PROPERTIES
  PASS_REGULAR_EXPRESSION "include cycle among units: a/x -> a/y -> a/x")
add_test(NAME include_cycle_check_catches_a_folder_cycle
  COMMAND ${Python3_EXECUTABLE} ${checks}/include_cycles.py --root ${fixtures}/folder_cycle/firmware)
set_tests_properties(include_cycle_check_catches_a_folder_cycle PROPERTIES
  PASS_REGULAR_EXPRESSION "include cycle among folders: a -> b -> a")

# --- Behaviours reach no hardware; hh/ stays domain-free.
set(hal_include ${PROJECT_SOURCE_DIR}/hal/include)
add_test(NAME behaviours_use_no_hal_and_hh_is_domain_free
  COMMAND ${Python3_EXECUTABLE} ${checks}/no_hal_in_behaviours.py
          --root ${PROJECT_SOURCE_DIR}/firmware --hal-include ${hal_include})
add_test(NAME no_hal_check_passes_a_clean_tree
  COMMAND ${Python3_EXECUTABLE} ${checks}/no_hal_in_behaviours.py
          --root ${fixtures}/clean/firmware --hal-include ${hal_include})
add_test(NAME no_hal_check_catches_hal_use
  COMMAND ${Python3_EXECUTABLE} ${checks}/no_hal_in_behaviours.py
          --root ${fixtures}/hal_use/firmware --hal-include ${hal_include})
# Every planted offence, in the order the script reports them.
set_tests_properties(no_hal_check_catches_hal_use PROPERTIES
  PASS_REGULAR_EXPRESSION "bad\\.c:5: calls hal_led_set\\(\\).*bad\\.c:5: reaches a HAL handle \\(->hal\\).*bad\\.h:3: names the HAL handle type hal_t.*hh_bad\\.c:2: includes \"behaviours/bad\\.h\".*hh_bad\\.c:3: includes <swarmhh/hal/hal\\.h>.*nn_bad\\.c:2: includes \"behaviours/bad\\.h\", not an nn/ or hh/ header")

set_tests_properties(
  firmware_library_has_no_mutable_statics hh_library_has_no_mutable_statics nn_library_has_no_mutable_statics
  firmware_has_no_include_cycles include_cycle_check_passes_a_clean_tree
  include_cycle_check_catches_a_unit_cycle include_cycle_check_catches_a_folder_cycle
  behaviours_use_no_hal_and_hh_is_domain_free no_hal_check_passes_a_clean_tree no_hal_check_catches_hal_use
  PROPERTIES LABELS "checks" ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
