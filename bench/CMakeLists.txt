# Benchmarks: print figures, never pass/fail (CONVENTIONS.md). Meaningful in
# the release preset: `cmake --build --preset release --target swarmhh-bench-rtf`.
add_executable(swarmhh-bench-rtf sim_rtf.cpp)
target_link_libraries(swarmhh-bench-rtf PRIVATE swarmhh_sim swarmhh_warnings)
