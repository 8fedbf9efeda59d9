# Accuracy study: the shepard_density effect on hand-made configurations, the accuracy presets, the study's
# comparison logic on made-up results, and
# `cellsim bench accuracy --quick` end to end (about 10 s; it runs in CI).
find_package(doctest CONFIG REQUIRED)
include(doctest)
add_executable(accuracy_tests ../test_accuracy.cpp ../test_accuracy_study.cpp)
target_link_libraries(accuracy_tests PRIVATE cellsim_engine cellsim_test_main)
target_compile_definitions(accuracy_tests PRIVATE
  CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
  CELLSIM_BINARY="$<TARGET_FILE:cellsim>"
  CELLSIM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(accuracy_tests cellsim)
doctest_discover_tests(accuracy_tests)
