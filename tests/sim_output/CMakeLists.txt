# Tests of the simulator's outputs (sim_host/output) and of the swarmhh-sim
# command (sim_host/app): cmocka executables, one per source file, plus a
# replay of a telemetry log through LCM's own lcm-logplayer.
set(out_libs swarmhh_sim_output)
include_directories(${PROJECT_SOURCE_DIR}/tests/sil)  # sil_support.hpp

swarmhh_add_cmocka_test(test_sim_output_format SOURCES test_format.cpp LIBS ${out_libs})
swarmhh_add_cmocka_test(test_sim_output_atomic_file SOURCES test_atomic_file.cpp LIBS ${out_libs})
swarmhh_add_cmocka_test(test_sim_output_policy_file SOURCES test_policy_file.cpp LIBS ${out_libs})
swarmhh_add_cmocka_test(test_sim_output_metrics_writer SOURCES test_metrics_writer.cpp LIBS ${out_libs})
target_compile_definitions(test_sim_output_metrics_writer PRIVATE SWARMHH_VERSION="${PROJECT_VERSION}")
swarmhh_add_cmocka_test(test_sim_output_telemetry_log SOURCES test_telemetry_log.cpp LIBS ${out_libs})
swarmhh_add_cmocka_test(test_sim_output_map_picture SOURCES test_map_picture.cpp LIBS ${out_libs})
swarmhh_add_cmocka_test(test_sim_output_progress_bar SOURCES test_progress_bar.cpp LIBS ${out_libs})
swarmhh_add_cmocka_test(test_sim_output_replay_trace SOURCES test_replay_trace.cpp LIBS ${out_libs})

swarmhh_add_cmocka_test(test_sim_app_cli SOURCES test_cli.cpp LIBS ${out_libs})
target_compile_definitions(test_sim_app_cli PRIVATE SWARMHH_SIM_EXE="$<TARGET_FILE:swarmhh-sim>")
add_dependencies(test_sim_app_cli swarmhh-sim)

if(LCM_LOGPLAYER)
  add_test(NAME sim_telemetry_log_replays_in_lcm_logplayer
    COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:swarmhh-sim> -DLOGPLAYER=${LCM_LOGPLAYER}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/logplayer_run
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_logplayer.cmake)
  set_tests_properties(sim_telemetry_log_replays_in_lcm_logplayer PROPERTIES LABELS "unit" TIMEOUT 120)
else()
  message(STATUS "lcm-logplayer not found: sim_telemetry_log_replays_in_lcm_logplayer is not registered")
endif()
