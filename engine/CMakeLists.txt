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
# The same for the 2D kernel, whose plain, LES and covered-cell instantiations of one cell's
# arithmetic must round alike (a covered cell collides as its neighbours do; C_s = 0 through
# the LES path is the plain operator bit for bit): contraction left to the compiler had them
# differ once the rows with covered cells became one span (issue 16).
set_source_files_properties(lbm/fluid_solver.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Unity builds (CMAKE_UNITY_BUILD: the asan and fuzz presets, the headless build) leave out the
# sources whose file-local names clash with another source of the same target; CMake also leaves
# out the two above, which have their own compile options.
set_source_files_properties(sim/pipe_checkpoint.cpp dem/sphere_validation.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
