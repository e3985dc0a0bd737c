# gwsweep_parquet: the Apache Parquet file format for flat tables: Thrift compact codec, file
# metadata, column chunks and pages (ZSTD, CRC-32), a streaming writer with checkpoints and its
# checkpoint journal, a reader (also of other writers' files: SNAPPY, GZIP, dictionaries, v2 pages).
find_package(zstd REQUIRED)
find_package(ZLIB REQUIRED)  # crc32: page checksums and checkpoint journal records; GZIP pages
find_package(Snappy REQUIRED)  # SNAPPY pages of files from other writers (read only)
file(GLOB GWSWEEP_PARQUET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gwsweep_parquet STATIC ${GWSWEEP_PARQUET_SOURCES})
gwsweep_expose_headers(gwsweep_parquet parquet)
# The writer records the version (gwsweep/version.hpp: gwsweep_build_info) in each file's created_by.
target_link_libraries(gwsweep_parquet PUBLIC gwsweep_table gwsweep_io PRIVATE zstd::libzstd_shared
  ZLIB::ZLIB Snappy::snappy gwsweep_build_info)
