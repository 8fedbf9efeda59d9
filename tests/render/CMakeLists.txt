# Renderer tests: headless (OSMesa) renders of hand-made Snapshots, checked pixel by pixel,
# plus the CPU helpers and the PNG writer. No display needed.
find_package(doctest CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)   # stb_image to decode the PNGs written
include(doctest)

add_executable(render_tests
  test_gl_functions.cpp
  test_png_writer.cpp
  test_render_helpers.cpp
  test_render_pixels.cpp
  test_side_by_side.cpp
  test_video_writer.cpp)
target_link_libraries(render_tests PRIVATE cellsim_render cellsim_test_main PkgConfig::STB)
doctest_discover_tests(render_tests)
