# pipeflow: LBM-DEM simulator and in-situ film-maker for coarse particles in a pipe.
cmake_minimum_required(VERSION 3.20)
project(pipeflow VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PIPEFLOW_NATIVE "Compile with -march=native (fastest on the build machine, not portable)" ON)
option(PIPEFLOW_WERROR "Treat warnings as errors" OFF)
option(PIPEFLOW_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PIPEFLOW_BUILD_BENCH "Build the Google Benchmark executables" ON)
option(PIPEFLOW_WITH_RENDER "Build the VTK/OSMesa renderer and FFmpeg video writer" ON)
option(PIPEFLOW_BUILD_APP "Build the pipeflow command (off in the fuzz build, which needs no MPI)" ON)

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)

# Flags shared by every pipeflow target. -fno-math-errno lets the LES square
# root vectorize (docs/method.md section 3: without it the kernel ran 3x slower).
add_library(pipeflow_options INTERFACE)
target_compile_options(pipeflow_options INTERFACE
  -Wall -Wextra -Wpedantic -fno-math-errno
  $<$<BOOL:${PIPEFLOW_WERROR}>:-Werror>
  $<$<BOOL:${PIPEFLOW_NATIVE}>:-march=native>)

# Sanitizers for every target (pf_render too, which does not use pipeflow_options), e.g.
# "address;undefined" (the asan preset) or "fuzzer-no-link;address;undefined" (the fuzz build,
# which also sets PIPEFLOW_BUILD_FUZZ). See docs/hardening.md.
set(PIPEFLOW_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address;undefined")
# Compile options for every target outside engine/ (app, renderer, tests), after the build
# type's: the asan preset gives them -O0, so that only the physics, where the tests spend their
# time, pays for -O1's compile time under the sanitizers (docs/hardening.md).
set(PIPEFLOW_OUTSIDE_ENGINE_OPTIONS "" CACHE STRING "Compile options for the targets outside engine/, e.g. -O0")
option(PIPEFLOW_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(PIPEFLOW_SANITIZE)
  list(JOIN PIPEFLOW_SANITIZE "," pf_sanitizers)
  add_compile_options(-fsanitize=${pf_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${pf_sanitizers})
endif()
if(PIPEFLOW_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

enable_testing()

add_subdirectory(engine)
add_subdirectory(render)  # without PIPEFLOW_WITH_RENDER only its header-only data types
if(PIPEFLOW_BUILD_APP)
  add_subdirectory(app)  # with the renderer or, headless, with pictures off
endif()
if(PIPEFLOW_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(PIPEFLOW_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
