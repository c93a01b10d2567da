# pf_render: off-screen VTK/OSMesa drawing, PNG, MP4 (FFmpeg), VTK XML data, image compare.
# pf_use_render(target) is the one way an executable links the renderer; linking pf_render alone
# (as tests/CMakeLists.txt does for test_render) is enough too, since pf_render's usage
# requirements carry the GLX shim object, -rdynamic and the link order (platform.md).
# The renderer's data types (FrameData, RenderOptions, VideoOptions, ChartSpec, Image) are plain
# headers: the app fills them in every build, with the renderer or without it.
add_compile_options(${PIPEFLOW_OUTSIDE_ENGINE_OPTIONS})  # the asan preset: -O0 (top-level CMakeLists.txt)
add_library(pf_render_types INTERFACE)
target_include_directories(pf_render_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
if(NOT PIPEFLOW_WITH_RENDER)
  return()  # a headless build: no VTK, OSMesa or FFmpeg (app/drawing_null.cpp)
endif()

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersSources
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation IOImage IOXML
  ChartsCore RenderingContext2D RenderingContextOpenGL2)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PF_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PF_LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)

# The glX* stand-ins (platform.md step 4). They must be defined in the executable itself, so they
# are an OBJECT library whose object goes into every executable that links pf_render.
add_library(pf_render_glx_shim OBJECT glx_shim.cpp)
target_link_libraries(pf_render_glx_shim PRIVATE PkgConfig::PF_OSMESA)
set_target_properties(pf_render_glx_shim PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB PF_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PF_RENDER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/glx_shim.cpp)
# Unity builds (CMAKE_UNITY_BUILD, the asan preset) leave this one out: it registers the same VTK
# factories (VTK_MODULE_INIT, file-local objects) as frame_renderer.cpp.
set_source_files_properties(line_chart.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_library(pf_render STATIC ${PF_RENDER_SOURCES})
target_include_directories(pf_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(pf_render PRIVATE -Wall -Wextra -Wpedantic
  $<$<BOOL:${PIPEFLOW_WERROR}>:-Werror>)
# VTK factories are registered with VTK_MODULE_INIT in frame_renderer.cpp (always linked), so no
# vtk_module_autoinit is needed. libOSMesa comes ahead of the VTK libraries so that gl* symbols
# bind to it and not to libGL (platform.md step 4).
target_link_libraries(pf_render
  PUBLIC pf_render_types PkgConfig::PF_OSMESA
  PRIVATE PkgConfig::PF_LIBAV ${VTK_LIBRARIES})
# Usage requirements of every consumer: the shim object and an exported dynamic symbol table.
target_sources(pf_render INTERFACE $<TARGET_OBJECTS:pf_render_glx_shim>)
target_link_options(pf_render INTERFACE -rdynamic)

function(pf_use_render target)
  target_link_libraries(${target} PRIVATE pf_render)
endfunction()

# Helper for the SIGINT test: renders frames into an MP4 until interrupted.
add_executable(pf_render_sigint_helper ${CMAKE_CURRENT_SOURCE_DIR}/../tests/render/sigint_helper.cpp)
pf_use_render(pf_render_sigint_helper)

# Wire targets made later in other folders (test_render, render_bench) once they all exist.
function(_pf_render_wire_later)
  if(TARGET test_render)
    add_dependencies(test_render pf_render_sigint_helper)
    target_compile_definitions(test_render PRIVATE
      PF_RENDER_SIGINT_HELPER="$<TARGET_FILE:pf_render_sigint_helper>")
  endif()
  if(TARGET render_bench)
    pf_use_render(render_bench)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL _pf_render_wire_later)
