# The host simulator: a library (world, sensors, radio, loop, outputs) that
# tests and benchmarks link, and the swarmhh-sim command.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(nlohmann_json 3.10 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

add_library(swarmhh_sim STATIC
  physics/physics_world.cpp
  physics/box2d_world.cpp
  physics/ode_world.cpp
  env/scenario.cpp
  env/scenario_file.cpp
  env/layout.cpp
  env/dirt_field.cpp
  sensors/sensing.cpp
  radio/radio_channel.cpp
  sim/sim_config.cpp
  sim/sim_robot.cpp
  sim/world.cpp
  sim/interval_metrics.cpp
  sim/decision_tracker.cpp
  sim/simulation.cpp
  sim/attacker.cpp
  sim/dqn_host.cpp
  ${PROJECT_SOURCE_DIR}/hal/sim/hal_sim.cpp
)
# Box2D's step timers without the clock (physics/box2d_timer.cpp): the
# object goes into every program that links the simulator (an archive member
# nothing references would be left out), and only against a shared Box2D,
# whose b2Timer it interposes.
get_target_property(SWARMHH_BOX2D_TYPE box2d::box2d TYPE)
if(SWARMHH_BOX2D_TYPE STREQUAL "SHARED_LIBRARY" OR SWARMHH_BOX2D_TYPE STREQUAL "UNKNOWN_LIBRARY")
  add_library(swarmhh_box2d_timer OBJECT physics/box2d_timer.cpp)
  target_include_directories(swarmhh_box2d_timer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(swarmhh_box2d_timer PRIVATE box2d::box2d swarmhh_hal swarmhh_warnings)
  target_sources(swarmhh_sim INTERFACE $<TARGET_OBJECTS:swarmhh_box2d_timer>)
  target_link_libraries(swarmhh_sim PUBLIC ${CMAKE_DL_LIBS})
else()
  target_sources(swarmhh_sim PRIVATE physics/box2d_timer_none.cpp)
endif()
target_include_directories(swarmhh_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/hal/sim)
target_link_libraries(swarmhh_sim
  PUBLIC swarmhh_firmware swarmhh_proto swarmhh_train box2d::box2d PkgConfig::ODE PkgConfig::TOMLPP nlohmann_json::nlohmann_json
         PkgConfig::CAIRO PkgConfig::LCM
  PRIVATE swarmhh_warnings)

# Run outputs (RunObserver implementations): metrics CSV/JSON, the LCM
# telemetry log, cairo pictures, the progress bar, Q-policy files; all written
# atomically.
add_library(swarmhh_sim_output STATIC
  output/atomic_file.cpp
  output/policy_file.cpp
  output/model_file.cpp
  output/run_folder.cpp
  output/format.cpp
  output/run_info.cpp
  output/metrics_writer.cpp
  output/telemetry_log.cpp
  output/map_picture.cpp
  output/progress_bar.cpp
  output/replay_trace.cpp
)
# fontconfig: cairo's text loads fonts through it; we free its caches at exit.
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
target_link_libraries(swarmhh_sim_output PUBLIC swarmhh_sim PRIVATE PkgConfig::FONTCONFIG swarmhh_warnings)
target_compile_definitions(swarmhh_sim_output PRIVATE SWARMHH_VERSION="${PROJECT_VERSION}")

# The swarmhh-sim command.
add_executable(swarmhh-sim app/main.cpp)
target_link_libraries(swarmhh-sim PRIVATE swarmhh_sim_output CLI11::CLI11 swarmhh_warnings)
