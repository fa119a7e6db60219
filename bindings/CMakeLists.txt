# The Python extension corticomap._corticomap, built next to the pure-Python package in
# bindings/python/corticomap so that `import corticomap` works from the project's .venv
# (`pip install .` builds it into the wheel instead: cmake/Install.cmake).
file(GLOB BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(_corticomap ${BINDING_SOURCES})
target_link_libraries(_corticomap PRIVATE cm_io cm_field cm_calibration)
target_link_libraries(_corticomap PRIVATE cm_planning)
target_link_libraries(_corticomap PRIVATE cm_stats cm_mapping)
target_link_libraries(_corticomap PRIVATE cm_registration cm_headmodel cm_bench)
target_link_libraries(_corticomap PRIVATE cm_navigator)
cm_target_warnings(_corticomap)
if(NOT SKBUILD)
  set_target_properties(_corticomap PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python/corticomap)
endif()
