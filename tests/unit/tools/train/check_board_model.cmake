# Regenerates the board check image's model with swarmhh-nn-board-model and
# fails if it differs from the checked-in board_nn_model.{c,h}.
#   cmake -DGENERATOR=<exe> -DWORK=<dir> -DCHECKED_IN=<dir> -P check_board_model.cmake
cmake_policy(VERSION 3.25)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${GENERATOR}" "${WORK}/board_nn_model.c" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${GENERATOR} failed (${rc})")
endif()
foreach(f board_nn_model.c board_nn_model.h)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/${f}" "${CHECKED_IN}/${f}" RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${CHECKED_IN}/${f} is not what ${GENERATOR} writes now: regenerate it "
                        "(build/release/tools/train/swarmhh-nn-board-model hal/board/mps2_an386/board_nn_model.c)")
  endif()
endforeach()
