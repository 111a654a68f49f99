# Tests of render/ and of `fragsim render` / `fragsim figures` (included from tests/CMakeLists.txt).

# Benchmark (prints figures, not a test): tests/bench/bench_render.cpp
add_executable(fragsim_bench_render bench/bench_render.cpp ${PROJECT_SOURCE_DIR}/app/render_command.cpp)
target_link_libraries(fragsim_bench_render PRIVATE fragsim_app fragsim_render)
