# The pipeflow command: scene loading and validation, run / resume / check / sweep / study / bench /
# compare. Pictures go through app/drawing.hpp: drawing_vtk.cpp with the renderer, drawing_null.cpp
# in a headless build (PIPEFLOW_WITH_RENDER=OFF), which still runs, sweeps and studies.
add_compile_options(${PIPEFLOW_OUTSIDE_ENGINE_OPTIONS})  # the asan preset: -O0 (top-level CMakeLists.txt)
file(GLOB PF_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PF_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(PIPEFLOW_WITH_RENDER)
  list(REMOVE_ITEM PF_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/drawing_null.cpp)
  set(PF_APP_DRAWING pf_render)
else()
  list(REMOVE_ITEM PF_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/drawing_vtk.cpp)
  set(PF_APP_DRAWING pf_render_types)
endif()
# Unity builds (CMAKE_UNITY_BUILD: the asan and fuzz presets, the headless build) leave these
# out: file-local names that another source of pf_app has too (study_command.cpp, bench_command.cpp).
set_source_files_properties(validation_3d_study.cpp drawing_vtk.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
find_package(MPI REQUIRED COMPONENTS CXX)
add_library(pf_app STATIC ${PF_APP_SOURCES})
target_link_libraries(pf_app PUBLIC pf_engine ${PF_APP_DRAWING} yaml-cpp CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE MPI::MPI_CXX)
add_executable(pipeflow main.cpp)
target_link_libraries(pipeflow PRIVATE pf_app)
