// The study runner's throughput and its own overhead. Every case runs a fixed-seed tripod study
// on the reference apparatus (pcwf-8, mu uniform in [0.3, 0.9], marker noise 2 mm, D1..D4) into a
// Parquet file in the temporary directory, and reports samples/s:
//   run/<space>/threads:<n>   run_study end to end: sampling, projection, kernel, writing
//   parts/<space>/kernel      GraspEvaluator::evaluate alone, on pre-drawn samples (1 thread)
//   parts/<space>/draw        draw_sample alone: streams, marker noise, projection (1 thread)
//   parts/<space>/write       rows appended to a ParquetWriter and closed (1 thread)
//   parts/<space>/write_uncompressed   the same without ZSTD (what compression costs)
//   parts/<space>/write_zstd/level:<L>  the same at ZSTD level L, with the file's bytes per sample
//   parts/<space>/rows        the records turned into row batches only (append_sample_row)
// <space>/no_facet_count: the same study with [output] facet_count = false (the hull built only
// as far as the metrics need); run and kernel only.
// The runner's overhead on one thread is run/threads:1 time per sample minus kernel time.
//
//   bench/runner_bench --benchmark_min_time=2

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "parquet/parquet_writer.hpp"
#include "jobs/study_runner.hpp"
#include "jobs/study_sample.hpp"
#include "jobs/study_schema.hpp"
#include "jobs/study_spec.hpp"

namespace gwsweep::bench {
namespace {

std::string study_text(const std::string& space, std::uint64_t samples) {
  return "seed = 2009\nobject = \"" + std::string(GWSWEEP_SOURCE_DIR) +
         "/examples/objects/reference_apparatus.toml\"\nsamples_per_point = " +
         std::to_string(samples) + "\n[space]\nkind = \"" + space +
         "\"\n[grasp]\nmarkers = [{finger = \"thumb\", position = [-41.35, 0, -15.05]},\n"
         "  {finger = \"index\", position = [20.67, 35.81, -15.05]},\n"
         "  {finger = \"middle\", position = [20.67, -35.81, -15.05]}]\n"
         "[disturbances]\nnames = [\"D1\", \"D2\", \"D3\", \"D4\"]\n"
         "[perturb]\nmarker_sigma = 2\nmu = {dist = \"uniform\", lo = 0.3, hi = 0.9}\n";
}

std::uint64_t samples_for(const std::string& space) { return space == "6d" ? 4000 : 40000; }

// A case is a space, optionally with "/no_facet_count": the study then sets
// [output] facet_count = false, so only the facets the metrics need are built.
StudySpec make_spec(const std::string& space_case) {
  const std::size_t slash = space_case.find('/');
  const std::string space = space_case.substr(0, slash);
  std::string text = study_text(space, samples_for(space));
  if (slash != std::string::npos) text += "[output]\nfacet_count = false\n";
  return parse_study_spec(text, "bench_study.toml");
}

std::string out_path(std::string tag) {
  std::replace(tag.begin(), tag.end(), '/', '_');
  return (std::filesystem::temp_directory_path() /
          ("gwsweep_runner_bench_" + std::to_string(::getpid()) + "_" + tag + ".parquet"))
      .string();
}

void run(benchmark::State& state, const std::string& space) {
  const StudySpec spec = make_spec(space);
  RunOptions options;
  options.out = out_path(space);
  options.threads = static_cast<int>(state.range(0));
  options.handle_signals = false;
  for (auto _ : state) run_study(spec, options);
  std::filesystem::remove(options.out);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(spec.total_samples()));
}

// Samples drawn once, outside the timed loop, for the kernel-only and write-only cases.
std::vector<SampleRecord> computed_samples(const StudySpec& spec) {
  std::vector<SampleRecord> records(spec.total_samples());
  GraspEvaluator evaluator(spec.eval, spec.nominal_disturbances);
  for (std::uint64_t s = 0; s < records.size(); ++s) compute_sample(spec, s, evaluator, records[s]);
  return records;
}

void kernel(benchmark::State& state, const std::string& space) {
  const StudySpec spec = make_spec(space);
  std::vector<SampleRecord> records = computed_samples(spec);
  GraspEvaluator evaluator(spec.eval, spec.nominal_disturbances);
  for (auto _ : state) {
    for (SampleRecord& r : records) {
      r.quality = evaluator.evaluate(r.drawn.contacts, r.q_w);
      benchmark::DoNotOptimize(r.quality);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(records.size()));
}

void draw(benchmark::State& state, const std::string& space) {
  const StudySpec spec = make_spec(space);
  DrawnSample drawn;
  for (auto _ : state) {
    for (std::uint64_t s = 0; s < spec.total_samples(); ++s) {
      draw_sample(spec, s, drawn);
      benchmark::DoNotOptimize(drawn.contacts.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(spec.total_samples()));
}

void write_with(benchmark::State& state, const std::string& space, ParquetCompression compression,
                int zstd_level = kStudyZstdLevel) {
  const StudySpec spec = make_spec(space);
  const std::vector<SampleRecord> records = computed_samples(spec);
  const TableSchema schema = study_schema(spec);
  const std::string path = out_path("write_" + space);
  for (auto _ : state) {
    ParquetWriter writer;
    ParquetWriterOptions options;
    options.row_group_rows = 16384;
    options.compression = compression;
    options.zstd_level = zstd_level;
    writer.open(path, schema, options, study_key_value_metadata(spec));
    RowBatch batch = RowBatch::for_schema(schema);
    for (std::size_t begin = 0; begin < records.size(); begin += kChunkSamples) {
      batch.clear();
      const std::size_t end = std::min(records.size(), begin + kChunkSamples);
      for (std::size_t i = begin; i < end; ++i) append_sample_row(spec, records[i], batch);
      writer.append(batch);
    }
    writer.close();
  }
  // The file's size per sample: what a cheaper ZSTD level costs in bytes.
  state.counters["bytes_per_sample"] =
      static_cast<double>(std::filesystem::file_size(path)) / static_cast<double>(records.size());
  std::filesystem::remove(path);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(records.size()));
}

void write(benchmark::State& state, const std::string& space) {
  write_with(state, space, ParquetCompression::zstd);
}
void write_uncompressed(benchmark::State& state, const std::string& space) {
  write_with(state, space, ParquetCompression::uncompressed);
}
// ZSTD at the level given as the argument (the study files use kStudyZstdLevel).
void write_zstd_level(benchmark::State& state, const std::string& space) {
  write_with(state, space, ParquetCompression::zstd, static_cast<int>(state.range(0)));
}

// The rows alone, no writer: the per-value copying from records into the column batch.
void rows(benchmark::State& state, const std::string& space) {
  const StudySpec spec = make_spec(space);
  const std::vector<SampleRecord> records = computed_samples(spec);
  RowBatch batch = RowBatch::for_schema(study_schema(spec));
  for (auto _ : state) {
    for (std::size_t begin = 0; begin < records.size(); begin += kChunkSamples) {
      batch.clear();
      const std::size_t end = std::min(records.size(), begin + kChunkSamples);
      for (std::size_t i = begin; i < end; ++i) append_sample_row(spec, records[i], batch);
      benchmark::DoNotOptimize(batch.columns.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(records.size()));
}

void register_all() {
  for (const std::string space :
       {"projection", "6d", "projection/no_facet_count", "6d/no_facet_count"}) {
    benchmark::RegisterBenchmark(("run/" + space).c_str(), run, space)
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("parts/" + space + "/kernel").c_str(), kernel, space)
        ->Unit(benchmark::kMillisecond);
    if (space.find('/') != std::string::npos) continue;  // drawing and writing do not change
    benchmark::RegisterBenchmark(("parts/" + space + "/draw").c_str(), draw, space)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("parts/" + space + "/write").c_str(), write, space)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("parts/" + space + "/write_uncompressed").c_str(),
                                 write_uncompressed, space)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("parts/" + space + "/write_zstd").c_str(), write_zstd_level,
                                 space)
        ->ArgName("level")
        ->Arg(-1)
        ->Arg(1)
        ->Arg(2)
        ->Arg(3)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("parts/" + space + "/rows").c_str(), rows, space)
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace gwsweep::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  gwsweep::bench::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
