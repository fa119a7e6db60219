# The command-line tool: one file per verb in cli/, registered in cli/verbs.cpp.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(corticomap ${CLI_SOURCES})
target_link_libraries(corticomap PRIVATE cm_io cm_field cm_calibration Boost::program_options)
target_link_libraries(corticomap PRIVATE cm_planning)
target_link_libraries(corticomap PRIVATE cm_stats cm_mapping)
target_link_libraries(corticomap PRIVATE cm_registration cm_headmodel cm_bench)
cm_target_warnings(corticomap)
# The interpreter of Python-side work (bench baselines, Python verbs: python_verbs.h) unless CORTICOMAP_PYTHON is set.
target_compile_definitions(corticomap PRIVATE CORTICOMAP_PYTHON_EXECUTABLE="${Python_EXECUTABLE}")

# The desktop viewer of maps (docs/viewer.md).
if(CM_BUILD_VIEWER)
  file(GLOB VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
  add_executable(corticomap-view ${VIEWER_SOURCES})
  set(CM_VIEWER_VTK VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::RenderingFreeType
    VTK::InteractionStyle VTK::InteractionWidgets VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContextOpenGL2
    VTK::IOImage)
  target_link_libraries(corticomap-view PRIVATE cm_io cm_mapping cm_coil Boost::program_options ${CM_VIEWER_VTK})
  cm_target_warnings(corticomap-view)
  vtk_module_autoinit(TARGETS corticomap-view MODULES ${CM_VIEWER_VTK})
endif()
