# Tests of the desktop app (included from tests/CMakeLists.txt).
