# libFuzzer targets (clang only): configure a separate build with
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCELLSIM_FUZZ=ON -DCELLSIM_WITH_GL=OFF
# The whole tree is then instrumented (top-level CMakeLists), see docs/fuzzing.md.
foreach(target fuzz_scene fuzz_state)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE cellsim_engine)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(make_state_seed make_state_seed.cpp)
target_link_libraries(make_state_seed PRIVATE cellsim_engine)
target_include_directories(make_state_seed PRIVATE ${PROJECT_SOURCE_DIR})
