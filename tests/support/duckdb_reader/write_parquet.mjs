// Writes a query's result to Parquet with DuckDB, so tests can read files from another writer.
//
// Usage: node write_parquet.mjs OUT.parquet SQL [OPTIONS]
//   SQL      a query; the view `t` is the Parquet file named by --from, when given
//   OPTIONS  what follows FORMAT PARQUET in COPY's option list, verbatim, e.g.
//            "COMPRESSION snappy, ROW_GROUP_SIZE 100" or "PARQUET_VERSION v2"
//   --from FILE.parquet (before the other arguments) makes `t` that file's rows.
// Exit status 1 with DuckDB's message on stderr when the query or the COPY fails.
import { DuckDBInstance } from '@duckdb/node-api';

const quote = (text) => `'${text.replaceAll("'", "''")}'`;

let args = process.argv.slice(2);
let from = null;
if (args[0] === '--from') {
  from = args[1];
  args = args.slice(2);
}
if (args.length < 2 || args.length > 3) {
  console.error('usage: node write_parquet.mjs [--from FILE.parquet] OUT.parquet SQL [OPTIONS]');
  process.exit(2);
}
const [out, sql, options] = args;

async function main() {
  const instance = await DuckDBInstance.create(':memory:');
  const connection = await instance.connect();
  if (from !== null) {
    await connection.run(`create view t as select * from read_parquet(${quote(from)})`);
  }
  const extra = options ? `, ${options}` : '';
  await connection.run(`copy (${sql}) to ${quote(out)} (FORMAT PARQUET${extra})`);
}

main().catch((error) => {
  console.error(`write_parquet.mjs: ${out}: ${error.message}`);
  process.exit(1);
});
