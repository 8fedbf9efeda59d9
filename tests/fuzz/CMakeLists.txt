# libFuzzer targets (clang only): configure a separate build with
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCELLSIM_FUZZ=ON -DCELLSIM_WITH_GL=OFF
# The whole tree is then instrumented (top-level CMakeLists), see docs/fuzzing.md.
foreach(target fuzz_scene fuzz_state)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE cellsim_engine)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The command line: the app's sources without main() (app/CMakeLists.txt), with the same definitions.
add_executable(fuzz_cli fuzz_cli.cpp ${CELLSIM_CLI_SOURCES})
set_target_properties(fuzz_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)  # as the app (app/CMakeLists.txt)
target_link_libraries(fuzz_cli PRIVATE cellsim_engine CLI11::CLI11)
target_include_directories(fuzz_cli PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/app)  # build_commit.hpp
add_dependencies(fuzz_cli cellsim_build_commit)
target_compile_definitions(fuzz_cli PRIVATE CELLSIM_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_options(fuzz_cli PRIVATE -fsanitize=fuzzer)
add_executable(make_state_seed make_state_seed.cpp)
target_link_libraries(make_state_seed PRIVATE cellsim_engine)
target_include_directories(make_state_seed PRIVATE ${PROJECT_SOURCE_DIR})
