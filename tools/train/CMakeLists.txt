# The host DDQN trainer (chapter 6; docs/dqn.md): the float MLP, Adam, the
# replay memory and the Double DQN step on Eigen (mlp.hpp, adam.hpp,
# replay.hpp, ddqn.*), and post-training quantisation to the firmware's
# model blob with the integer reference of its arithmetic (quantise.*).
# Host only; the firmware never links it. It links hh/ for the blobs' CRC.
add_library(swarmhh_train STATIC ddqn.cpp quantise.cpp trainer_state.cpp)
target_include_directories(swarmhh_train PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Single-threaded and deterministic: Eigen's products use no threads here.
target_compile_definitions(swarmhh_train PUBLIC EIGEN_DONT_PARALLELIZE)
target_link_libraries(swarmhh_train PUBLIC Eigen3::Eigen swarmhh_hh PRIVATE swarmhh_warnings)
# Eigen unoptimised is some fifty times slower, and the simulator's DQN
# robots train and quantise in process: the sanitizer (Debug) build compiles
# the trainer at -O2 so its SIL tests run in minutes (the sanitizers still
# instrument it).
if(CMAKE_BUILD_TYPE STREQUAL "Debug")
  target_compile_options(swarmhh_train PRIVATE -O2)
endif()

# The Cortex-M4 check image's compiled-in model and its reference outputs
# (hal/board/mps2_an386/board_nn_model.{c,h}, generated, checked in).
add_executable(swarmhh-nn-board-model board_model.cpp)
target_link_libraries(swarmhh-nn-board-model PRIVATE swarmhh_train swarmhh_warnings)

# swarmhh-train: offline training from a run's logged transitions (LCM log
# file) to model files swarmhh-sim --load-policy reads.
find_package(CLI11 CONFIG REQUIRED)
add_executable(swarmhh-train swarmhh_train.cpp)
target_link_libraries(swarmhh-train PRIVATE swarmhh_sim_output CLI11::CLI11 PkgConfig::LCM swarmhh_warnings)
