# swarmhh_proto: the payload codec, the radio frame codec and CRC-32 over the
# lcm-gen types. Firmware code (C11, no heap, no mutable globals); users
# include "swarmhh/proto/frame.h" (or payload.h, crc32.h, status.h,
# siphash.h, replay.h).
add_library(swarmhh_proto STATIC
  crc32.c
  frame.c
  payload.c
  replay.c
  siphash.c
  status.c)
target_include_directories(swarmhh_proto PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(swarmhh_proto PUBLIC c_std_11)
target_link_libraries(swarmhh_proto
  PUBLIC swarmhh_proto_types
  PRIVATE swarmhh_firmware_warnings)
