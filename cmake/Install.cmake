# Installation, one layout everywhere (core/data_dir.h finds the data from the program's folder):
#   PREFIX/bin/corticomap[, corticomap-view]   PREFIX/share/corticomap/{coils,robots}
#   PREFIX/include/corticomap/<module>/*.h     (public headers; kernels are embedded in the libraries)
#   PREFIX/lib/libcm_<module>.a                PREFIX/lib/cmake/corticomap/ (find_package(corticomap),
#                                              targets corticomap::<module>, e.g. corticomap::field)
# `pip install .` (SKBUILD) installs the extension into the package, the CLI into the
# environment's bin/ and the data into its share/corticomap (the same layout, prefix = the venv).
include(CMakePackageConfigHelpers)
set(CM_DATA_SUBDIR ${CMAKE_INSTALL_DATADIR}/corticomap)

# The build tree mirrors the layout: build/bin/corticomap finds build/share/corticomap.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/corticomap)
foreach(d coils robots)
  if(NOT EXISTS ${CMAKE_BINARY_DIR}/share/corticomap/${d})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${d} ${CMAKE_BINARY_DIR}/share/corticomap/${d} SYMBOLIC)
  endif()
endforeach()

if(SKBUILD)
  install(TARGETS _corticomap LIBRARY DESTINATION corticomap)
  install(TARGETS corticomap RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/coils ${CMAKE_SOURCE_DIR}/robots
          DESTINATION ${SKBUILD_DATA_DIR}/${CM_DATA_SUBDIR})
  return()
endif()

install(TARGETS corticomap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(CM_BUILD_VIEWER)
  install(TARGETS corticomap-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY ${CMAKE_SOURCE_DIR}/coils ${CMAKE_SOURCE_DIR}/robots DESTINATION ${CM_DATA_SUBDIR})

get_property(CM_MODULE_TARGETS GLOBAL PROPERTY CM_MODULE_TARGETS)
install(TARGETS ${CM_MODULE_TARGETS} EXPORT corticomapTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Public headers only: lib/<module>/internal/ is the library's own, kernels are embedded in it.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/lib/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/corticomap
        FILES_MATCHING PATTERN "*.h" PATTERN "internal" EXCLUDE)

set(CM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/corticomap)
install(EXPORT corticomapTargets NAMESPACE corticomap:: DESTINATION ${CM_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/corticomapConfig.cmake.in
  ${CMAKE_BINARY_DIR}/corticomapConfig.cmake INSTALL_DESTINATION ${CM_CMAKE_DIR}
  PATH_VARS CM_DATA_SUBDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/corticomapConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/corticomapConfig.cmake ${CMAKE_BINARY_DIR}/corticomapConfigVersion.cmake
        DESTINATION ${CM_CMAKE_DIR})
