# SPDX-License-Identifier: GPL-3.0-or-later
# End to end: `fragsim reproduce` on a tiny disc (--set solid.diameter=8, one seed) writes the
# report with all four sweeps, the build that made the runs, the command with its --set, and
# every plot it links; a --set of a key that a sweep varies is refused before anything runs.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${FRAGSIM} reproduce --seeds 1 --set solid.diameter=8 --threads 2
    --out ${WORK}/out --doc ${WORK}/doc/reproduction.md
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fragsim reproduce failed (${rc}): ${out} ${err}")
endif()
file(READ ${WORK}/doc/reproduction.md doc)
foreach(text "by `fragsim reproduce --seeds 1 --set solid.diameter=8` (fragsim "
             "## Sweep `table2`" "## Sweep `paper`" "## Sweep `potential`" "## Sweep `tmax`"
             "| t_theta = 4 deg | 0.03 | 1 |" "| paper's contact law | 0.04 | 1 |"
             "--seeds 1 --set solid.diameter=8` (fragsim " "Made by: fragsim ")
  string(FIND "${doc}" "${text}" at)
  if(at LESS 0)
    message(FATAL_ERROR "reproduction.md lacks '${text}':\n${doc}")
  endif()
endforeach()
# (No brackets in the pattern: CMake does not split a list inside square brackets.)
find_program(GNUPLOT gnuplot)
if(GNUPLOT)  # the plots are optional (docs/outputs.md#sweep); .ci/install-deps installs gnuplot
string(REGEX MATCHALL "\\(reproduction/[A-Za-z0-9_]+\\.png\\)" links "${doc}")
list(LENGTH links count)
if(count LESS 8)
  message(FATAL_ERROR "reproduction.md links ${count} plots:\n${doc}")
endif()
foreach(link ${links})
  string(REGEX REPLACE "^\\((.*)\\)$" "\\1" file "${link}")
  if(NOT EXISTS ${WORK}/doc/${file})
    message(FATAL_ERROR "reproduction.md links ${file}, which was not written")
  endif()
endforeach()
endif()

execute_process(COMMAND ${FRAGSIM} reproduce --seeds 1 --set run.t_max=1e-3
    --out ${WORK}/refused --doc ${WORK}/refused_doc/reproduction.md
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "reproduce --set run.t_max (varied by sweep tmax) was accepted: ${out}")
endif()
string(FIND "${err}" "tmax.toml: --set run.t_max=1e-3: series 'paper's contact law' varies run.t_max" at)
if(at LESS 0)
  message(FATAL_ERROR "unclear refusal of --set run.t_max: ${err}")
endif()
if(EXISTS ${WORK}/refused OR EXISTS ${WORK}/refused_doc)
  message(FATAL_ERROR "a refused reproduce left output folders behind")
endif()

# Every gnuplot script kept beside its PNG names no absolute path, and redraws its PNG when run
# from its own folder in a copy of that folder moved elsewhere (docs/outputs.md#plot-scripts).
if(GNUPLOT)
  file(GLOB_RECURSE scripts ${WORK}/out/*.gp)
  list(LENGTH scripts count)
  if(count LESS 8)
    message(FATAL_ERROR "the sweeps kept ${count} gnuplot scripts")
  endif()
  foreach(script ${scripts})
    file(READ ${script} text)
    if(text MATCHES "['\"][/~]" OR text MATCHES "${WORK}")
      message(FATAL_ERROR "${script} names an absolute path:\n${text}")
    endif()
  endforeach()
  file(REMOVE_RECURSE ${WORK}/moved)
  file(COPY ${WORK}/out/paper DESTINATION ${WORK}/moved)
  file(RENAME ${WORK}/out/paper ${WORK}/out/paper_away)
  file(GLOB scripts ${WORK}/moved/paper/*.gp)
  foreach(script ${scripts})
    string(REGEX REPLACE "\\.gp$" ".png" png "${script}")
    file(REMOVE ${png})
    get_filename_component(name ${script} NAME)
    execute_process(COMMAND ${GNUPLOT} ${name} WORKING_DIRECTORY ${WORK}/moved/paper RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR NOT EXISTS ${png})
      message(FATAL_ERROR "${name}, run in a moved copy of its folder, did not redraw its PNG (${rc}): ${err}")
    endif()
  endforeach()
  file(RENAME ${WORK}/out/paper_away ${WORK}/out/paper)
endif()
