# The neural-network layer, domain-free (DESIGN.md invariant 1): the int8
# MLP kernel and network (nn_dense, nn_net), the model blob and its
# validator (nn_blob), the double-buffered model holder (nn_model). Its
# include directories are itself and hh/ (for the blobs' shared CRC,
# hh_policy_crc32), so a robot, behaviour or HAL header fails to compile.
# On a core with the DSP extension (the Cortex-M4) nn_dense_s8 takes the
# SMLAD path; everywhere else the plain-C one (nn_dense.h).
add_library(swarmhh_nn STATIC
  nn_dense.c
  nn_net.c
  nn_blob.c
  nn_model.c
)
target_include_directories(swarmhh_nn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmhh_nn PUBLIC swarmhh_hh PRIVATE swarmhh_firmware_warnings)
