# gwsweep_viz: the pages of `gwsweep report` and `gwsweep plot` (docs/report.md).
file(GLOB GWSWEEP_VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gwsweep_viz STATIC ${GWSWEEP_VIZ_SOURCES})
gwsweep_expose_headers(gwsweep_viz viz)
# report_data computes the report's statistics with the stats module (summaries, analyses).
target_link_libraries(gwsweep_viz PUBLIC gwsweep_stats)
