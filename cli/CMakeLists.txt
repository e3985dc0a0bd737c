# The gwsweep command-line program: one file per subcommand.
file(GLOB GWSWEEP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Without viz/ (GWSWEEP_BUILD_VIZ=OFF), `plot` and `report` are stubs that say how to get them.
set(GWSWEEP_CLI_VIZ_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plot_command.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report_command.cpp)
if(GWSWEEP_BUILD_VIZ)
  list(REMOVE_ITEM GWSWEEP_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/pictures_unavailable.cpp)
else()
  list(REMOVE_ITEM GWSWEEP_CLI_SOURCES ${GWSWEEP_CLI_VIZ_SOURCES})
endif()
add_executable(gwsweep ${GWSWEEP_CLI_SOURCES})
gwsweep_expose_headers(gwsweep cli)
# `gwsweep --version` prints the project version (gwsweep/version.hpp: gwsweep_build_info).
target_link_libraries(gwsweep PRIVATE gwsweep_engine gwsweep_io gwsweep_parquet gwsweep_stats
  gwsweep_jobs CLI11::CLI11 gwsweep_build_info)
if(GWSWEEP_BUILD_VIZ)
  target_link_libraries(gwsweep PRIVATE gwsweep_viz)
endif()
if(GWSWEEP_MPI)
  # `run` under mpirun: one shard per rank (mpi/mpi_study_run.hpp).
  target_link_libraries(gwsweep PRIVATE gwsweep_mpi)
  target_compile_definitions(gwsweep PRIVATE GWSWEEP_WITH_MPI=1)
endif()
