# libFuzzer targets (PIPEFLOW_BUILD_FUZZ, clang only; scripts/hardening.sh and docs/hardening.md):
# the three input surfaces of pipeflow — scene files, the --set/--vary overrides, checkpoints.
# Configure with PIPEFLOW_SANITIZE=fuzzer-no-link;address;undefined so that pf_engine and the
# scene-loading sources carry coverage and sanitizer instrumentation; each fuzzer links
# libFuzzer's main with -fsanitize=fuzzer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PIPEFLOW_BUILD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

# Only the scene-loading part of pf_app: pf_app itself needs MPI (and, usually, the renderer).
add_library(pf_fuzz_scene_loading STATIC
  ${PROJECT_SOURCE_DIR}/app/output_cadence.cpp
  ${PROJECT_SOURCE_DIR}/app/scene_loader.cpp
  ${PROJECT_SOURCE_DIR}/app/yaml_reader.cpp
  ${PROJECT_SOURCE_DIR}/app/scene_error.cpp
  ${PROJECT_SOURCE_DIR}/app/sweep_plan.cpp
  ${PROJECT_SOURCE_DIR}/app/system_memory.cpp)
target_link_libraries(pf_fuzz_scene_loading PUBLIC pf_engine yaml-cpp fmt::fmt)

function(pf_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE pf_fuzz_scene_loading)
  target_compile_definitions(${name} PRIVATE PIPEFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

pf_add_fuzzer(scene_loader_fuzzer)
pf_add_fuzzer(override_fuzzer)
pf_add_fuzzer(checkpoint_fuzzer)

# Real checkpoints for the checkpoint fuzzer's seed corpus, written at fuzz time.
add_executable(checkpoint_seed_writer checkpoint_seed_writer.cpp)
target_link_libraries(checkpoint_seed_writer PRIVATE pf_fuzz_scene_loading)
