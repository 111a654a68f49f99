# Tests of render/ and the simulation thread (included from tests/CMakeLists.txt).
