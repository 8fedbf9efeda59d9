# Tests of the app: the engine thread (no GL: also built with CELLSIM_WITH_GL=OFF and under ThreadSanitizer)
# and the window (a GLFW + ImGui frame under Xvfb, checked by its screenshot).
find_package(doctest CONFIG REQUIRED)
include(doctest)

# engine_thread_stress: triple buffer, command queue, EngineThread behaviour and the random-change stress run.
add_executable(engine_thread_stress test_engine_thread.cpp test_engine_thread_stress.cpp)
target_link_libraries(engine_thread_stress PRIVATE cellsim_engine_thread cellsim_engine cellsim_test_main)
target_compile_definitions(engine_thread_stress PRIVATE CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")

# Under CELLSIM_TSAN (top-level option) every target is instrumented; a race fails the test at once.
if(CELLSIM_TSAN)
  doctest_discover_tests(engine_thread_stress PROPERTIES ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1")
else()
  doctest_discover_tests(engine_thread_stress)
endif()

if(TARGET cellsim_gui)
  # gui_tests: starts `cellsim gui --frames 60 --screenshot` on an Xvfb server of its own (x_session.cpp: a
  # display Xvfb picks, so tests run in parallel never share one) and decodes the PNG (stb_image).
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  add_executable(gui_tests test_gui_screenshot.cpp test_gui_helpers.cpp test_glyphs.cpp x_session.cpp)
  target_link_libraries(gui_tests PRIVATE cellsim_gui cellsim_test_main PkgConfig::STB)
  target_compile_definitions(gui_tests PRIVATE
    CELLSIM_BINARY="$<TARGET_FILE:cellsim>"
    CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
    CELLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CELLSIM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(gui_tests cellsim)
  doctest_discover_tests(gui_tests)
endif()

if(TARGET cellsim_gui)
  # Real input (xdotool's XTest events on an Xvfb server of the test's own; app/gui/ui_probe.hpp reads back
  # the engine's values): gui_input_tests drags every slider and presses every key (about a minute);
  # gui_preset_tests clicks every water preset on every scene with water transport (long: label hard).
  foreach(suite gui_input_tests gui_preset_tests)
    if(suite STREQUAL gui_input_tests)
      set(suite_source test_gui_input.cpp)
    else()
      set(suite_source test_gui_presets.cpp)
    endif()
    add_executable(${suite} x_session.cpp ${suite_source})
    target_link_libraries(${suite} PRIVATE cellsim_gui cellsim_test_main)
    target_compile_definitions(${suite} PRIVATE
      CELLSIM_BINARY="$<TARGET_FILE:cellsim>"
      CELLSIM_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes"
      CELLSIM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
    add_dependencies(${suite} cellsim)
  endforeach()
  # COST: ctest -j starts the longest tests first (a clean build has no timing record), so the walk's three
  # parts do not end the run alone.
  doctest_discover_tests(gui_input_tests PROPERTIES LABELS gui_input COST 30)
  doctest_discover_tests(gui_preset_tests PROPERTIES LABELS hard COST 100)
endif()
