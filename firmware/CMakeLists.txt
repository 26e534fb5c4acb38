# The firmware: one library, the same sources for host and Cortex-M4.
# Sub-folders are the layers of DESIGN.md: robot/ (the tick), controller/
# (who picks the heuristic: the seam, one file per controller), perception/
# (the sense snapshot and neighbour table, read by every layer above),
# behaviours/ (heuristics and shared avoidance), motion/ (kinematics, target reaching),
# util/ (maths, HAL-backed random), hh/ (domain-free learners and group decisions),
# nn/ (domain-free int8 MLP inference and model blobs).
add_subdirectory(hh)
add_subdirectory(nn)

add_library(swarmhh_firmware STATIC
  util/fw_math.c
  util/fw_random.c
  motion/kinematics.c
  motion/target_reaching.c
  behaviours/collision_avoidance.c
  behaviours/gap_avoidance.c
  behaviours/heuristic.c
  behaviours/stall_watch.c
  behaviours/heuristic_set.c
  behaviours/exploring.c
  behaviours/flocking.c
  behaviours/circling.c
  behaviours/raster_scan.c
  behaviours/neighbourhood.c
  behaviours/docking.c
  behaviours/line.c
  behaviours/bridging.c
  behaviours/sweeping.c
  behaviours/action.c
  perception/sense.c
  perception/neighbours.c
  perception/q_state.c
  controller/controller.c
  controller/fixed.c
  controller/random.c
  controller/group_radio.c
  controller/mab.c
  controller/q_radio.c
  controller/q.c
  controller/q_actions.c
  controller/host.c
  controller/dqn_learner.c
  controller/dqn.c
  controller/dqn_actions.c
  robot/reward.c
  robot/telemetry.c
  robot/robot.c
  robot/controller_spec.c
)
target_include_directories(swarmhh_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmhh_firmware
  PUBLIC swarmhh_hal swarmhh_proto swarmhh_hh swarmhh_nn
  PRIVATE swarmhh_firmware_warnings)
# libm: glibc on the host, newlib on the board.
target_link_libraries(swarmhh_firmware PUBLIC m)
