# gwsweep_engine: from objects and markers to evaluated grasps.
#   geometry/    surfaces (analytic sphere, triangle meshes through Embree), closest points, mass
#   formats/     the input files (grasps CSV, markers CSV, object TOML, OBJ) and the result CSV
#   evaluation/  contacts -> wrenches -> metrics for one grasp at a time; disturbances from masses
find_package(embree 3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(tinyobjloader REQUIRED)
file(GLOB_RECURSE GWSWEEP_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gwsweep_engine STATIC ${GWSWEEP_ENGINE_SOURCES})
gwsweep_expose_headers(gwsweep_engine engine)
target_link_libraries(gwsweep_engine PUBLIC gwsweep_kernels
  PRIVATE gwsweep_table embree tinyobjloader::tinyobjloader_double)
# toml++ is compiled here, once, in formats/toml_checked.cpp, with its assertions as checks
# (formats/toml_checked.hpp). Not through tomlplusplus::tomlplusplus: that target links Debian's
# prebuilt parser, whose assertions are optimiser assumptions. Only its headers are used, and
# modules that read TOML get them through gwsweep_engine. (The installed package finds toml++
# again and adds its headers to gwsweep::engine: cmake/gwsweepConfig.cmake.in.)
get_target_property(GWSWEEP_TOML_INCLUDE tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(gwsweep_engine SYSTEM PUBLIC $<BUILD_INTERFACE:${GWSWEEP_TOML_INCLUDE}>)
