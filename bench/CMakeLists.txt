# Benchmarks: print figures, never pass/fail (CONVENTIONS.md). Meaningful in
# the release preset: `cmake --build --preset release --target swarmhh-bench-rtf`.
# The board's (instructions per control tick under QEMU) are in board/, built
# by the cortex-m4 preset.
add_executable(swarmhh-bench-rtf sim_rtf.cpp)
target_link_libraries(swarmhh-bench-rtf PRIVATE swarmhh_sim swarmhh_warnings)

# The DDQN trainer's gradient steps per second and GFLOP/s on one core
# (and PyTorch's, when it is installed): build/release/bench/swarmhh-bench-train
add_executable(swarmhh-bench-train train_steps.cpp)
target_link_libraries(swarmhh-bench-train PRIVATE swarmhh_train swarmhh_warnings)

# The simulator's real-time factor for 5 DQN robots with in-process training
# on, against the same run without, as a ratio: build/release/bench/swarmhh-bench-rtf-dqn
add_executable(swarmhh-bench-rtf-dqn sim_rtf_dqn.cpp)
target_link_libraries(swarmhh-bench-rtf-dqn PRIVATE swarmhh_sim swarmhh_warnings)

# The simulator's real-time factor with authenticated radio (a radio key:
# SipHash-2-4 on every frame, docs/security.md) against without, as a
# ratio: build/release/bench/swarmhh-bench-rtf-auth [robots [seconds [repeats]]]
add_executable(swarmhh-bench-rtf-auth sim_rtf_auth.cpp)
target_link_libraries(swarmhh-bench-rtf-auth PRIVATE swarmhh_sim swarmhh_warnings)
