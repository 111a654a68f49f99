# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module `fragsim` (docs/python.md): pybind11 (Debian pybind11-dev, python3-dev) over
# the libraries the CLI links. Built by default; FRAGSIM_PYTHON=OFF leaves it out.
#
# The interpreter: Python3_EXECUTABLE, else Debian's /usr/bin/python3 when it exists (its
# python3-numpy, python3-pytest and python3-matplotlib serve the module, the tests and the
# examples; a python3 earlier on the PATH may lack them), else the first python3 found.
option(FRAGSIM_PYTHON "Build the Python module fragsim (pybind11)" ON)
if(NOT FRAGSIM_PYTHON)
  return()
endif()
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the fragsim module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(FATAL_ERROR "the Python module needs Python 3 with its headers (Debian: python3-dev); "
                      "give -DPython3_EXECUTABLE=... or -DFRAGSIM_PYTHON=OFF")
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
if(numpy_missing)
  message(FATAL_ERROR "${Python3_EXECUTABLE} has no numpy, which the fragsim module needs (Debian: python3-numpy "
                      "for /usr/bin/python3); give -DPython3_EXECUTABLE=/usr/bin/python3, or -DFRAGSIM_PYTHON=OFF")
endif()
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "the Python module needs pybind11 (Debian: pybind11-dev), or -DFRAGSIM_PYTHON=OFF")
endif()

# The static libraries go into a shared object: position-independent code. Without semantic
# interposition GCC still inlines across their functions, so the CLI built from the same objects
# steps as fast as before (tests/bench/bench_python.py).
set(FRAGSIM_PIC_LIBRARIES fragsim_lattice fragsim_sim fragsim_app fragsim_frames fragsim_render fragsim_draw fragsim_image)
set_target_properties(${FRAGSIM_PIC_LIBRARIES} PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(library ${FRAGSIM_PIC_LIBRARIES})
  target_compile_options(${library} PRIVATE -fno-semantic-interposition)
endforeach()

# NO_EXTRAS: no link-time optimisation of the module (the libraries are not LTO objects) and no strip.
pybind11_add_module(fragsim_python MODULE NO_EXTRAS module.cpp)
# OSMesa only (fragsim_render): the module never loads libGL, as the CLI.
target_link_libraries(fragsim_python PRIVATE fragsim_frames)
# The libraries' symbols stay inside the module (no clash with other extensions' libpng, ...).
target_link_options(fragsim_python PRIVATE -Wl,--exclude-libs,ALL)
# build/python/fragsim.cpython-*.so: PYTHONPATH=build/python python3 -c 'import fragsim'.
set_target_properties(fragsim_python PROPERTIES OUTPUT_NAME fragsim LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# For tests/python (tests/CMakeLists.txt): where the module is and the Python to run it with. A
# sanitized module runs in an unsanitized Python with the sanitizer's runtime preloaded, and
# libstdc++ with it (python3 does not link it: ASan would find no __cxa_throw to intercept).
set(FRAGSIM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
set(FRAGSIM_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")
set(FRAGSIM_PYTHON_TEST_ENV "" CACHE INTERNAL "")
if(FRAGSIM_SANITIZE)
  foreach(library asan stdc++)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${library}.so OUTPUT_VARIABLE lib_${library}
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
  endforeach()
  set(FRAGSIM_PYTHON_TEST_ENV "LD_PRELOAD=${lib_asan}:${lib_stdc++}" CACHE INTERNAL "")
endif()

# Installed where Debian's python3 looks under the prefix: /usr/lib/python3/dist-packages for
# the prefix /usr (Debian's own packages), <prefix>/lib/python3.X/dist-packages otherwise (for
# /usr/local that is on python3's path; for another prefix, add it to PYTHONPATH).
# The prefix is read when installing, not when configuring: CPack installs into /usr for the
# .deb whatever CMAKE_INSTALL_PREFIX the build was configured with.
set(FRAGSIM_PYTHON_INSTALL_DIR "" CACHE STRING
    "Where `cmake --install` puts the fragsim module, relative to the prefix (empty: by the prefix, as above)")
# For the .deb's dependencies (the top CMakeLists.txt): the Python this module is built for.
math(EXPR next_minor "${Python3_VERSION_MINOR} + 1")
set(FRAGSIM_PYTHON_DEPENDS
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}~), python3 (<< ${Python3_VERSION_MAJOR}.${next_minor}), python3-numpy"
    CACHE INTERNAL "")
set(python_version_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
install(CODE "
  set(python_dir \"${FRAGSIM_PYTHON_INSTALL_DIR}\")
  if(NOT python_dir AND CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    set(python_dir lib/python3/dist-packages)
  elseif(NOT python_dir)
    set(python_dir ${python_version_dir})
  endif()
  file(INSTALL \"$<TARGET_FILE:fragsim_python>\" DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${python_dir}\")
  # What install(TARGETS) does for a library: no build-tree RUNPATH, stripped when asked (CPack).
  set(installed \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/\${python_dir}/$<TARGET_FILE_NAME:fragsim_python>\")
  file(RPATH_REMOVE FILE \"\${installed}\")
  if(CMAKE_INSTALL_DO_STRIP)
    execute_process(COMMAND \"${CMAKE_STRIP}\" --strip-unneeded \"\${installed}\")
  endif()
")
