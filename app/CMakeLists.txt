# The thin command-line front end. With CELLSIM_WITH_GL=OFF it still offers the headless physics commands.
set(CELLSIM_APP_SOURCES main.cpp command_line.cpp command_status.cpp option_checks.cpp output_folder.cpp
  child_process.cpp state_overrides.cpp cmd_run.cpp cmd_list.cpp cmd_sweep.cpp cmd_bench.cpp cmd_bench_accuracy.cpp cmd_bench_rim.cpp
  cmd_compress.cpp cmd_validate.cpp machine_info.cpp scene_paths.cpp progress.cpp)
if(CELLSIM_WITH_GL)
  list(APPEND CELLSIM_APP_SOURCES cmd_render.cpp frame_export.cpp frame_manifest.cpp fresh_end_figure.cpp main_job.cpp)
endif()
add_executable(cellsim ${CELLSIM_APP_SOURCES})
# Compiled six files at a time: each command file instantiates much of CLI11, which then costs once per batch
# instead of once per file (a third of the app's compile time).
set_target_properties(cellsim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
# The same command line without main(), for the command-line fuzzer (tests/fuzz/fuzz_cli.cpp).
set(CELLSIM_CLI_SOURCES ${CELLSIM_APP_SOURCES})
list(REMOVE_ITEM CELLSIM_CLI_SOURCES main.cpp)
list(TRANSFORM CELLSIM_CLI_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(CELLSIM_CLI_SOURCES ${CELLSIM_CLI_SOURCES} PARENT_SCOPE)
target_link_libraries(cellsim PRIVATE cellsim_engine CLI11::CLI11)
target_compile_definitions(cellsim PRIVATE CELLSIM_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
# The commit the binary is built from, for benchmark records (machine_info.cpp): checked at every build.
add_custom_target(cellsim_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/build_commit.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_commit.hpp
  COMMENT "Recording the source commit")
add_dependencies(cellsim cellsim_build_commit)
target_include_directories(cellsim PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
if(CELLSIM_WITH_GL)
  target_link_libraries(cellsim PRIVATE cellsim_render)
  target_compile_definitions(cellsim PRIVATE CELLSIM_HAVE_RENDER)
endif()
add_subdirectory(engine_thread)
if(CELLSIM_WITH_GL)
  add_subdirectory(gui)
  target_link_libraries(cellsim PRIVATE cellsim_gui)
  target_compile_definitions(cellsim PRIVATE CELLSIM_HAVE_GUI)
endif()
