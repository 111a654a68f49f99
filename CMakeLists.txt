# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.20)
# The version, in this one place (semantic versioning; docs/CHANGELOG.md): --version, summary.json,
# CITATION.cff (checked by the citation.cff test) and the Debian package take it from here.
project(fragsim VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FRAGSIM_WERROR "Treat warnings as errors" OFF)
option(FRAGSIM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(FRAGSIM_TSAN "Build with the thread sanitizer" OFF)
option(FRAGSIM_FUZZ "Build the libFuzzer targets only (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FRAGSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(FRAGSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FRAGSIM_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)
find_package(HWY 1.0 REQUIRED)  # Highway (libhwy-dev): vector lanes, sim/*_lanes.cpp

# ---- sim: the simulator core. Depends on Eigen, CGAL and Highway only (CGAL in lattice.cpp only,
# Highway in the *_lanes.cpp files).
# lattice.cpp is compiled on its own with CGAL's usage requirements and -frounding-math (CGAL's
# interval arithmetic needs strict rounding; CGAL's cmake adds it for GCC only); the rest of the
# library only links CGAL's libraries. (Linking CGAL::CGAL to the whole library gave every file
# -frounding-math.)
add_library(fragsim_lattice OBJECT sim/lattice.cpp)
target_include_directories(fragsim_lattice PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fragsim_lattice PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)
target_compile_options(fragsim_lattice PRIVATE -frounding-math)
add_library(fragsim_sim STATIC
  sim/polygon.cpp
  sim/clip.cpp
  sim/clip_lanes.cpp
  sim/beam_lanes.cpp
  sim/gear_lanes.cpp
  sim/geometry_lanes.cpp
  sim/separation_lanes.cpp
  sim/model.cpp
  sim/contact.cpp
  sim/plate.cpp
  sim/broad_phase.cpp
  sim/world.cpp
  sim/scene.cpp
  sim/wave.cpp
  sim/fragments.cpp
  sim/sim_thread.cpp
  sim/parallel.cpp
)
target_include_directories(fragsim_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fragsim_sim PUBLIC Eigen3::Eigen Threads::Threads PRIVATE fragsim_lattice hwy::hwy)
# The lanes must do the scalar code's arithmetic exactly: no fused multiply-add in either
# (Highway turns on the AVX-512 target, which has it, inside the lane files; a build for a newer
# baseline than x86-64 would have it in the scalar counterparts: clip.cpp, contact.cpp, and
# world.cpp, which evaluates the beams and steps the integrator).
set_source_files_properties(
  sim/clip.cpp sim/contact.cpp sim/world.cpp sim/clip_lanes.cpp sim/beam_lanes.cpp sim/gear_lanes.cpp
  sim/geometry_lanes.cpp sim/separation_lanes.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Every function of the library starts on a 64-byte line: where it lands in a program otherwise
# depends on what else is linked, and that alone moved the benchmark by up to 1.2x for the same
# code (fragsim_bench, unaligned against aligned: the contact kernel 115.6 against 97.2 ns a
# pair, the 10^5 disc 2.46e6 against 2.66e6 polygon-steps/s; docs/performance.md#layout).
# The results are bit for bit the same.
target_compile_options(fragsim_sim PRIVATE -falign-functions=64)
target_compile_options(fragsim_lattice PRIVATE -falign-functions=64)

# The app's packages, found here so that their imported targets are visible to tests/ too.
find_path(TOMLPLUSPLUS_INCLUDE toml++/toml.h REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# MPI farming of sweeps: on whenever an MPI is found (Debian: libopenmpi-dev openmpi-bin).
find_package(MPI COMPONENTS CXX)
option(FRAGSIM_MPI "Build sweeps with MPI (mpirun -np N fragsim sweep ...)" ${MPI_CXX_FOUND})

# ---- render: snapshot drawing (OpenGL), offscreen OSMesa context, PNG sequences.
add_subdirectory(render)

# ---- app: the library the programs share, the frame pipeline, the CLI, the GUI, the Box2D harness.
add_subdirectory(app)

if(FRAGSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---- tests and benchmarks (own option: CGAL's package config resets BUILD_TESTING)
option(FRAGSIM_BUILD_TESTS "Build the tests and benchmarks" ON)
if(FRAGSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- install (docs/install.md): the programs and their man pages (app/), the shipped scenes and
# sweeps beside them in share/fragsim (found there at run time: app/lib/assets.h), the docs, the
# license in Debian's copyright format and the changelog.
install(DIRECTORY assets/scenes assets/sweeps DESTINATION ${CMAKE_INSTALL_DATADIR}/fragsim)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES app/package/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})
set(FRAGSIM_MAINTAINER "The fragsim developers <dev@fragsim.invalid>")
find_program(GZIP gzip REQUIRED)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/changelog.gz
  COMMAND ${CMAKE_COMMAND} -DCHANGELOG=${PROJECT_SOURCE_DIR}/docs/CHANGELOG.md -DOUTPUT=${PROJECT_BINARY_DIR}/changelog.gz
          -DPACKAGE=fragsim -DMAINTAINER=${FRAGSIM_MAINTAINER} -DGZIP=${GZIP} -P ${PROJECT_SOURCE_DIR}/app/package/changelog.cmake
  DEPENDS docs/CHANGELOG.md app/package/changelog.cmake
  COMMENT "changelog.gz from docs/CHANGELOG.md"
  VERBATIM)
add_custom_target(fragsim_changelog ALL DEPENDS ${PROJECT_BINARY_DIR}/changelog.gz)
install(FILES ${PROJECT_BINARY_DIR}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})

# ---- the Debian package: cpack --config build/CPackConfig.cmake -G DEB (docs/install.md#deb).
# Dependencies from dpkg-shlibdeps (dpkg-dev) on the installed programs, plus the font the frames
# and the app draw their text with.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME fragsim)
set(CPACK_PACKAGE_VENDOR "The fragsim developers")
set(CPACK_PACKAGE_CONTACT "${FRAGSIM_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "fragmentation of brittle solids with a discrete element model")
# The extended description (CPack puts the summary above it as the synopsis).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "fragsim simulates the fragmentation of brittle solids in two dimensions with
the discrete element model of F. Kun and H. J. Herrmann (1996): a random
Voronoi tessellation of rigid convex polygons held together by elastic beams
that break under stretching and bending. It runs the paper's explosion and
impact experiments headless, in sweeps over seeds and parameters (also on MPI
ranks), renders frame sequences offscreen, and fits the fragment mass
distribution. fragsim-gui shows a solid breaking as it runs.")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${FRAGSIM_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
if(TARGET fragsim_python)
  # The module is built for one Python (Debian 12: 3.11) and imports numpy (app/python/).
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", ${FRAGSIM_PYTHON_DEPENDS}")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox, ffmpeg")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
include(CPack)
