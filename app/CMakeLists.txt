# SPDX-License-Identifier: GPL-3.0-or-later
# app/: the programs built on sim/ and render/, by layer.
#   lib/         fragsim_app: configs, the run loop and its outputs, checkpoints, statistics,
#                the uniaxial measurement, sweeps, plots, MPI dispatch; shared by every program
#   frames/      fragsim_frames: the offscreen frame-sequence pipeline (fragsim_app + fragsim_render)
#   crosscheck/  fragsim_crosscheck: our contacts against Box2D 2.4.1
#   cli/         the `fragsim` executable, one file per subcommand
#   gui/         the desktop app `fragsim-gui`
#   python/      the Python module `fragsim` (pybind11; docs/python.md)

add_library(fragsim_app STATIC
  lib/config.cpp
  lib/assets.cpp
  lib/run.cpp
  lib/run_record.cpp
  lib/run_outputs.cpp
  lib/damage.cpp
  lib/order_parameters.cpp
  lib/resources.cpp
  lib/run_rules.cpp
  lib/output.cpp
  lib/format.cpp
  lib/statistics.cpp
  lib/sweep.cpp
  lib/sweep_report.cpp
  lib/reproduce.cpp
  lib/worker_pool.cpp
  lib/plots.cpp
  lib/uniaxial.cpp
  lib/checkpoint.cpp
  lib/mpi_dispatch.cpp
  lib/vtk_writer.cpp
  ${PROJECT_BINARY_DIR}/build_info.cpp
)
target_include_directories(fragsim_app PUBLIC ${PROJECT_SOURCE_DIR} ${TOMLPLUSPLUS_INCLUDE})
# The git commit the build was made from (lib/build_info.h), looked up at every build.
find_package(Git QUIET)
add_custom_target(fragsim_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
          -DOUTPUT=${PROJECT_BINARY_DIR}/build_info.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/lib/build_info.cmake
  BYPRODUCTS ${PROJECT_BINARY_DIR}/build_info.cpp
  COMMENT "fragsim build commit"
  VERBATIM)
add_dependencies(fragsim_app fragsim_build_info)
target_link_libraries(fragsim_app PUBLIC fragsim_sim nlohmann_json::nlohmann_json)
# zlib for --vtk-compress (lib/vtk_writer.cpp; Debian zlib1g-dev, also libpng's dependency).
find_package(ZLIB REQUIRED)
target_link_libraries(fragsim_app PRIVATE ZLIB::ZLIB)
target_compile_definitions(fragsim_app PUBLIC
  FRAGSIM_VERSION="${PROJECT_VERSION}"
  FRAGSIM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# MPI farming of sweeps (FRAGSIM_MPI, found in the top CMakeLists.txt).
if(FRAGSIM_MPI)
  target_link_libraries(fragsim_app PUBLIC MPI::MPI_CXX)
  target_compile_definitions(fragsim_app PUBLIC FRAGSIM_HAVE_MPI=1)
endif()

# ---- the offscreen frame pipeline behind `fragsim render` and `fragsim figures`.
add_library(fragsim_frames STATIC frames/frame_sequence.cpp)
target_link_libraries(fragsim_frames PUBLIC fragsim_app fragsim_render)

# ---- Box2D 2.4.1 (Debian libbox2d-dev): only for the contact cross-check and speed baseline.
find_path(BOX2D_INCLUDE box2d/box2d.h REQUIRED)
find_library(BOX2D_LIBRARY box2d REQUIRED)
add_library(fragsim_box2d INTERFACE)
target_include_directories(fragsim_box2d INTERFACE ${BOX2D_INCLUDE})
target_link_libraries(fragsim_box2d INTERFACE ${BOX2D_LIBRARY})
add_library(fragsim_crosscheck STATIC crosscheck/check_contacts.cpp)
target_link_libraries(fragsim_crosscheck PUBLIC fragsim_sim fragsim_box2d)

# ---- fragsim: the command-line tool (beside fragsim-gui at the top of the build folder).
add_executable(fragsim
  cli/main.cpp
  cli/common.cpp
  cli/run.cpp
  cli/resume.cpp
  cli/sweep.cpp
  cli/reproduce.cpp
  cli/elastic.cpp
  cli/render.cpp
  cli/figures.cpp
  cli/check_contacts.cpp
  cli/keys.cpp
  cli/scenes.cpp
)
target_link_libraries(fragsim PRIVATE fragsim_frames fragsim_crosscheck CLI11::CLI11)
set_target_properties(fragsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

install(TARGETS fragsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
include(${CMAKE_CURRENT_SOURCE_DIR}/man.cmake)
fragsim_man_page(fragsim "fragmentation of brittle solids with the discrete element model of Kun and Herrmann"
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/fragsim.h2m)
# ---- the Python module `fragsim` (pybind11): app/python/.
add_subdirectory(python)

# ---- fragsim-gui: the desktop app (its own executable: libGL through GLFW, never OSMesa).
add_subdirectory(gui)
