# Box2D cross-check tests (included from tests/CMakeLists.txt).
