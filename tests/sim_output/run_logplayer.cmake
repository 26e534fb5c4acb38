# lcm-logplayer, LCM's own tool, replays a swarmhh-sim telemetry log: run the
# simulator, then play the log onto the in-process memq:// provider (never
# UDP multicast) 1000× faster than recorded, and check that it exits 0 and
# published every pose event.
# -DSIM=<swarmhh-sim> -DLOGPLAYER=<lcm-logplayer> -DWORK=<scratch dir>
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${SIM} --seconds 30 --robots 2 --quiet --out ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "swarmhh-sim failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${LOGPLAYER} --verbose --speed=1000 --lcm-url=memq:// ${WORK}/telemetry.lcmlog
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lcm-logplayer did not finish cleanly (${rc}): ${err}")
endif()
# --verbose prints one line per published event: "<time> Channel <name> size <n>".
string(REGEX MATCHALL "Channel SWARMHH_POSE +size" poses "${out}")
list(LENGTH poses n)
set(want 62)  # 2 robots × (30 s / 1 s + 1)
if(NOT n EQUAL want)
  message(FATAL_ERROR "lcm-logplayer published ${n} SWARMHH_POSE events, expected ${want}:\n${out}")
endif()
string(REGEX MATCHALL "Channel SWARMHH_HEURISTIC +size" heur "${out}")
list(LENGTH heur nh)
if(nh LESS 2)
  message(FATAL_ERROR "lcm-logplayer published ${nh} SWARMHH_HEURISTIC events, expected at least 2")
endif()
file(REMOVE_RECURSE ${WORK})
message(STATUS "lcm-logplayer replayed ${n} pose and ${nh} heuristic events")
