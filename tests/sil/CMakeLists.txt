# Software-in-the-loop tests: the real firmware on the simulator.
set(SIL_TMP_DIR ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${SIL_TMP_DIR})
set(SIL_TESTS sensors falling statics calibration cleaning radio world determinism scenario_files behaviours flocking mab bridging sweeping reward wide_gaps q q_actions dqn security)
foreach(name ${SIL_TESTS})
  add_executable(test_sil_${name} test_${name}.cpp)
  target_link_libraries(test_sil_${name} PRIVATE swarmhh_sim swarmhh::cmocka swarmhh_warnings)
  target_compile_definitions(test_sil_${name} PRIVATE SIL_TMP_DIR="${SIL_TMP_DIR}")
  add_test(NAME test_sil_${name} COMMAND test_sil_${name})
  set_tests_properties(test_sil_${name} PROPERTIES LABELS "sil;sil-box2d" TIMEOUT 1500
    ENVIRONMENT "SWARMHH_SIL_PHYSICS=box2d")
endforeach()
# The same tests, the same assertions, on the ODE backend (label sil-ode;
# docs/physics.md): only in the optimised build, to keep CI time modest (the
# ASan tree runs the Box2D ones).
# Not dqn: its learning test trains five runs' networks (minutes on ODE)
# and is about the learner, not the physics.
set(SIL_ODE_TESTS ${SIL_TESTS})
list(REMOVE_ITEM SIL_ODE_TESTS dqn)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  foreach(name ${SIL_ODE_TESTS})
    add_test(NAME test_sil_${name}_ode COMMAND test_sil_${name})
    set_tests_properties(test_sil_${name}_ode PROPERTIES LABELS "sil;sil-ode" TIMEOUT 1500
      ENVIRONMENT "SWARMHH_SIL_PHYSICS=ode")
  endforeach()
endif()
# Scenario files the tests load (tests/sil/scenarios).
target_compile_definitions(test_sil_wide_gaps PRIVATE SIL_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
# Usage follows what the heuristics pay (tests/sil/mab_usage_check.py): 39
# runs of 2000 s, so only in the optimised gcc build, whose runs the bounds
# were set on (the runs are deterministic per build).
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_test(NAME mab_usage_follows_the_yardsticks
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mab_usage_check.py $<TARGET_FILE:swarmhh-sim>)
  set_tests_properties(mab_usage_follows_the_yardsticks PROPERTIES LABELS "sil" TIMEOUT 900
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
