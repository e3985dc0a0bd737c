# libFuzzer harnesses, one per input format (GWSWEEP_FUZZ=ON, clang; scripts/fuzz.sh builds and
# runs them). Each harness links only the module whose reader it feeds.
add_library(gwsweep_fuzz_support INTERFACE)
gwsweep_expose_headers(gwsweep_fuzz_support fuzz)
target_compile_definitions(gwsweep_fuzz_support INTERFACE
  GWSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(gwsweep_add_fuzzer name)
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE ${ARGN} gwsweep_fuzz_support)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
endfunction()

gwsweep_add_fuzzer(grasps_csv gwsweep_engine)
gwsweep_add_fuzzer(markers_csv gwsweep_engine)
gwsweep_add_fuzzer(trials_csv gwsweep_engine)
gwsweep_add_fuzzer(object_toml gwsweep_engine)
gwsweep_add_fuzzer(obj_mesh gwsweep_engine)
gwsweep_add_fuzzer(study_toml gwsweep_jobs)
gwsweep_add_fuzzer(trial_design_toml gwsweep_jobs)
gwsweep_add_fuzzer(analysis_toml gwsweep_stats)
gwsweep_add_fuzzer(parquet_results gwsweep_parquet)

# Not a harness: writes the Parquet seeds with our own writer.
add_executable(make_parquet_seeds make_parquet_seeds.cpp)
target_link_libraries(make_parquet_seeds PRIVATE gwsweep_parquet gwsweep_table)

add_custom_target(gwsweep_fuzzers DEPENDS grasps_csv_fuzzer markers_csv_fuzzer trials_csv_fuzzer
  object_toml_fuzzer obj_mesh_fuzzer study_toml_fuzzer trial_design_toml_fuzzer
  analysis_toml_fuzzer parquet_results_fuzzer make_parquet_seeds)
