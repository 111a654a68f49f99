# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets (clang only: cmake -DCMAKE_CXX_COMPILER=clang++ -DFRAGSIM_FUZZ=ON).
# Run: fuzz_clip tests/fuzz/corpus_clip -max_total_time=60 (CI does, with a fresh copy of the corpus).
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -g -O1)
# With the lanes it compares (contact.cpp calls the separation lanes; clip_lanes.cpp holds the switch).
add_executable(fuzz_clip fuzz_clip.cpp ${PROJECT_SOURCE_DIR}/sim/clip.cpp ${PROJECT_SOURCE_DIR}/sim/contact.cpp
  ${PROJECT_SOURCE_DIR}/sim/polygon.cpp ${PROJECT_SOURCE_DIR}/sim/clip_lanes.cpp
  ${PROJECT_SOURCE_DIR}/sim/separation_lanes.cpp)
target_include_directories(fuzz_clip PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_clip PRIVATE Eigen3::Eigen hwy::hwy)
# The beam, Gear and geometry lanes against the scalar code (clip_lanes.cpp holds the switch).
add_executable(fuzz_lanes fuzz_lanes.cpp ${PROJECT_SOURCE_DIR}/sim/beam_lanes.cpp ${PROJECT_SOURCE_DIR}/sim/gear_lanes.cpp
  ${PROJECT_SOURCE_DIR}/sim/geometry_lanes.cpp ${PROJECT_SOURCE_DIR}/sim/clip_lanes.cpp)
target_include_directories(fuzz_lanes PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_lanes PRIVATE Eigen3::Eigen hwy::hwy)
add_executable(fuzz_config fuzz_config.cpp ${PROJECT_SOURCE_DIR}/app/lib/config.cpp ${PROJECT_SOURCE_DIR}/app/lib/format.cpp
  ${PROJECT_SOURCE_DIR}/app/lib/assets.cpp)
target_include_directories(fuzz_config PRIVATE ${PROJECT_SOURCE_DIR} ${TOMLPLUSPLUS_INCLUDE})
target_link_libraries(fuzz_config PRIVATE Eigen3::Eigen)
target_compile_definitions(fuzz_config PRIVATE FRAGSIM_VERSION="${PROJECT_VERSION}"
  FRAGSIM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# The command line: app/cli's sources (not main.cpp) instrumented, the libraries they call not
# (the fuzzer parses and never runs an action).
set(cli_dir ${PROJECT_SOURCE_DIR}/app/cli)
add_executable(fuzz_cli fuzz_cli.cpp ${cli_dir}/common.cpp ${cli_dir}/run.cpp ${cli_dir}/resume.cpp ${cli_dir}/sweep.cpp
  ${cli_dir}/reproduce.cpp ${cli_dir}/elastic.cpp ${cli_dir}/render.cpp ${cli_dir}/figures.cpp
  ${cli_dir}/check_contacts.cpp ${cli_dir}/keys.cpp ${cli_dir}/scenes.cpp)
target_include_directories(fuzz_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_cli PRIVATE fragsim_frames fragsim_crosscheck CLI11::CLI11)
# The lane comparisons need the scalar code's arithmetic: no fused multiply-add (clang contracts
# within an expression by default), as the library's lane files and their scalar counterparts.
foreach(t fuzz_clip fuzz_lanes fuzz_config fuzz_cli)
  target_compile_options(${t} PRIVATE ${fuzz_flags} -ffp-contract=off)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
