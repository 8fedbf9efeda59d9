# The thin command-line front end. With CELLSIM_WITH_GL=OFF it still offers the headless physics commands.
set(CELLSIM_APP_SOURCES main.cpp cmd_run.cpp cmd_list.cpp scene_paths.cpp progress.cpp)
add_executable(cellsim ${CELLSIM_APP_SOURCES})
target_link_libraries(cellsim PRIVATE cellsim_engine CLI11::CLI11)
target_compile_definitions(cellsim PRIVATE CELLSIM_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
