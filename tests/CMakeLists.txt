# Host tests: cmocka unit tests mirroring the source tree, fuzzers, and
# build checks of the firmware's shape (checks/).
include(${PROJECT_SOURCE_DIR}/cmake/Testing.cmake)

add_subdirectory(unit/firmware)
add_subdirectory(unit/hal)
add_subdirectory(unit/proto)
add_subdirectory(unit/tools/train)
add_subdirectory(sil)
if(SWARMHH_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(sim_output)
add_subdirectory(policy)
add_subdirectory(campaign)
add_subdirectory(log)
add_subdirectory(golden)
add_subdirectory(checks)
add_subdirectory(examples)
