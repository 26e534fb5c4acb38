# swarmhh-policy: the Q-policy file tool (info, to-c). Host only; it reads
# files through output/policy_file.hpp, so it checks them with the
# firmware's own loader.
add_executable(swarmhh-policy main.cpp)
target_link_libraries(swarmhh-policy PRIVATE swarmhh_sim_output swarmhh_warnings)
