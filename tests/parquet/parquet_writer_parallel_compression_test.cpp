// ParquetWriterOptions::parallel_for: a row group's pages compressed on several threads, in any
// order, with several compressors, must give the file byte for byte as the writer that
// compresses them in turn (the study runner relies on it: its files do not depend on the number
// of threads). Also: every page goes through parallel_for, and an error there ends the write.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "parquet/parquet_writer.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;

TableSchema schema() {
  return {bool_column("fc", "force closure"), int32_column("n", "", "a count"),
          int64_column("id", "", "an index"), double_column("q", "N", "a quality"),
          string_column("status", "a word")};
}

// Rows with some structure (so that ZSTD has something to find) and some noise.
RowBatch rows(std::size_t n) {
  RowBatch batch = RowBatch::for_schema(schema());
  for (std::size_t r = 0; r < n; ++r) {
    batch.values<bool>(0).push_back(r % 3 == 0);
    batch.values<std::int32_t>(1).push_back(static_cast<std::int32_t>(r % 17));
    batch.values<std::int64_t>(2).push_back(static_cast<std::int64_t>(r));
    batch.values<double>(3).push_back(std::sin(static_cast<double>(r)) * 1e3);
    batch.values<std::string>(4).push_back(r % 7 == 0 ? "projection_failed" : "ok");
  }
  return batch;
}

// Writes 10,000 rows in groups of 3,000 with 1 KiB pages (so each chunk has several pages).
std::string write_file(const fs::path& path, ParquetWriterOptions options) {
  options.row_group_rows = 3000;
  options.page_bytes = 1024;
  ParquetWriter writer;
  writer.open(path.string(), schema(), options, {{"k", "v"}});
  const RowBatch batch = rows(10000);
  writer.append(batch);
  writer.close();
  return testing_support::file_bytes(path);
}

// Two threads, taking the pages from the end backwards and alternately, each with its worker.
void two_threads_backwards(std::size_t n,
                           const std::function<void(std::size_t, std::size_t)>& body) {
  std::vector<std::thread> threads;
  for (std::size_t w = 0; w < 2; ++w) {
    threads.emplace_back([&, w] {
      for (std::size_t k = w; k < n; k += 2) body(n - 1 - k, w);
    });
  }
  for (std::thread& t : threads) t.join();
}

TEST(ParquetWriterParallelCompression, SameBytesAsOneThread) {
  testing_support::TempDir dir;
  for (const ParquetCompression codec : {ParquetCompression::zstd, ParquetCompression::uncompressed}) {
    SCOPED_TRACE(codec == ParquetCompression::zstd ? "zstd" : "uncompressed");
    ParquetWriterOptions serial;
    serial.compression = codec;
    const std::string expected = write_file(dir.file("serial.parquet"), serial);

    ParquetWriterOptions parallel = serial;
    std::atomic<std::size_t> pages{0};
    parallel.compress_workers = 2;
    parallel.parallel_for = [&](std::size_t n, const auto& body) {
      pages += n;
      two_threads_backwards(n, body);
    };
    const std::string got = write_file(dir.file("parallel.parquet"), parallel);
    EXPECT_EQ(got, expected);
    // Per row group, 5 columns of several 1 KiB pages each: all of them came through.
    if (codec == ParquetCompression::zstd) {
      EXPECT_GT(pages.load(), 4u * 5u * 2u);
    } else {
      EXPECT_EQ(pages.load(), 0u);  // nothing to compress: the writer does not call it
    }
  }
}

TEST(ParquetWriterParallelCompression, AnErrorEndsTheWrite) {
  testing_support::TempDir dir;
  const fs::path path = dir.file("failed.parquet");
  ParquetWriterOptions options;
  options.row_group_rows = 3000;
  options.parallel_for = [](std::size_t, const auto&) {
    throw std::runtime_error("zstd: simulated failure");
  };
  ParquetWriter writer;
  writer.open(path.string(), schema(), options);
  EXPECT_THROW(writer.append(rows(5000)), std::runtime_error);
  EXPECT_FALSE(writer.is_open());
  EXPECT_FALSE(fs::exists(PartialFile::partial_path_for(path.string())));
  EXPECT_FALSE(fs::exists(path));
}

TEST(ParquetWriterParallelCompression, RejectsZeroWorkers) {
  testing_support::TempDir dir;
  ParquetWriterOptions options;
  options.compress_workers = 0;
  ParquetWriter writer;
  EXPECT_THROW(writer.open(dir.file("x.parquet").string(), schema(), options),
               std::invalid_argument);
}

}  // namespace
}  // namespace gwsweep
