# The hyper-heuristic layer, domain-free (DESIGN.md invariant 1): it is its
# own library whose only include directory is this folder, so a robot,
# behaviour or HAL header included here fails to compile.
add_library(swarmhh_hh STATIC
  hh_random.c
  hh_bandit.c
  hh_qtable.c
  hh_team.c
  hh_advice.c
  hh_policy.c
  hh_group.c
  hh_decision.c
)
target_include_directories(swarmhh_hh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarmhh_hh PRIVATE swarmhh_firmware_warnings)
# libm (sqrtf, logf): glibc on the host, newlib on the board.
target_link_libraries(swarmhh_hh PUBLIC m)
