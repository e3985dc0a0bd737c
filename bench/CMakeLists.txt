# Every bench/<name>_bench.cpp is one Google Benchmark program; the other .cpp files here are the
# baselines they share. Each benchmark also runs briefly under ctest as a smoke test (label
# bench_smoke), with no timing thresholds.
file(GLOB GWSWEEP_BENCH_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER GWSWEEP_BENCH_SUPPORT EXCLUDE REGEX "_bench\\.cpp$")
add_library(gwsweep_bench_support STATIC ${GWSWEEP_BENCH_SUPPORT})
gwsweep_expose_headers(gwsweep_bench_support bench)
target_link_libraries(gwsweep_bench_support PUBLIC gwsweep_kernels PRIVATE Qhull::qhull_r gwsweep_stats)

file(GLOB GWSWEEP_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${GWSWEEP_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gwsweep_bench_support gwsweep_oracles gwsweep_jobs gwsweep_stats gwsweep_engine
    benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE GWSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(GWSWEEP_BUILD_TESTS)
    add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.001)
    set_tests_properties(${name}_smoke PROPERTIES LABELS bench_smoke TIMEOUT 600)
  endif()
endforeach()
# linf_bench's Qhull rows take seconds per grasp: its smoke run times Qhull on one case only.
if(GWSWEEP_BUILD_TESTS)
  set_tests_properties(linf_bench_smoke PROPERTIES ENVIRONMENT "GWSWEEP_LINF_BENCH_SMOKE=1")
endif()

# bench/tools/kernel_profile: the same kind of grasps in a plain loop, for perf, callgrind and A/B
# timing of two builds (bench/README.md). Smoke-tested like the benchmarks.
add_executable(kernel_profile ${CMAKE_CURRENT_SOURCE_DIR}/tools/kernel_profile.cpp)
target_link_libraries(kernel_profile PRIVATE gwsweep_bench_support gwsweep_oracles)
if(GWSWEEP_BUILD_TESTS)
  add_test(NAME kernel_profile_smoke COMMAND kernel_profile projection 64)
  set_tests_properties(kernel_profile_smoke PROPERTIES LABELS bench_smoke TIMEOUT 60)
  add_test(NAME kernel_profile_facets_smoke COMMAND kernel_profile facets 4)
  set_tests_properties(kernel_profile_facets_smoke PROPERTIES LABELS bench_smoke TIMEOUT 60)
endif()

# bench/tools/make_summarize_input: the generated results files of the summarize CLI benchmark
# (bench/tools/summarize_before_after.sh).
add_executable(make_summarize_input ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_summarize_input.cpp)
target_link_libraries(make_summarize_input PRIVATE gwsweep_parquet)

# bench/tools/grasp_loop: a C++ OpenMP loop over the grasps of a grasps CSV, the baseline of the
# Python module's batch call (bench/tools/python_batch_vs_cpp.py, results/python.md).
add_executable(grasp_loop ${CMAKE_CURRENT_SOURCE_DIR}/tools/grasp_loop.cpp)
target_link_libraries(grasp_loop PRIVATE gwsweep_engine OpenMP::OpenMP_CXX)
if(GWSWEEP_BUILD_TESTS)
  add_test(NAME grasp_loop_smoke
    COMMAND grasp_loop ${PROJECT_SOURCE_DIR}/examples/grasps/tripod_sphere.csv 2 1)
  set_tests_properties(grasp_loop_smoke PROPERTIES LABELS bench_smoke TIMEOUT 60)
endif()

# bench/tools/make_merge_shards: synthetic shard files for timing `gwsweep merge` on a gigabyte
# (bench/tools/merge_speed.sh, results/cluster-scaling.md).
add_executable(make_merge_shards ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_merge_shards.cpp)
target_link_libraries(make_merge_shards PRIVATE gwsweep_jobs gwsweep_parquet)
if(GWSWEEP_BUILD_TESTS)
  add_test(NAME make_merge_shards_smoke
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/merge_speed.sh 3000 3 100)
  set_tests_properties(make_merge_shards_smoke PROPERTIES LABELS bench_smoke TIMEOUT 120
    ENVIRONMENT "GWSWEEP=$<TARGET_FILE:gwsweep>;MAKE_MERGE_SHARDS=$<TARGET_FILE:make_merge_shards>")
endif()
