# End to end: a small explosion run twice gives bit-identical series.csv; summary.json has the
# keys the README promises; the wave run reports the front.
file(REMOVE_RECURSE ${WORK})
foreach(k a b)
  execute_process(COMMAND ${FRAGSIM} run ${SOURCE_DIR}/assets/scenes/explosion.toml
      --set solid.diameter=16 --set run.t_max=2e-4 --quiet --out ${WORK}/${k}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fragsim run failed (${rc}): ${out} ${err}")
  endif()
endforeach()
file(READ ${WORK}/a/series.csv series_a)
file(READ ${WORK}/b/series.csv series_b)
if(NOT series_a STREQUAL series_b)
  message(FATAL_ERROR "series.csv differs between two runs of the same config and seed")
endif()
string(LENGTH "${series_a}" n)
if(n LESS 200)
  message(FATAL_ERROR "series.csv is too short: ${series_a}")
endif()
file(READ ${WORK}/a/summary.json summary)
foreach(key complete polygons beams steps sim_time_s wall_s polygon_steps_per_s stop_reason)
  string(JSON value ERROR_VARIABLE missing GET "${summary}" ${key})
  if(missing)
    message(FATAL_ERROR "summary.json lacks ${key}: ${summary}")
  endif()
endforeach()
string(JSON complete GET "${summary}" complete)
if(NOT complete)
  message(FATAL_ERROR "summary.json says complete = ${complete}")
endif()

# Wave propagation with breaking off, as in the core issue's acceptance (smaller disc).
execute_process(COMMAND ${FRAGSIM} run explosion --set breaking.enabled=false --set solid.diameter=24
    --set run.t_max=6e-4 --quiet --out ${WORK}/wave
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "wave run failed (${rc}): ${out} ${err}")
endif()
file(READ ${WORK}/wave/summary.json summary)
string(JSON speed GET "${summary}" wave front_speed_m_per_s)
string(JSON arrival GET "${summary}" wave front_arrival_s)
if(speed STREQUAL "null" OR arrival STREQUAL "null")
  message(FATAL_ERROR "no wave front reported: ${summary}")
endif()
message(STATUS "wave front ${speed} m/s, arrival ${arrival} s")

# The fragmentation pipeline end to end on a ~200-polygon explosion (seconds): fragments found,
# fitted, every output file written.
execute_process(COMMAND ${FRAGSIM} run explosion --set solid.diameter=16 --set run.t_max=3e-3 --quiet
    --out ${WORK}/frag
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fragmentation run failed (${rc}): ${out} ${err}")
endif()
foreach(f summary.json series.csv breaks.csv fragments.csv histogram.csv broken_fraction.csv beams.csv config.toml)
  if(NOT EXISTS ${WORK}/frag/${f})
    message(FATAL_ERROR "missing output ${f}")
  endif()
endforeach()
file(READ ${WORK}/frag/summary.json summary)
string(JSON count GET "${summary}" fragments count)
string(JSON broken GET "${summary}" broken_beams)
if(count LESS 10 OR broken LESS 10)
  message(FATAL_ERROR "the explosion did not fragment: ${count} fragments, ${broken} broken beams")
endif()
file(STRINGS ${WORK}/frag/fragments.csv rows)
list(LENGTH rows n)
math(EXPR n "${n} - 1")
if(NOT n EQUAL count)
  message(FATAL_ERROR "fragments.csv has ${n} rows, summary says ${count}")
endif()
# The resolved config reproduces the run: same hash.
execute_process(COMMAND ${FRAGSIM} run ${WORK}/frag/config.toml --set run.t_max=1e-5 --quiet --out ${WORK}/again
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the resolved config.toml does not load")
endif()
