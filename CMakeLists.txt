# swarmhh: firmware, HAL implementations, proto, host simulator and tools.
# The same firmware sources build for the host (tests, simulator) and for a
# Cortex-M4 (cmake/toolchain-arm-none-eabi.cmake); see CMakePresets.json.
cmake_minimum_required(VERSION 3.25)
project(swarmhh VERSION 0.1.0 DESCRIPTION "Hyper-heuristic swarm robotics" LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SWARMHH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWARMHH_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
set(SWARMHH_FUZZ_SECONDS 30 CACHE STRING "Wall time [s] the fuzz tests run")

include(cmake/Warnings.cmake)
include(cmake/LcmGen.cmake)

if(NOT CMAKE_CROSSCOMPILING)
  enable_language(CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  include(cmake/Dependencies.cmake)
  # Position-independent code everywhere on the host: the simulator's static
  # libraries are linked into the Python module (python/), a shared object.
  # It changes no result (no FMA on x86-64's baseline; fingerprints pass).
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(SWARMHH_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  endif()
endif()

enable_testing()

# Layers, bottom-up (DESIGN.md): message definitions, the HAL contract and
# its implementations, the firmware that uses only the HAL.
add_subdirectory(proto)
add_subdirectory(hal)
add_subdirectory(firmware)

if(CMAKE_CROSSCOMPILING)
  # The board image and its QEMU smoke test.
  add_subdirectory(hal/board/mps2_an386)
else()
  add_subdirectory(sim_host)
  add_subdirectory(tools/policy)
  add_subdirectory(tools/train)
  add_subdirectory(tests)
  add_subdirectory(bench)
  add_subdirectory(python)
endif()
