# gwsweep_io: output files written all or nothing (atomic replace, growing partial files) and
# the classification of `--out` targets (POSIX), and SHA-256 fingerprints (OpenSSL libcrypto).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of recorded inputs (sha256.hpp)
add_library(gwsweep_io STATIC durable_file.cpp output_set.cpp output_target.cpp sha256.cpp)
gwsweep_expose_headers(gwsweep_io io)
target_link_libraries(gwsweep_io PRIVATE OpenSSL::Crypto)
