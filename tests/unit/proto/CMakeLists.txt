# Unit tests of proto/: one cmocka test per source file of proto/frame, and
# a build check that the firmware-side proto libraries hold no mutable
# globals (DESIGN.md invariant 3).

# Sample messages and field-by-field equality, shared by the tests (and the
# fuzz seed writer, which uses proto_samples only).
add_library(swarmhh_proto_test_samples STATIC frame/proto_samples.c)
target_include_directories(swarmhh_proto_test_samples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/frame)
target_link_libraries(swarmhh_proto_test_samples PUBLIC swarmhh_proto PRIVATE swarmhh_warnings)

add_library(swarmhh_proto_test_assert STATIC frame/proto_msg_assert.c)
target_link_libraries(swarmhh_proto_test_assert
  PUBLIC swarmhh_proto_test_samples swarmhh::cmocka PRIVATE swarmhh_warnings)

swarmhh_add_cmocka_test(test_proto_crc32 SOURCES frame/test_crc32.c LIBS swarmhh_proto)
swarmhh_add_cmocka_test(test_proto_status SOURCES frame/test_status.c LIBS swarmhh_proto)
swarmhh_add_cmocka_test(test_proto_payload SOURCES frame/test_payload.c LIBS swarmhh_proto_test_assert)
swarmhh_add_cmocka_test(test_proto_frame SOURCES frame/test_frame.c LIBS swarmhh_proto_test_assert)
swarmhh_add_cmocka_test(test_proto_siphash SOURCES frame/test_siphash.c LIBS swarmhh_proto)
swarmhh_add_cmocka_test(test_proto_replay SOURCES frame/test_replay.c LIBS swarmhh_proto)

# No mutable statics: objdump the archives for data objects in writable
# sections. A canary library with one mutable static proves the check can fail.
set(check_script ${CMAKE_CURRENT_SOURCE_DIR}/check_no_mutable_statics.cmake)
add_test(NAME proto_libraries_have_no_mutable_statics
  COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP}
          "-DARCHIVES=$<TARGET_FILE:swarmhh_proto_types>;$<TARGET_FILE:swarmhh_proto>"
          -P ${check_script})
add_library(swarmhh_proto_mutable_static_canary STATIC mutable_static_canary.c)
add_test(NAME proto_mutable_static_check_catches_a_canary
  COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP}
          -DARCHIVES=$<TARGET_FILE:swarmhh_proto_mutable_static_canary>
          -P ${check_script})
# Passes only if the check names both canary statics (not on any other failure).
set_tests_properties(proto_mutable_static_check_catches_a_canary PROPERTIES
  PASS_REGULAR_EXPRESSION "canary_counter \\(\\.bss\\).*canary_total \\(\\.data\\)|canary_total \\(\\.data\\).*canary_counter \\(\\.bss\\)")
set_tests_properties(proto_libraries_have_no_mutable_statics proto_mutable_static_check_catches_a_canary
  PROPERTIES LABELS "unit")
