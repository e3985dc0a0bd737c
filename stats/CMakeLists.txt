# gwsweep_stats: bootstrap confidence intervals (percentile, BCa) and grouped summaries of a
# results table. The bootstrap's loop over resamples is one of the two parallel loops (OpenMP).
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
file(GLOB GWSWEEP_STATS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gwsweep_stats STATIC ${GWSWEEP_STATS_SOURCES})
gwsweep_expose_headers(gwsweep_stats stats)
target_include_directories(gwsweep_stats SYSTEM PRIVATE ${RANDOM123_INCLUDE_DIR})
# summary_table writes its summaries as Parquet (through gwsweep_parquet); analysis_spec reads
# the [analysis] section of a study with the engine's TOML field checks.
target_link_libraries(gwsweep_stats PUBLIC gwsweep_table gwsweep_parquet gwsweep_io gwsweep_engine
  gwsweep_parallel
  PRIVATE OpenMP::OpenMP_CXX)  # toml++: through gwsweep_engine
