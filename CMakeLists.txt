cmake_minimum_required(VERSION 3.18)
project(corticomap VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # for clang-tidy (make lint)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(GNUInstallDirs)

# What to build. `pip install .` (pyproject.toml) builds the extension and the CLI only.
option(CM_BUILD_TESTS "GoogleTest programs (test/cpp)" ON)
option(CM_BUILD_VIEWER "corticomap-view, the VTK desktop viewer" ON)
option(CM_BUILD_PYTHON "the Python extension corticomap._corticomap" ON)
option(CM_WERROR "treat compiler warnings as errors (make passes ON when CI=true)" OFF)
include(cmake/Warnings.cmake)

# ---- Reliability builds (docs/reliability.md), each in its own build folder -------------------
# CM_SANITIZE=ON: everything with AddressSanitizer + UndefinedBehaviorSanitizer (UBSan errors abort);
#   `make test-sanitize` builds the CLI and the C++ tests so (target cpp-tests) in build-asan.
# CM_FUZZ=ON (clang only): only the libFuzzer harnesses of test/fuzz and the modules they link,
#   the modules compiled with -fsanitize=fuzzer-no-link,address,undefined; `make fuzz` in build-fuzz.
option(CM_SANITIZE "Build with ASan + UBSan" OFF)
option(CM_FUZZ "Build only the libFuzzer harnesses (clang)" OFF)
if(CM_SANITIZE OR CM_FUZZ)
  set(CM_SANITIZERS address,undefined)
  if(CM_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "CM_FUZZ=ON needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
    endif()
    set(CM_SANITIZERS fuzzer-no-link,${CM_SANITIZERS})
  endif()
  add_compile_options(-fsanitize=${CM_SANITIZERS} -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- Dependencies: all from Debian packages -------------------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCL REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)  # core/progress.cpp: the progress ticker thread
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(pugixml 1.11 REQUIRED)  # lib/navigator: Localite XML
# The VTK components of the library (the installed package config asks for the same list).
set(CM_VTK_COMPONENTS CommonCore CommonDataModel CommonTransforms IOXML IOLegacy IOGeometry IOPLY IOImage
  FiltersCore FiltersGeneral FiltersModeling ImagingCore ImagingGeneral)
set(CM_VIEWER_VTK_COMPONENTS RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
  InteractionStyle InteractionWidgets ChartsCore ViewsContext2D RenderingContextOpenGL2 FiltersSources)
if(CM_BUILD_VIEWER)
  find_package(VTK 9 REQUIRED COMPONENTS ${CM_VTK_COMPONENTS} ${CM_VIEWER_VTK_COMPONENTS})
else()
  find_package(VTK 9 REQUIRED COMPONENTS ${CM_VTK_COMPONENTS})
endif()
find_package(embree 3 REQUIRED)
find_package(CGAL 5 REQUIRED)
if(CM_BUILD_PYTHON AND NOT CM_FUZZ)
  find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
  # pybind11 from PyPI (requirements.txt, installed into the interpreter's environment): >= 2.12 for numpy 2.
  # The interpreter's pybind11 wins over a cached one: a build folder configured before the move to PyPI
  # holds Debian's 2.10 in pybind11_DIR, which find_package would reject.
  execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir OUTPUT_VARIABLE CM_PYBIND11_DIR
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE CM_PYBIND11_STATUS)
  if(CM_PYBIND11_STATUS EQUAL 0 AND CM_PYBIND11_DIR)
    set(pybind11_DIR "${CM_PYBIND11_DIR}" CACHE PATH "pybind11's CMake package (the interpreter's)" FORCE)
  endif()
  find_package(pybind11 2.12 CONFIG REQUIRED)
endif()
if(CM_BUILD_TESTS AND NOT CM_FUZZ)
  find_package(GTest REQUIRED)
endif()

# ---- OpenCL kernels, embedded into the binary ------------------------------------------------
file(GLOB CM_KERNEL_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/kernels/*.cl ${CMAKE_SOURCE_DIR}/kernels/*.h)
set(CM_EMBEDDED_KERNELS ${CMAKE_BINARY_DIR}/generated/embedded_kernels.cpp)
add_custom_command(
  OUTPUT ${CM_EMBEDDED_KERNELS}
  COMMAND ${CMAKE_COMMAND} -DKERNEL_DIR=${CMAKE_SOURCE_DIR}/kernels -DOUTPUT=${CM_EMBEDDED_KERNELS}
          -P ${CMAKE_SOURCE_DIR}/cmake/EmbedKernels.cmake
  DEPENDS ${CM_KERNEL_FILES} ${CMAKE_SOURCE_DIR}/cmake/EmbedKernels.cmake
  COMMENT "Embedding OpenCL kernels")

# ---- Library modules: lib/<module> -> static library cm_<module> -----------------------------
# Each module is one folder; its headers are included as "<module>/<header>.h".
# KERNELS: the module's sources include the kernel formula headers (kernels/*.h), a private include
# path; no public header of any module includes them (headers under lib/<module>/internal/ are
# for the library's own sources and tests). Installed (cmake/Install.cmake) as corticomap::<module>,
# headers under include/corticomap.
function(cm_add_module name)
  cmake_parse_arguments(M "KERNELS" "" "DEPS;EXTRA_SOURCES" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lib/${name}/*.cpp)
  add_library(cm_${name} STATIC ${srcs} ${M_EXTRA_SOURCES})
  add_library(corticomap::${name} ALIAS cm_${name})
  set_target_properties(cm_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(cm_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/lib> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/corticomap>)
  if(M_KERNELS)
    target_include_directories(cm_${name} PRIVATE ${CMAKE_SOURCE_DIR}/kernels)
  endif()
  cm_target_warnings(cm_${name})
  target_link_libraries(cm_${name} PUBLIC ${M_DEPS})
  set_property(GLOBAL APPEND PROPERTY CM_MODULE_TARGETS cm_${name})
endfunction()

# One GoogleTest executable per module: test/cpp/<module>/*.cpp -> test_<module>.
include(GoogleTest)
enable_testing()
add_custom_target(cpp-tests)  # all test_<module> programs (make test-sanitize builds just these and the CLI)
function(cm_add_module_test name)
  if(CM_FUZZ)
    return()
  endif()
  cmake_parse_arguments(T "KERNELS" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/test/cpp/${name}/*.cpp)
  if(NOT srcs OR NOT CM_BUILD_TESTS)
    return()
  endif()
  add_executable(test_${name} ${srcs})
  cm_target_warnings(test_${name})
  add_dependencies(cpp-tests test_${name})
  target_include_directories(test_${name} PRIVATE ${CMAKE_SOURCE_DIR}/test/cpp)
  if(T_KERNELS)
    target_include_directories(test_${name} PRIVATE ${CMAKE_SOURCE_DIR}/kernels)
  endif()
  target_link_libraries(test_${name} PRIVATE cm_${name} ${T_DEPS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "CORTICOMAP_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endfunction()

include(cmake/Modules.cmake)

if(CM_FUZZ)
  add_subdirectory(test/fuzz)
  return()
endif()
add_subdirectory(bench)
add_subdirectory(apps)
if(CM_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()
include(cmake/Install.cmake)
