# gwsweep_jobs: studies: the study file, the counter-based sampler, one sample's evaluation, the
# results schema, and the parallel runner with checkpoints and resume (the other parallel loop).
# Random123 (Debian librandom123-dev) is header-only: Philox for the per-sample random streams.
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
file(GLOB GWSWEEP_JOBS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gwsweep_jobs STATIC ${GWSWEEP_JOBS_SOURCES})
gwsweep_expose_headers(gwsweep_jobs jobs)
target_include_directories(gwsweep_jobs SYSTEM PRIVATE ${RANDOM123_INCLUDE_DIR})
# The results' metadata records the version (gwsweep.version, study_schema.cpp, from
# gwsweep/version.hpp: gwsweep_build_info).
target_link_libraries(gwsweep_jobs PUBLIC gwsweep_engine gwsweep_parquet gwsweep_stats gwsweep_table gwsweep_io
  gwsweep_parallel
  PRIVATE OpenMP::OpenMP_CXX gwsweep_build_info)  # toml++: through gwsweep_engine
