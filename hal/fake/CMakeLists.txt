# The scriptable fake HAL for unit tests (host only).
add_library(swarmhh_hal_fake STATIC hal_fake.c)
target_include_directories(swarmhh_hal_fake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmhh_hal_fake PUBLIC swarmhh_hal PRIVATE swarmhh_firmware_warnings)
