# The library's modules and their tests, in dependency order. A new module: add its folder under
# lib/, one cm_add_module line here, and its tests under test/cpp/<module>/.
cm_add_module(core DEPS Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json ZLIB::ZLIB Threads::Threads)
if(NOT SKBUILD)  # a wheel's install prefix is a temporary folder; the Python package sets its own
  set_property(SOURCE ${CMAKE_SOURCE_DIR}/lib/core/data_dir.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    CM_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/corticomap")
endif()
cm_add_module(io DEPS cm_core VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy VTK::IOGeometry
  VTK::IOPLY VTK::IOImage VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling ZLIB::ZLIB)
cm_add_module(coil DEPS cm_core cm_io nlohmann_json::nlohmann_json ZLIB::ZLIB)
cm_add_module(opencl DEPS cm_core OpenCL::OpenCL EXTRA_SOURCES ${CM_EMBEDDED_KERNELS})
target_compile_definitions(cm_opencl PUBLIC CL_HPP_TARGET_OPENCL_VERSION=120 CL_HPP_MINIMUM_OPENCL_VERSION=120
  CL_TARGET_OPENCL_VERSION=120)
cm_add_module(field KERNELS DEPS cm_coil cm_opencl OpenMP::OpenMP_CXX)
cm_add_module(calibration DEPS cm_core)
cm_add_module(robot DEPS cm_core nlohmann_json::nlohmann_json)
cm_add_module(meshquery DEPS cm_io embree CGAL::CGAL)
cm_add_module(headsurface DEPS cm_meshquery)
cm_add_module(planning DEPS cm_robot cm_headsurface)
cm_add_module(stats KERNELS DEPS cm_opencl cm_field OpenMP::OpenMP_CXX)
cm_add_module(mapping KERNELS DEPS cm_io cm_field cm_stats cm_planning OpenMP::OpenMP_CXX)
cm_add_module(navigator DEPS cm_mapping cm_io pugixml::pugixml nlohmann_json::nlohmann_json)
cm_add_module(registration DEPS cm_io cm_meshquery nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
cm_add_module(headmodel DEPS cm_io CGAL::CGAL Eigen3::Eigen VTK::IOImage VTK::ImagingGeneral VTK::ImagingCore
  VTK::FiltersCore VTK::FiltersGeneral VTK::CommonTransforms)
# Sanitizer builds: CGAL 5.5's Poisson_reconstruction_function.h:265 (Cell_hint::get) binds a
# reference to *m_cell while the cell hint is still null, "reference binding to null pointer" under
# UBSan; CGAL's header code (CGAL/cgal issue 8260, fixed upstream after 5.5), instantiated only in
# this file. GCC has no ignore-list file, and no_sanitize on our function does not reach CGAL's
# inlined templates, so only the null check is off, only for this file (docs/reliability.md).
if(CM_SANITIZE OR CM_FUZZ)
  set_property(SOURCE ${CMAKE_SOURCE_DIR}/lib/headmodel/reconstruct_poisson.cpp APPEND PROPERTY COMPILE_OPTIONS
    -fno-sanitize=null)
endif()

cm_add_module_test(core)
cm_add_module_test(io)
cm_add_module_test(coil)
cm_add_module_test(opencl)
cm_add_module_test(field KERNELS DEPS Boost::headers)
cm_add_module_test(calibration)
cm_add_module_test(robot)
cm_add_module_test(headsurface)
cm_add_module_test(planning)
cm_add_module_test(stats)
cm_add_module_test(mapping)
cm_add_module_test(navigator)
cm_add_module_test(registration)
cm_add_module_test(headmodel DEPS cm_registration)
