# SPDX-License-Identifier: GPL-3.0-or-later
# End to end: `fragsim reproduce` on a tiny disc (--set solid.diameter=8, one seed) writes the
# report with all five sweeps (the stretch-against-all table and the energy sweep's speeds among them), the build that made the runs, the command with its --set, and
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
             "## Sweep `table2`" "## Sweep `paper`" "## Sweep `potential`" "## Sweep `tmax`" "## Sweep `energy`"
             "### Breaking in compression: stretch against all" "### The explosion's initial speeds"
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
