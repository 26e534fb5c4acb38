# Message definitions (DESIGN.md invariant 7): every radio and telemetry type
# is one .lcm file here; lcm-gen's C output is the library
# swarmhh_proto_types, and frame/ is the radio frame codec swarmhh_proto.
# Both build for the host and for the Cortex-M4. On the host, lcm-gen's
# Python output of the same files is the package swarmhh_lcm in
# <build>/python (target swarmhh_lcm_python), which tools/swarmhh-log reads
# telemetry logs with.
#
# (When SWARMHH_FUZZ is on, tests/fuzz adds libFuzzer coverage
# instrumentation to both targets.)

set(swarmhh_lcm_files
  # Radio messages, Table 3.2.
  radio/voting_t.lcm
  radio/heuristic_score_t.lcm
  radio/q_score_t.lcm
  radio/control_t.lcm
  radio/beacon_t.lcm
  radio/team_t.lcm
  # Telemetry for the host.
  telemetry/robot_pose_t.lcm
  telemetry/robot_led_t.lcm
  telemetry/robot_heuristic_t.lcm
  telemetry/interval_reward_t.lcm
  telemetry/group_decision_t.lcm
  telemetry/group_lead_t.lcm
  telemetry/q_iteration_t.lcm
  telemetry/mab_update_t.lcm
  telemetry/dqn_transition_t.lcm
  telemetry/radio_rx_t.lcm
  # Host to robot: model blobs on the model channel (hal_ops_t.model_receive).
  model/model_chunk_t.lcm)

swarmhh_lcm_generate(swarmhh_proto_types LCM_FILES ${swarmhh_lcm_files})

if(NOT CMAKE_CROSSCOMPILING)
  swarmhh_lcm_generate_python(swarmhh_lcm_python
    PACKAGE swarmhh_lcm OUTPUT_DIR ${PROJECT_BINARY_DIR}/python LCM_FILES ${swarmhh_lcm_files})
endif()

add_subdirectory(frame)
