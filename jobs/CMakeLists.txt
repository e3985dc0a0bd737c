# gwsweep_jobs: study specs, samplers, the parallel runner and columnar output.
find_package(zstd REQUIRED)
find_package(tomlplusplus REQUIRED)
# Random123 (Debian librandom123-dev) is header-only: Philox for the per-sample random streams.
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
file(GLOB GWSWEEP_JOBS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(GWSWEEP_JOBS_SOURCES)
  add_library(gwsweep_jobs STATIC ${GWSWEEP_JOBS_SOURCES})
  target_include_directories(gwsweep_jobs PUBLIC ${PROJECT_SOURCE_DIR})
  target_include_directories(gwsweep_jobs SYSTEM PRIVATE ${RANDOM123_INCLUDE_DIR})
  # The Parquet writer records the version in each file's created_by.
  target_compile_definitions(gwsweep_jobs PRIVATE GWSWEEP_VERSION="${PROJECT_VERSION}")
  # OpenMP stays private to jobs/: the parallel loops are the study runner (over samples) and the
  # bootstrap (over resamples); everything else is sequential.
  target_link_libraries(gwsweep_jobs PUBLIC gwsweep_engine gwsweep_io
    PRIVATE OpenMP::OpenMP_CXX zstd::libzstd_shared tomlplusplus::tomlplusplus)
else()
  add_library(gwsweep_jobs INTERFACE)
endif()
