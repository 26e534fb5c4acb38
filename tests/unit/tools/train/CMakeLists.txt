# Unit tests of the host DDQN trainer (tools/train), one per source: the
# MLP's gradient, Adam, the replay memory, the Double DQN step, and the
# quantisation with its integer reference against the firmware's nn/.
swarmhh_add_cmocka_test(test_train_mlp SOURCES test_mlp.cpp LIBS swarmhh_train)
swarmhh_add_cmocka_test(test_train_adam SOURCES test_adam.cpp LIBS swarmhh_train)
swarmhh_add_cmocka_test(test_train_replay SOURCES test_replay.cpp LIBS swarmhh_train)
swarmhh_add_cmocka_test(test_train_ddqn SOURCES test_ddqn.cpp LIBS swarmhh_train)
swarmhh_add_cmocka_test(test_train_quantise SOURCES test_quantise.cpp LIBS swarmhh_train swarmhh_nn)
swarmhh_add_cmocka_test(test_train_trainer_state SOURCES test_trainer_state.cpp LIBS swarmhh_train)

# The board check image's generated model (hal/board/mps2_an386/board_nn_model.*)
# is what swarmhh-nn-board-model writes now. Float calibration may round
# differently under another compiler or optimisation level, so the file is
# pinned to the release preset's build (gcc, -O3), which wrote it (the host
# preset's clang debug build writes the same bytes at this commit, which is
# not promised).
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_test(NAME board_nn_model_is_current
    COMMAND ${CMAKE_COMMAND}
      -DGENERATOR=$<TARGET_FILE:swarmhh-nn-board-model>
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/board_nn_model_run
      -DCHECKED_IN=${PROJECT_SOURCE_DIR}/hal/board/mps2_an386
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_board_model.cmake)
  set_tests_properties(board_nn_model_is_current PROPERTIES LABELS "unit")
endif()

# swarmhh-train from a dqn run's log to model files swarmhh-sim loads.
add_test(NAME swarmhh_train_round_trip
  COMMAND ${CMAKE_COMMAND} -DSIM=$<TARGET_FILE:swarmhh-sim> -DTRAIN=$<TARGET_FILE:swarmhh-train>
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/swarmhh_train_run -P ${CMAKE_CURRENT_SOURCE_DIR}/check_swarmhh_train.cmake)
set_tests_properties(swarmhh_train_round_trip PROPERTIES LABELS "unit" TIMEOUT 120)
