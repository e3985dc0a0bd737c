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
  PRIVATE embree tomlplusplus::tomlplusplus tinyobjloader::tinyobjloader_double)
