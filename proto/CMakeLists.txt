# Message definitions (DESIGN.md invariant 7): every radio and telemetry type
# is one .lcm file here; lcm-gen's C output is the library
# swarmhh_proto_types, and frame/ is the radio frame codec swarmhh_proto.
# Both build for the host and for the Cortex-M4.
#
# (When SWARMHH_FUZZ is on, tests/fuzz adds libFuzzer coverage
# instrumentation to both targets.)

swarmhh_lcm_generate(swarmhh_proto_types
  LCM_FILES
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
    telemetry/q_iteration_t.lcm)

add_subdirectory(frame)
