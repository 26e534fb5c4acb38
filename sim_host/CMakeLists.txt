# The host simulator: a library (world, sensors, radio, loop, outputs) that
# tests and benchmarks link, and the swarmhh-sim command.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(nlohmann_json 3.10 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

add_library(swarmhh_sim STATIC
  physics/box2d_world.cpp
  env/scenario.cpp
  env/scenario_file.cpp
  env/layout.cpp
  env/dirt_field.cpp
  sensors/sensing.cpp
  radio/radio_channel.cpp
  sim/simulation.cpp
  ${PROJECT_SOURCE_DIR}/hal/sim/hal_sim.cpp
)
target_include_directories(swarmhh_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/hal/sim)
target_link_libraries(swarmhh_sim
  PUBLIC swarmhh_firmware swarmhh_proto box2d::box2d PkgConfig::TOMLPP nlohmann_json::nlohmann_json
         PkgConfig::CAIRO PkgConfig::LCM
  PRIVATE swarmhh_warnings)
