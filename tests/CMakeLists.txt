# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)

# Unit and physics tests, one file per file under test (docs/contributing.md#tests).
add_executable(fragsim_tests
  test_polygon.cpp
  test_clip.cpp
  test_clip_lanes.cpp
  test_lanes.cpp
  test_lattice.cpp
  test_contact.cpp
  test_plate.cpp
  test_order_parameters.cpp
  test_beam.cpp
  test_gear.cpp
  test_world.cpp
  test_wave.cpp
  test_scene.cpp
  test_fragments.cpp
  test_statistics.cpp
  test_plots.cpp
  test_sweep.cpp
  test_sweep_report.cpp
  test_worker_pool.cpp
  test_uniaxial.cpp
  test_run.cpp
  test_damage.cpp
  test_output.cpp
  test_snapshot.cpp
  test_config.cpp
  test_assets.cpp
  test_vtk_writer.cpp
)
# GMP's C++ rationals: the exact half-plane clip that test_plate.cpp checks the plate against.
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
target_link_libraries(fragsim_tests PRIVATE fragsim_app GTest::gtest_main ${GMPXX_LIBRARY} ${GMP_LIBRARY})
# The lane tests compare with scalar code inlined here (beam.h, gear.h): no fused multiply-add
# in it either (as in the library's lane files and their scalar counterparts, CMakeLists.txt).
set_source_files_properties(test_lanes.cpp test_clip_lanes.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_compile_definitions(fragsim_tests PRIVATE FRAGSIM_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The CGAL cross-check of the clipper lives in its own executable (CGAL is slow to compile).
add_executable(fragsim_tests_cgal test_clip_cgal.cpp)
target_link_libraries(fragsim_tests_cgal PRIVATE fragsim_sim CGAL::CGAL GTest::gtest_main)
set_source_files_properties(test_clip_cgal.cpp PROPERTIES COMPILE_OPTIONS "-frounding-math")
if(FRAGSIM_SANITIZE)
  # CGAL 5.5's arrangement iterators downcast through void pointers (UBSan's vptr check flags
  # them inside CGAL::intersection); the reference side of this test only, not our code.
  set_source_files_properties(test_clip_cgal.cpp PROPERTIES COMPILE_OPTIONS "-frounding-math;-fno-sanitize=vptr")
endif()

include(GoogleTest)
gtest_discover_tests(fragsim_tests DISCOVERY_TIMEOUT 60)
gtest_discover_tests(fragsim_tests_cgal DISCOVERY_TIMEOUT 60)

# beta_mle against Debian's plfit (libplfit-dev), where it is installed (.ci/install-deps installs it).
find_path(PLFIT_INCLUDE_DIR plfit.h PATH_SUFFIXES plfit)
find_library(PLFIT_LIBRARY plfit)
if(PLFIT_INCLUDE_DIR AND PLFIT_LIBRARY)
  add_executable(fragsim_tests_plfit test_plfit.cpp)
  target_include_directories(fragsim_tests_plfit PRIVATE ${PLFIT_INCLUDE_DIR})
  target_link_libraries(fragsim_tests_plfit PRIVATE fragsim_app ${PLFIT_LIBRARY} GTest::gtest_main)
  target_compile_definitions(fragsim_tests_plfit PRIVATE FRAGSIM_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(fragsim_tests_plfit DISCOVERY_TIMEOUT 60)
else()
  message(STATUS "plfit not found: the plfit cross-check (tests/test_plfit.cpp) is not built")
endif()

# End-to-end tests of the command-line tool.
add_test(NAME cli.version COMMAND fragsim --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^fragsim [0-9]+\\.[0-9]+\\.[0-9]+, commit ([0-9a-f]+(-dirty\\??)?|unknown)\n$")
add_test(NAME cli.run_small COMMAND ${CMAKE_COMMAND}
  -DFRAGSIM=$<TARGET_FILE:fragsim> -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_run
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_run.cmake)
add_test(NAME cli.reproduce_small COMMAND ${CMAKE_COMMAND}
  -DFRAGSIM=$<TARGET_FILE:fragsim> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_reproduce
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_reproduce.cmake)
add_test(NAME cli.keys_match_readme COMMAND ${CMAKE_COMMAND}
  -DFRAGSIM=$<TARGET_FILE:fragsim> -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_keys_readme.cmake)
# Every key's stated valid range (fragsim keys, docs/config.md) is the range the config check applies.
add_test(NAME cli.keys_ranges COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_keys_ranges.py
  $<TARGET_FILE:fragsim> ${CMAKE_CURRENT_BINARY_DIR}/cli_keys_ranges)
set_tests_properties(cli.keys_ranges PROPERTIES TIMEOUT 180)
# Every relative link in the Markdown files resolves (file and #anchor).
add_test(NAME docs.links COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_links.cmake)
# Every source file names its license (GPL-3.0-or-later, LICENSE).
add_test(NAME license.spdx COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_spdx.cmake)
add_test(NAME cli.bad_config COMMAND ${CMAKE_COMMAND}
  -DFRAGSIM=$<TARGET_FILE:fragsim> -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_bad
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_config.cmake)

include(${CMAKE_CURRENT_SOURCE_DIR}/render_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/box2d_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/gui_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/package_tests.cmake)

add_subdirectory(bench)

# The Python module (app/python/): tests/python/, one CTest test per file, with Debian's pytest.
if(TARGET fragsim_python)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/python)  # pytest's --basetemp folders go in it
  set(env PYTHONPATH=${FRAGSIM_PYTHON_DIR} FRAGSIM_CLI=$<TARGET_FILE:fragsim> MPLBACKEND=Agg ${FRAGSIM_PYTHON_TEST_ENV})
  foreach(name module_config module_world module_run module_render examples)
    add_test(NAME python.${name} COMMAND ${FRAGSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
      --basetemp=${CMAKE_CURRENT_BINARY_DIR}/python/${name} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${env}")
  endforeach()
endif()

# Reliability: SIGKILL + resume and SIGTERM + resume give the uninterrupted run's outputs.
add_test(NAME cli.resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_resume.sh $<TARGET_FILE:fragsim>
  ${CMAKE_CURRENT_BINARY_DIR}/cli_resume)
add_test(NAME cli.bad_config_corpus COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_corpus.sh $<TARGET_FILE:fragsim>
  ${CMAKE_CURRENT_SOURCE_DIR}/configs/bad ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_corpus)

# Reliability of the set-up path: overflowing values, the memory guard, signals while building.
add_test(NAME cli.reliability COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_reliability.sh $<TARGET_FILE:fragsim>
  ${CMAKE_CURRENT_BINARY_DIR}/cli_reliability)
set_tests_properties(cli.reliability PROPERTIES TIMEOUT 300)
# Every key of the key table with extreme numbers and bad strings: refused in one line (exit 2)
# or a finite, complete 10-step run. ~30 s in Release; under the sanitizers (3-5x slower) every
# 4th input only, so the ASan stage stays within minutes.
set(key_property_sample 1)
if(FRAGSIM_SANITIZE)
  set(key_property_sample 4)
endif()
add_test(NAME cli.key_property COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_key_property.py
  $<TARGET_FILE:fragsim> ${CMAKE_CURRENT_BINARY_DIR}/cli_key_property --sample ${key_property_sample})
set_tests_properties(cli.key_property PROPERTIES TIMEOUT 300)
# Bad sweep files (bad or duplicate series values, unknown keys) and render options: exit 2.
add_test(NAME cli.bad_options COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_options.py
  $<TARGET_FILE:fragsim> ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_options)
set_tests_properties(cli.bad_options PROPERTIES TIMEOUT 300)
# What fragsim run prints: --quiet, --summary, the result lines against summary.json, progress.
add_test(NAME cli.output COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_output.py
  $<TARGET_FILE:fragsim> ${CMAKE_CURRENT_BINARY_DIR}/cli_output ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.output PROPERTIES TIMEOUT 120)
# SIGINT during a render's set-up, simulation and drawing: exit 130, never a complete summary.
add_test(NAME cli.render_interrupt COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_render_interrupt.sh $<TARGET_FILE:fragsim>
  ${CMAKE_CURRENT_BINARY_DIR}/cli_render_interrupt)
set_tests_properties(cli.render_interrupt PROPERTIES TIMEOUT 300)

# fragsim render's views: fit never zooms back; initial says when polygons leave it, and which view holds them.
add_test(NAME cli.render_view COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_render_view.py
  $<TARGET_FILE:fragsim> ${CMAKE_CURRENT_BINARY_DIR}/cli_render_view)
set_tests_properties(cli.render_view PROPERTIES TIMEOUT 300)
# fragsim-gui's bad options: exit 2 in one line before a window opens (no display needed).
if(TARGET fragsim-gui)
  add_test(NAME cli.gui_options COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_gui_options.py
    $<TARGET_FILE:fragsim-gui>)
  set_tests_properties(cli.gui_options PROPERTIES TIMEOUT 120)
endif()
# SIGINT/SIGTERM while a sweep plans, runs and pools and while the renderer starts: exit 130 within
# 1 s, nothing half-written; an interrupted sweep says what it kept and the same command finishes it.
add_test(NAME cli.signals COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_signals.sh $<TARGET_FILE:fragsim>
  ${CMAKE_CURRENT_BINARY_DIR}/cli_signals)
set_tests_properties(cli.signals PROPERTIES TIMEOUT 300)
# Sweeps on MPI ranks: identical numbers to serial and threads; a killed worker loses nothing.
find_program(MPIRUN mpirun)
if(FRAGSIM_MPI AND MPIRUN)
  add_test(NAME cli.sweep_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_mpi.sh $<TARGET_FILE:fragsim>
    ${CMAKE_CURRENT_SOURCE_DIR}/sweeps/tiny.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_mpi)
  set_tests_properties(cli.sweep_mpi PROPERTIES TIMEOUT 300)
endif()

# ParaView output: the VTK series read back with VTK's own reader (python3-vtk9) against the
# run's tables, compressed or not, after SIGINT and SIGKILL; errors (tests/cli_vtk.sh).
add_test(NAME cli.vtk COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_vtk.sh $<TARGET_FILE:fragsim>
  ${CMAKE_CURRENT_BINARY_DIR}/cli_vtk render)
set_tests_properties(cli.vtk PROPERTIES TIMEOUT 120)
