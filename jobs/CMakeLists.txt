# gwsweep_jobs: studies: the study file, the counter-based sampler, one sample's evaluation, the
# results schema, and the parallel runner with checkpoints and resume (the other parallel loop).
# Random123 (Debian librandom123-dev) is header-only: Philox for the per-sample random streams.
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
file(GLOB GWSWEEP_JOBS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gwsweep_jobs STATIC ${GWSWEEP_JOBS_SOURCES})
gwsweep_expose_headers(gwsweep_jobs jobs)
target_include_directories(gwsweep_jobs SYSTEM PRIVATE ${RANDOM123_INCLUDE_DIR})
# The results' metadata records the version (gwsweep.version, study_schema.cpp).
# The source commit recorded in result files (jobs/study_provenance.cpp): git's HEAD when the
# build was configured, "-dirty" when tracked files differed from it; "unknown" outside a checkout.
set(gwsweep_source_commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse HEAD
    OUTPUT_VARIABLE gwsweep_head RESULT_VARIABLE gwsweep_git_rc OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET)
  if(gwsweep_git_rc EQUAL 0 AND gwsweep_head)
    set(gwsweep_source_commit "${gwsweep_head}")
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} status --porcelain
      --untracked-files=no OUTPUT_VARIABLE gwsweep_git_changes ERROR_QUIET)
    if(gwsweep_git_changes)
      string(APPEND gwsweep_source_commit "-dirty")
    endif()
  endif()
endif()
target_compile_definitions(gwsweep_jobs PRIVATE GWSWEEP_VERSION="${PROJECT_VERSION}")
# On the one file that records it, so that a new commit recompiles only that file.
set_source_files_properties(study_provenance.cpp PROPERTIES
  COMPILE_DEFINITIONS "GWSWEEP_SOURCE_COMMIT=\"${gwsweep_source_commit}\"")
target_link_libraries(gwsweep_jobs PUBLIC gwsweep_engine gwsweep_parquet gwsweep_stats gwsweep_table gwsweep_io
  gwsweep_parallel
  PRIVATE OpenMP::OpenMP_CXX)  # toml++: through gwsweep_engine
