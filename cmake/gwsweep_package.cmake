# gwsweep as a CMake package (docs/cmake-package.md): every library of the layers as
# gwsweep::<module>, the program as gwsweep::gwsweep, their headers under include/gwsweep/, and
# gwsweepConfig.cmake / gwsweepConfigVersion.cmake, so that another project writes
#   find_package(gwsweep CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE gwsweep::engine)
# The same names exist as aliases in this build, for projects that use add_subdirectory.

set(gwsweep_package_libraries io parallel kernels engine table parquet stats jobs)
foreach(module ${gwsweep_package_libraries})
  set_target_properties(gwsweep_${module} PROPERTIES EXPORT_NAME ${module})
  add_library(gwsweep::${module} ALIAS gwsweep_${module})
endforeach()
set_target_properties(gwsweep_build_info PROPERTIES EXPORT_NAME build_info)
add_library(gwsweep::build_info ALIAS gwsweep_build_info)
add_executable(gwsweep::gwsweep ALIAS gwsweep)

if(NOT GWSWEEP_INSTALL)
  return()
endif()

include(CMakePackageConfigHelpers)
set(gwsweep_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/gwsweep)

list(TRANSFORM gwsweep_package_libraries PREPEND gwsweep_ OUTPUT_VARIABLE gwsweep_library_targets)
install(TARGETS ${gwsweep_library_targets} gwsweep_build_info gwsweep EXPORT gwsweepTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The headers keep their paths below the module (engine/formats/grasp_csv.hpp), so that the
# includes the code uses (`#include "engine/formats/grasp_csv.hpp"`) work against include/gwsweep/.
# Not a FILE_SET: its base directory would put the whole source tree on the build's include path,
# which the per-module exposure (gwsweep_expose_headers) exists to prevent.
foreach(module ${gwsweep_package_libraries})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/ DESTINATION ${GWSWEEP_INSTALL_INCLUDEDIR}/${module}
    FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(DIRECTORY ${gwsweep_generated_include}/gwsweep/ DESTINATION ${GWSWEEP_INSTALL_INCLUDEDIR}/gwsweep
  FILES_MATCHING PATTERN "*.hpp")

install(EXPORT gwsweepTargets NAMESPACE gwsweep:: DESTINATION ${gwsweep_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/gwsweepConfig.cmake.in
  ${PROJECT_BINARY_DIR}/gwsweepConfig.cmake INSTALL_DESTINATION ${gwsweep_cmake_dir})
# Before 1.0 a minor version may change the API: a consumer asking for 0.1 gets 0.1.x only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gwsweepConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gwsweepConfig.cmake ${PROJECT_BINARY_DIR}/gwsweepConfigVersion.cmake
  DESTINATION ${gwsweep_cmake_dir})

# `cpack -G DEB` in the build folder: one Debian package with the program, the static libraries,
# the headers and the CMake package, installed under /usr. Its dependencies are the -dev packages
# that gwsweepConfig.cmake finds (the libraries are static, so a consumer links their libraries).
set(CPACK_PACKAGE_NAME gwsweep)
set(CPACK_PACKAGE_VENDOR "gwsweep")
set(CPACK_PACKAGE_CONTACT "gwsweep maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libeigen3-dev (>= 3.4), libembree-dev, libtomlplusplus-dev, libtinyobjloader-dev, libzstd-dev, zlib1g-dev, libsnappy-dev, libssl-dev, libgomp1")
include(CPack)
