# gwsweep_io: output files written all or nothing (atomic replace, growing partial files) and
# the classification of `--out` targets. POSIX only; no other dependency.
add_library(gwsweep_io STATIC durable_file.cpp output_set.cpp output_target.cpp)
gwsweep_expose_headers(gwsweep_io io)
