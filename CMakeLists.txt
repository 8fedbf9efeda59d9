cmake_minimum_required(VERSION 3.20)
project(cellsim VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# No fused multiply-add contraction: results must not depend on the compiler's choice (docs/determinism.md).
add_compile_options(-Wall -Wextra -ffp-contract=off)

option(CELLSIM_NATIVE "Optimise for the building machine's CPU (-march=native): about 25 % faster here" ON)
if(CELLSIM_NATIVE)
  add_compile_options(-march=native)
elseif(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # Without AVX, GCC and Clang note that passing a 32-byte vector (engine/simd4.hpp) differs from the AVX
  # calling convention; those functions are inline and never cross a library boundary.
  add_compile_options(-Wno-psabi)
endif()
option(CELLSIM_FUZZ "Build the libFuzzer targets (clang): instruments everything with ASan/UBSan" OFF)
if(CELLSIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()
option(CELLSIM_WITH_GL "Build the renderer (OSMesa headless and GLFW window) and the ImGui app" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(engine)
if(CELLSIM_WITH_GL)
  add_subdirectory(render)
endif()
add_subdirectory(app)

if(CELLSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
