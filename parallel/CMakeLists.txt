# gwsweep_parallel: what every OpenMP loop of the project shares. Header-only; no dependency.
add_library(gwsweep_parallel INTERFACE)
gwsweep_expose_headers(gwsweep_parallel parallel)
