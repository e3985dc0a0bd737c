# gwsweep_table: tables of typed columns in memory (RowBatch) and their schema (names, types,
# units, descriptions), shared by the Parquet files, the study runner and the statistics.
add_library(gwsweep_table STATIC row_batch.cpp table_schema.cpp utf8.cpp)
gwsweep_expose_headers(gwsweep_table table)
