# The physics engine: plain C++ with Eigen. Never includes GL, GLFW or ImGui.

# Header-only view of the engine that the renderer needs: the Snapshot struct.
add_library(cellsim_snapshot INTERFACE)
target_include_directories(cellsim_snapshot INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)

file(GLOB_RECURSE CELLSIM_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(cellsim_engine STATIC ${CELLSIM_ENGINE_SOURCES})
target_include_directories(cellsim_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(cellsim_engine PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus Threads::Threads cellsim_snapshot)
