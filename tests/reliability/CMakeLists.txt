# What a user's input can do to the process: the real binary run with mutated scenes and bad command lines.
add_executable(scene_mutation_fuzz scene_mutation_fuzz.cpp)
target_link_libraries(scene_mutation_fuzz PRIVATE cellsim_engine)
target_compile_definitions(scene_mutation_fuzz PRIVATE
  CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes" CELLSIM_BINARY="$<TARGET_FILE:cellsim>")
add_dependencies(scene_mutation_fuzz cellsim)
add_test(NAME "scene mutation fuzz: no signal, no hang, exit 2 writes nothing, exit 0 writes no NaN"
         COMMAND scene_mutation_fuzz 12)
set_tests_properties("scene mutation fuzz: no signal, no hang, exit 2 writes nothing, exit 0 writes no NaN"
                     PROPERTIES COST 40)  # one of the longest: started among the first (tests/gui/CMakeLists.txt)

add_executable(cli_reliability_tests test_cli_reliability.cpp)
target_link_libraries(cli_reliability_tests PRIVATE cellsim_engine cellsim_test_main)
target_compile_definitions(cli_reliability_tests PRIVATE
  CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes" CELLSIM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  CELLSIM_BINARY="$<TARGET_FILE:cellsim>")
add_dependencies(cli_reliability_tests cellsim)
doctest_discover_tests(cli_reliability_tests)

# kill -9 at a random moment of run, render and sweep (about two sweeps' time: label long).
add_test(NAME "kill -9 at a random moment: outputs whole or marked PARTIAL, a rerun finishes"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill9_check.sh $<TARGET_FILE:cellsim> ${PROJECT_SOURCE_DIR}/tests/data/sweep_reduced.toml)
set_tests_properties("kill -9 at a random moment: outputs whole or marked PARTIAL, a rerun finishes" PROPERTIES LABELS long)
