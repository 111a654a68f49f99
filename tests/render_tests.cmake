# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of render/ and of `fragsim render` (included from tests/CMakeLists.txt). Headless: the
# GL tests draw through OSMesa (llvmpipe), no display needed. About 3 s in all.
#   test_render_colormap        colour maps against their published tables
#   test_render_frame_geometry  what is drawn where, fonts (no GL)
#   test_render_png             PNG round trip, tEXt metadata, encoder queue
#   test_render_offscreen       hand-built two-square scene: pixel colours (GL)
#   test_render_plate           the plate: snapshot, fitted band, its pixels in the plate scene (GL)
#   test_render_reference       seeded scene against tests/reference/*.png (GL); owns main():
#                               `fragsim_render_tests --update-reference` regenerates it
#   test_frame_sequence         the frame-sequence pipeline and the `fragsim render` CLI
add_executable(fragsim_render_tests
  test_render_colormap.cpp
  test_render_frame_geometry.cpp
  test_render_png.cpp
  test_render_offscreen.cpp
  test_render_plate.cpp
  test_render_reference.cpp
  test_frame_sequence.cpp
)
target_link_libraries(fragsim_render_tests PRIVATE fragsim_frames GTest::gtest)
target_compile_definitions(fragsim_render_tests PRIVATE
  FRAGSIM_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  FRAGSIM_EXECUTABLE="$<TARGET_FILE:fragsim>")
add_dependencies(fragsim_render_tests fragsim)
gtest_discover_tests(fragsim_render_tests TEST_PREFIX "render." DISCOVERY_TIMEOUT 60)

# Benchmark (prints figures; not a test): render + encode time of a 1000 x 1000 frame of the
# paper's disc, and the simulation's slowdown with 100 frames rendered.
add_executable(fragsim_bench_render bench/bench_render.cpp)
target_link_libraries(fragsim_bench_render PRIVATE fragsim_frames)
