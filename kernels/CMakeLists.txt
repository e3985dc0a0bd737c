# gwsweep_kernels: contact models, the quickhull, Q_eps and Q_w. Pure computation: no I/O.
file(GLOB GWSWEEP_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gwsweep_kernels STATIC ${GWSWEEP_KERNEL_SOURCES})
gwsweep_expose_headers(gwsweep_kernels kernels)
target_link_libraries(gwsweep_kernels PUBLIC Eigen3::Eigen)
# Every function starts on a cache line, so that a function's loops sit the same way whatever the
# size of the code before it: without this, removing three dead stores from one function moved
# a 3-D grasp by 12% (bench/README.md, item 15). The results do not depend on it.
target_compile_options(gwsweep_kernels PRIVATE -falign-functions=64)
