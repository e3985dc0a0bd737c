# gwsweep_mpi (only with -DGWSWEEP_MPI=ON): `mpirun -np P gwsweep run STUDY.toml --out FILE`
# splits the study into P shards, one per rank (each with its OpenMP threads), and rank 0 merges
# them into the single run's file (docs/cluster.md). OpenMPI from Debian (libopenmpi-dev).
find_package(MPI REQUIRED COMPONENTS CXX)  # the C API, from C++
add_library(gwsweep_mpi STATIC mpi_study_run.cpp)
gwsweep_expose_headers(gwsweep_mpi mpi)
target_link_libraries(gwsweep_mpi PUBLIC gwsweep_jobs PRIVATE MPI::MPI_CXX)
