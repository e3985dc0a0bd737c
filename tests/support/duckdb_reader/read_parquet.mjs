// Reads one Parquet file with DuckDB, an independent reader, and prints what it sees as JSON,
// so the C++ tests can compare it with what the writer was given.
//
// Usage: node read_parquet.mjs FILE.parquet [--query SQL]
//   Without --query, "rows" holds every row of the file (in file order) as an array of values.
//   With --query, "rows" holds the result of SQL, in which the view `t` is the file.
//
// Output: one JSON object with
//   describe       DESCRIBE of the file: column_name, column_type, ...
//   row_count      count(*) as a string (DuckDB's BIGINT)
//   file_metadata  parquet_file_metadata(): created_by, num_rows, num_row_groups, format_version
//   schema         parquet_schema(): the stored SchemaElements
//   metadata       parquet_metadata(): one row per column chunk, with statistics and offsets
//   kv_metadata    parquet_kv_metadata(): key and value decoded as UTF-8
//   rows           see above
// Values use DuckDB's lossless JSON forms: BIGINT as a string, non-finite DOUBLE as "Infinity".
// Exit status 1 with a message on stderr when DuckDB cannot read the file.
import { DuckDBInstance } from '@duckdb/node-api';

function usage() {
  console.error('usage: node read_parquet.mjs FILE.parquet [--query SQL]');
  process.exit(2);
}

const args = process.argv.slice(2);
if (args.length !== 1 && !(args.length === 3 && args[1] === '--query')) usage();
const path = args[0];
const query = args.length === 3 ? args[2] : null;

// SQL string literal: the path is quoted, never spliced in raw.
const file = `'${path.replaceAll("'", "''")}'`;

async function rowObjects(connection, sql) {
  const reader = await connection.runAndReadAll(sql);
  return reader.getRowObjectsJson();
}

async function main() {
  const instance = await DuckDBInstance.create(':memory:');
  const connection = await instance.connect();
  await connection.run(`create view t as select * from read_parquet(${file})`);
  const result = {
    describe: await rowObjects(connection, 'describe t'),
    row_count: (await rowObjects(connection, 'select count(*) as n from t'))[0].n,
    file_metadata:
      (await rowObjects(connection, `select * from parquet_file_metadata(${file})`))[0],
    schema: await rowObjects(connection, `select * from parquet_schema(${file})`),
    metadata: await rowObjects(connection,
      `select * from parquet_metadata(${file}) order by row_group_id, column_id`),
    kv_metadata: await rowObjects(connection,
      `select decode(key) as key, decode(value) as value from parquet_kv_metadata(${file})`),
  };
  const reader = await connection.runAndReadAll(query ?? 'select * from t');
  result.rows = reader.getRowsJson();
  process.stdout.write(JSON.stringify(result) + '\n');
}

main().catch((error) => {
  console.error(`read_parquet.mjs: ${path}: ${error.message}`);
  process.exit(1);
});
