# Test executables mirror the source tree: one per folder under tests/.
# pf_test_suite(NAME DIR LIBS...) globs DIR/*_test.cpp into one GoogleTest
# binary labelled "quick", DIR/*_slow_test.cpp into NAME_slow labelled "slow"
# (run with `ctest -L slow`, skip with `ctest -LE slow`), and DIR/*_long_test.cpp
# into NAME_long labelled "long": runs of many minutes that reproduce a table
# (the 3D stability table), which `scripts/setup.sh test` and CI leave out
# (`ctest -L long` runs them).
add_compile_options(${PIPEFLOW_OUTSIDE_ENGINE_OPTIONS})  # the asan preset: -O0 (top-level CMakeLists.txt)
function(pf_add_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${PF_TEST_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PIPEFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PIPEFLOW_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # A fresh build has no timings yet: slow tests first, so that the longest of them (minutes)
  # do not start last and run alone at the end of `ctest -j`.
  if(label STREQUAL "slow")
    set(cost 1000)
  else()
    set(cost 1)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} COST ${cost} DISCOVERY_TIMEOUT 60)
endfunction()

function(pf_test_suite name dir)
  set(PF_TEST_LIBS ${ARGN})
  file(GLOB all_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  file(GLOB slow_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_slow_test.cpp)
  file(GLOB long_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_long_test.cpp)
  set(quick_sources ${all_sources})
  if(slow_sources)
    list(REMOVE_ITEM quick_sources ${slow_sources})
    pf_add_gtest(${name}_slow slow ${slow_sources})
  endif()
  if(long_sources)
    list(REMOVE_ITEM quick_sources ${long_sources})
    pf_add_gtest(${name}_long long ${long_sources})
  endif()
  if(quick_sources)
    pf_add_gtest(${name} quick ${quick_sources})
  endif()
endfunction()

# Compiled like the 3D kernel, without floating-point contraction (engine/CMakeLists.txt):
# it compares the kernel with the operator evaluated here, bit for bit.
set_source_files_properties(engine/lbm/pipe_les_pass_test.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Unity builds (CMAKE_UNITY_BUILD: the asan preset) leave these out: file-local helpers with the
# names of another test file's or of a shared test header's.
# (A file that a unity build breaks goes here; it is then compiled on its own.)
set_source_files_properties(
  app/scene_roundtrip_test.cpp
  engine/dem/sphere_energy_test.cpp engine/dem/sphere_restitution_test.cpp
  engine/imb/sphere_coupling_test.cpp
  engine/lbm/pipe_float32_storage_test.cpp engine/lbm/streaming_scheme_test.cpp
  engine/lbm/stability_float32_long_test.cpp
  engine/sim/pipe_aa_streaming_test.cpp engine/sim/pipe_checkpoint_test.cpp
  engine/sim/pipe_decomposition_test.cpp engine/sim/pipe_spheres_test.cpp
  engine/sim/streaming_scheme_coupled_test.cpp engine/sim/settling_wan_turek_slow_test.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
pf_test_suite(test_engine_core engine/core pf_engine)
pf_test_suite(test_engine_lbm engine/lbm pf_engine)
pf_test_suite(test_engine_dem engine/dem pf_engine)
pf_test_suite(test_engine_imb engine/imb pf_engine)
pf_test_suite(test_engine_sim engine/sim pf_engine)
pf_test_suite(test_engine_diag engine/diag pf_engine)
if(PIPEFLOW_WITH_RENDER)
  pf_test_suite(test_render render pf_render)
  pf_test_suite(test_app app pf_app)
endif()

# The command-line tests run the built executable.
if(TARGET test_app)
  add_dependencies(test_app pipeflow)
endif()

# The whole study on coarse, short cases (issue 6), the dense-bed study (issue 16) and the 3D
# validation (issue 14): every report is written.
if(TARGET pipeflow)
  set(PF_STUDY_QUICK_DIR ${PROJECT_BINARY_DIR}/study-quick)
  add_test(NAME StudyQuickAll
    COMMAND bash -c "rm -rf '${PF_STUDY_QUICK_DIR}' && '$<TARGET_FILE:pipeflow>' study all --quick --quiet --out '${PF_STUDY_QUICK_DIR}' && '$<TARGET_FILE:pipeflow>' study dense-bed --quick --quiet --out '${PF_STUDY_QUICK_DIR}' && '$<TARGET_FILE:pipeflow>' study validation-3d --quick --quiet --out '${PF_STUDY_QUICK_DIR}' && for s in validation flow-sweep diameter-sweep saltation-table critical-velocity velocity-curves stable-velocity dense-bed validation-3d; do test -s '${PF_STUDY_QUICK_DIR}'/$s/report.md || { echo missing $s/report.md; exit 1; }; done && ! grep -l missing '${PF_STUDY_QUICK_DIR}'/*/report.md"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(StudyQuickAll PROPERTIES LABELS slow TIMEOUT 1200 COST 1000)
endif()

# No tracked file may point outside the repository (issue 12): the project stands on its own.
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  add_test(NAME RepositoryIsSelfContained COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_self_contained.sh)
  set_tests_properties(RepositoryIsSelfContained PROPERTIES LABELS quick)
endif()
