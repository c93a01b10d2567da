# pf_engine: the physics (units, LBM, DEM, IMB coupling, time loop, diagnostics).
# No VTK and no file formats here; Eigen and OpenMP only.
file(GLOB_RECURSE PF_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pf_engine STATIC ${PF_ENGINE_SOURCES})
target_include_directories(pf_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_engine PUBLIC pipeflow_options Eigen3::Eigen OpenMP::OpenMP_CXX)
# The 3D kernel takes its seam columns (next to a rank's cut) through other
# code than the rest of a row, which the compiler may contract (fused
# multiply-add) differently; without contraction both round alike, so that a
# run is bit-identical on any number of ranks (docs/method.md section 9).
set_source_files_properties(lbm/pipe_fluid_solver.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
