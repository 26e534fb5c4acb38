# The swarmhh Python package (python/swarmhh): the simulator as a library
# through pybind11 (Debian's pybind11-dev), built for Debian's python3, the
# interpreter of the project's .venv. The package is assembled in
# ${PROJECT_BINARY_DIR}/python/swarmhh (its .py files copied there at build
# time beside the _core module); tools/install_deps.sh puts that folder's
# parent on .venv's path (swarmhh.pth), so `import swarmhh` works in .venv
# after the release build with no step of its own. Not in sanitizer builds:
# an ASan module would need the runtime preloaded into python.
if(SWARMHH_SANITIZE)
  message(STATUS "python/: the swarmhh module is not built with sanitizers (release preset builds it)")
  return()
endif()

if(NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's: .venv's base (another python3 may come first on PATH)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(_pkg ${PROJECT_BINARY_DIR}/python/swarmhh)
pybind11_add_module(swarmhh_py_core MODULE core.cpp)
set_target_properties(swarmhh_py_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${_pkg})
target_link_libraries(swarmhh_py_core PRIVATE swarmhh_sim_output swarmhh_warnings)

file(GLOB _py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarmhh/*.py)
set(_copied)
foreach(_f IN LISTS _py)
  get_filename_component(_n ${_f} NAME)
  add_custom_command(OUTPUT ${_pkg}/${_n}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_f} ${_pkg}/${_n}
    DEPENDS ${_f} COMMENT "swarmhh package: ${_n}")
  list(APPEND _copied ${_pkg}/${_n})
endforeach()
add_custom_target(swarmhh_python ALL DEPENDS ${_copied} swarmhh_py_core)

# Tests (pytest in .venv: PettingZoo's API test, seed determinism).
set(SWARMHH_VENV_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python3)
set(py_tests
  python_parallel_api test_parallel_api.py
  python_seed_determinism test_determinism.py
  python_env_contents test_env.py
  python_example_q_over_heuristics test_example.py)
while(py_tests)
  list(POP_FRONT py_tests name file)
  add_test(NAME ${name}
           COMMAND ${SWARMHH_VENV_PYTHON} -m pytest -q -p no:cacheprovider python/tests/${file}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
    LABELS "python"
    TIMEOUT 600)
endwhile()
