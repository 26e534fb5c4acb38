# Benchmarks: print figures, never pass/fail (CONVENTIONS.md). Meaningful in
# the release preset: `cmake --build --preset release --target swarmhh-bench-rtf`.
# The board's (instructions per control tick under QEMU) are in board/, built
# by the cortex-m4 preset.
add_executable(swarmhh-bench-rtf sim_rtf.cpp)
target_link_libraries(swarmhh-bench-rtf PRIVATE swarmhh_sim swarmhh_warnings)
