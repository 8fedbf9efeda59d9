# cellsim_gui: the classroom window (`cellsim gui`). GLFW + Dear ImGui 1.86 from Debian; the cell is drawn
# by cellsim_render, whose GL functions, like ours, come through glfwGetProcAddress. ImGui's opengl3 backend
# (compiled into libimgui.a) loads GL itself with its own loader, which works in a GLFW window.
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 CONFIG REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_get_variable(IMGUI_INCLUDEDIR imgui includedir)

add_library(cellsim_gui STATIC
  accuracy_picker.cpp
  cell_hover.cpp
  controls_panel.cpp
  gui_actions.cpp
  gui_app.cpp
  gui_command.cpp
  gui_style.cpp
  menu_bar.cpp
  param_slider.cpp
  plot_widget.cpp
  plots_panel.cpp
  press_tool.cpp
  reference_curves.cpp
  scene_catalog.cpp
  shortcuts.cpp
  ui_probe.cpp
  status_strip.cpp
  view_target.cpp
  window_capture.cpp)
# Headers are included as "app/gui/xxx.hpp"; the ImGui backends' headers sit in imgui/backends.
target_include_directories(cellsim_gui PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(cellsim_gui
  PUBLIC cellsim_engine_thread cellsim_render CLI11::CLI11 PkgConfig::IMGUI glfw)
# scene_paths.cpp (sceneDirectory, resolveScene, listSceneFiles) is compiled into the cellsim executable,
# which links this library; tests that link it use the helpers that do not need those.
