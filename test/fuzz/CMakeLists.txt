# libFuzzer harnesses, one per parser (configured only with -DCM_FUZZ=ON, see the top-level file and
# docs/reliability.md). `cmake --build build-fuzz --target fuzzers` builds them and only the modules
# they link. Modules too heavy to build whole for one reader (registration: CGAL and embree;
# headmodel: CGAL; mapping: field, stats, OpenCL) contribute just the reader's sources.
add_library(cm_fuzz_landmark_file STATIC ${CMAKE_SOURCE_DIR}/lib/registration/landmark_file.cpp)
target_link_libraries(cm_fuzz_landmark_file PUBLIC cm_core)
add_library(cm_fuzz_candidate_sites STATIC ${CMAKE_SOURCE_DIR}/lib/mapping/candidate_sites.cpp)
target_link_libraries(cm_fuzz_candidate_sites PUBLIC cm_core)
add_library(cm_fuzz_head_from_mri STATIC ${CMAKE_SOURCE_DIR}/lib/headmodel/head_from_mri.cpp
  ${CMAKE_SOURCE_DIR}/lib/headmodel/otsu_threshold.cpp ${CMAKE_SOURCE_DIR}/lib/headmodel/surface_cleanup.cpp)
target_link_libraries(cm_fuzz_head_from_mri PUBLIC cm_io VTK::IOImage VTK::ImagingGeneral VTK::ImagingCore
  VTK::FiltersCore VTK::FiltersGeneral VTK::CommonTransforms)

add_custom_target(fuzzers)
function(cm_add_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  cm_target_warnings(fuzz_${name})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  add_dependencies(fuzzers fuzz_${name})
endfunction()

cm_add_fuzzer(csv cm_core)
cm_add_fuzzer(pose cm_core)
cm_add_fuzzer(coil_json cm_coil)
cm_add_fuzzer(ccd cm_coil)
cm_add_fuzzer(tcd cm_coil)
cm_add_fuzzer(coil_nifti cm_coil)
cm_add_fuzzer(robot cm_robot)
cm_add_fuzzer(landmarks cm_fuzz_landmark_file)
cm_add_fuzzer(gifti cm_io)
cm_add_fuzzer(ply cm_io)
cm_add_fuzzer(stl cm_io)
cm_add_fuzzer(obj cm_io)
cm_add_fuzzer(vtp cm_io)
cm_add_fuzzer(vtk cm_io)
cm_add_fuzzer(freesurfer cm_io)
cm_add_fuzzer(nifti cm_fuzz_head_from_mri)
cm_add_fuzzer(localite cm_navigator)
cm_add_fuzzer(brainsight cm_navigator)
cm_add_fuzzer(gmsh cm_io)
cm_add_fuzzer(candidates cm_fuzz_candidate_sites)
