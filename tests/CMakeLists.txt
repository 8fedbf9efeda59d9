find_package(doctest CONFIG REQUIRED)
include(doctest)

# doctest's main(), compiled once for every test program.
add_library(cellsim_test_main OBJECT test_main.cpp)
target_link_libraries(cellsim_test_main PUBLIC doctest::doctest)

# Unit and validation tests of the engine; one ctest test per TEST_CASE.
add_executable(engine_tests
  test_kernels.cpp test_geometry.cpp test_effects.cpp test_effect_selection.cpp
  test_scene_input.cpp test_physics.cpp test_state.cpp test_drying.cpp test_drying_mechanisms.cpp
  test_worker_pool.cpp test_fluid_pair_pass.cpp test_water_potential.cpp test_effect_physics.cpp test_compression.cpp
  test_csv_table.cpp test_text_format.cpp test_tissue.cpp test_tissue_dried.cpp test_tissue_water.cpp
  test_tissue_neighbours.cpp test_tissue_features.cpp)
target_link_libraries(engine_tests PRIVATE cellsim_engine cellsim_test_main)
target_compile_definitions(engine_tests PRIVATE
  CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
  CELLSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CELLSIM_BINARY="$<TARGET_FILE:cellsim>")
add_dependencies(engine_tests cellsim)
doctest_discover_tests(engine_tests)

# The engine's threaded tests on their own (the worker pool, threads inside a step, branched holds on worker
# threads): what the ThreadSanitizer job of .ci/run builds, without the other test files and the app.
if(CELLSIM_TSAN)
  add_executable(thread_tests test_worker_pool.cpp test_state.cpp test_drying.cpp)
  target_link_libraries(thread_tests PRIVATE cellsim_engine cellsim_test_main)
  target_compile_definitions(thread_tests PRIVATE
    CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
    CELLSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    CELLSIM_BINARY="$<TARGET_FILE:cellsim>")
  doctest_discover_tests(thread_tests)
endif()

# Hard cases (ctest -L hard): stability of extreme scenes.
add_executable(hard_tests test_hard_cases.cpp)
target_link_libraries(hard_tests PRIVATE cellsim_engine cellsim_test_main)
target_compile_definitions(hard_tests PRIVATE
  CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
  CELLSIM_BINARY="$<TARGET_FILE:cellsim>")
add_dependencies(hard_tests cellsim)
doctest_discover_tests(hard_tests PROPERTIES LABELS hard COST 10)

# The engine's layers include only downwards, the renderer only the snapshot (docs/architecture.md).
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.sh ${PROJECT_SOURCE_DIR})

# cmake --install: the installed binary finds its scenes and reference data beside it.
add_test(NAME "install: an installed binary finds its scenes" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${CMAKE_BINARY_DIR})

# docs/validation.md is the page `cellsim validate` writes: a fresh run of its scenes must give every number on it
# (within 0.1 % or one unit of the last printed digit); regenerate it with `cellsim validate --out docs`.
add_test(NAME validation_page
  COMMAND cellsim validate --out ${CMAKE_CURRENT_BINARY_DIR}/validation_page
          --check ${PROJECT_SOURCE_DIR}/docs/validation.md)

# Long physics checks (ctest -L long): the compression curves that take seconds each.
add_executable(long_tests test_compression_long.cpp test_tissue_dried_long.cpp)
target_link_libraries(long_tests PRIVATE cellsim_engine cellsim_test_main)
target_compile_definitions(long_tests PRIVATE CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
doctest_discover_tests(long_tests PROPERTIES LABELS long)

add_subdirectory(output)
add_subdirectory(reliability)
add_subdirectory(accuracy)
add_subdirectory(bench)
if(CELLSIM_WITH_GL)
  add_subdirectory(render)
  # The picture commands end to end (needs the renderer in the binary).
  add_executable(cli_render_tests test_cli_render.cpp)
  target_link_libraries(cli_render_tests PRIVATE cellsim_render cellsim_test_main)
  target_compile_definitions(cli_render_tests PRIVATE CELLSIM_BINARY="$<TARGET_FILE:cellsim>"
    CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
  add_dependencies(cli_render_tests cellsim)
  doctest_discover_tests(cli_render_tests)
endif()
add_subdirectory(gui)
