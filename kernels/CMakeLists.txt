# gwsweep_kernels: contact models, the quickhull, Q_eps and Q_w. Pure computation: no I/O.
file(GLOB GWSWEEP_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gwsweep_kernels STATIC ${GWSWEEP_KERNEL_SOURCES})
gwsweep_expose_headers(gwsweep_kernels kernels)
target_link_libraries(gwsweep_kernels PUBLIC Eigen3::Eigen gwsweep_build_info)
# Usage requirements of the kernels' headers, for every file that includes them, here and in
# projects using the installed package (docs/cmake-package.md): the kernels' instruction set,
# since it changes Eigen's alignment and so the layout of the kernels' structs
# (kernels/simd_abi_check.hpp stops a file that has another), and no FMA contraction, so that the
# inline and template code of the headers rounds in a consumer's files as it does in gwsweep's.
target_compile_options(gwsweep_kernels PUBLIC -ffp-contract=off)
if(gwsweep_use_avx2)
  target_compile_options(gwsweep_kernels PUBLIC -mavx2)
endif()
# Every function starts on a cache line, so that a function's loops sit the same way whatever the
# size of the code before it: without this, removing three dead stores from one function moved
# a 3-D grasp by 12% (bench/README.md, item 15). The results do not depend on it.
target_compile_options(gwsweep_kernels PRIVATE -falign-functions=64)
