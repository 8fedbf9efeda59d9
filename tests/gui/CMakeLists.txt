# Tests of the app: the engine thread (no GL: also built with CELLSIM_WITH_GL=OFF and under ThreadSanitizer)
# and the window (a GLFW + ImGui frame under Xvfb, checked by its screenshot).
find_package(doctest CONFIG REQUIRED)
include(doctest)

# engine_thread_stress: triple buffer, command queue, EngineThread behaviour and the random-change stress run.
add_executable(engine_thread_stress test_main.cpp test_engine_thread.cpp test_engine_thread_stress.cpp)
target_link_libraries(engine_thread_stress PRIVATE cellsim_engine_thread cellsim_engine doctest::doctest)
target_compile_definitions(engine_thread_stress PRIVATE CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")

# Under CELLSIM_TSAN (top-level option) every target is instrumented; a race fails the test at once.
if(CELLSIM_TSAN)
  doctest_discover_tests(engine_thread_stress PROPERTIES ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1")
else()
  doctest_discover_tests(engine_thread_stress)
endif()

if(TARGET cellsim_gui)
  # gui_tests: starts `cellsim gui --frames 60 --screenshot` under xvfb-run and decodes the PNG (stb_image).
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  add_executable(gui_tests test_main.cpp test_gui_screenshot.cpp test_gui_helpers.cpp)
  target_link_libraries(gui_tests PRIVATE cellsim_gui doctest::doctest PkgConfig::STB)
  target_compile_definitions(gui_tests PRIVATE
    CELLSIM_BINARY="$<TARGET_FILE:cellsim>"
    CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
    CELLSIM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(gui_tests cellsim)
  doctest_discover_tests(gui_tests)
endif()
