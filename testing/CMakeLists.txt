# Independent references used only by tests and benchmarks: Qhull for hulls, GLPK for the Q_w LP,
# random grasps, an allocation counter.
file(GLOB GWSWEEP_ORACLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oracles/*.cpp)
add_library(gwsweep_oracles STATIC ${GWSWEEP_ORACLE_SOURCES})
gwsweep_expose_headers(gwsweep_oracles testing)
target_include_directories(gwsweep_oracles PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(gwsweep_oracles PUBLIC gwsweep_kernels Eigen3::Eigen PRIVATE Qhull::qhull_r ${GLPK_LIBRARY})
