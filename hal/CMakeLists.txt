# The HAL contract (header only) and the host-side implementations.
add_library(swarmhh_hal INTERFACE)
target_include_directories(swarmhh_hal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(fake)
endif()
