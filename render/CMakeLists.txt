# cellsim_render: draws an engine Snapshot (never engine internals) with GLSL 330 core shaders.
# GL entry points come through a get-proc-address callback, so the library links no libGL;
# it links libOSMesa only for the headless context (HeadlessRenderer). Shaders and fonts are
# embedded at build time, so no executable needs a data path.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)   # libstb: stb_truetype, stb_image_write
# FFmpeg's libraries (Debian 12: libavcodec59 with libx264): H.264 MP4 video (video_writer.cpp).
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)  # the frames' PNG encoder (png_writer.cpp)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_package(Threads REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedResources.cmake)

add_library(cellsim_render STATIC
  cell_pick.cpp
  colour_bar.cpp
  colour_map.cpp
  colour_scale.cpp
  draw_list.cpp
  field.cpp
  font_atlas.cpp
  frame_builder.cpp
  frame_layout.cpp
  gl_functions.cpp
  gl_primitive_renderer.cpp
  gl_shader.cpp
  header_text.cpp
  headless_renderer.cpp
  image_compose.cpp
  nice_numbers.cpp
  offscreen_target.cpp
  osmesa_context.cpp
  particle_spacing.cpp
  loading_tools.cpp
  png_writer.cpp
  png_writer_queue.cpp
  renderer.cpp
  scale_bar.cpp
  scene_builder.cpp
  side_by_side.cpp
  video_writer.cpp
  view_transform.cpp
  wall_band.cpp)
# Headers are included as "render/xxx.hpp", next to "engine/snapshot.hpp".
target_include_directories(cellsim_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cellsim_render
  PUBLIC cellsim_snapshot Threads::Threads
  PRIVATE PkgConfig::OSMESA PkgConfig::STB PkgConfig::LIBPNG PkgConfig::FFMPEG)

# Shaders are globbed (a new one is picked up on the next build); fonts from fonts-dejavu-core.
file(GLOB CELLSIM_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../shaders/*.glsl)
set(CELLSIM_FONT_DIR /usr/share/fonts/truetype/dejavu CACHE PATH "Directory holding DejaVuSans.ttf and DejaVuSans-Bold.ttf")
foreach(font DejaVuSans.ttf DejaVuSans-Bold.ttf)
  if(NOT EXISTS ${CELLSIM_FONT_DIR}/${font})
    message(FATAL_ERROR "${CELLSIM_FONT_DIR}/${font} not found: apt-get install fonts-dejavu-core")
  endif()
endforeach()
cellsim_embed_resources(cellsim_render embedded_resources.hpp
  ${CELLSIM_SHADER_FILES}
  ${CELLSIM_FONT_DIR}/DejaVuSans.ttf
  ${CELLSIM_FONT_DIR}/DejaVuSans-Bold.ttf)

# Benchmark (not a test): frame and PNG-encode times.
add_executable(render_bench bench/render_bench.cpp)
target_link_libraries(render_bench PRIVATE cellsim_render)

# Example frames to look at (render_samples [dir]); not a test.
add_executable(render_samples bench/render_samples.cpp)
target_link_libraries(render_samples PRIVATE cellsim_render)
