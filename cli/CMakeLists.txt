# The gwsweep command-line program: one file per subcommand.
file(GLOB GWSWEEP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gwsweep ${GWSWEEP_CLI_SOURCES})
gwsweep_expose_headers(gwsweep cli)
# `gwsweep --version` prints the project version (gwsweep/version.hpp: gwsweep_build_info).
target_link_libraries(gwsweep PRIVATE gwsweep_engine gwsweep_io gwsweep_parquet gwsweep_stats
  gwsweep_jobs gwsweep_viz CLI11::CLI11 gwsweep_build_info)
if(GWSWEEP_MPI)
  # `run` under mpirun: one shard per rank (mpi/mpi_study_run.hpp).
  target_link_libraries(gwsweep PRIVATE gwsweep_mpi)
  target_compile_definitions(gwsweep PRIVATE GWSWEEP_WITH_MPI=1)
endif()
