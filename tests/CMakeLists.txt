find_package(doctest CONFIG REQUIRED)
include(doctest)

# Unit and validation tests of the engine; one ctest test per TEST_CASE.
add_executable(engine_tests
  test_main.cpp test_kernels.cpp test_geometry.cpp test_effects.cpp test_effect_selection.cpp
  test_scene_input.cpp test_physics.cpp)
target_link_libraries(engine_tests PRIVATE cellsim_engine doctest::doctest)
target_compile_definitions(engine_tests PRIVATE
  CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
  CELLSIM_BINARY="$<TARGET_FILE:cellsim>")
add_dependencies(engine_tests cellsim)
doctest_discover_tests(engine_tests)

if(CELLSIM_WITH_GL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/output/CMakeLists.txt)
  add_subdirectory(output)
endif()
