# The benchmarks (timings only, never tests): library cm_bench, used by the CLI's `bench` verb and
# by the Python bindings (python -m corticomap.bench adds the NumPy baselines). Headers are
# included as "bench/<name>.h".
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(cm_bench STATIC ${BENCH_SOURCES})
target_include_directories(cm_bench PUBLIC ${CMAKE_SOURCE_DIR})
cm_target_warnings(cm_bench)
target_link_libraries(cm_bench PUBLIC cm_field cm_stats cm_mapping cm_planning nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
