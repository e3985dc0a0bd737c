// The study runner end to end: 1 and 2 threads write the same file; the schema is the one
// defined in study_schema; DuckDB reads the values the engine computes; nothing appears under the
// final name before the run is complete; a run killed with SIGKILL or stopped with SIGINT resumes
// to the file an uninterrupted run writes, byte for byte.
#include "jobs/study_runner.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/duckdb_reader.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/study_text.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"
#include "engine/evaluation/grasp_evaluation.hpp"
#include "parquet/checkpoint_journal.hpp"
#include "parquet/parquet_reader.hpp"
#include "io/durable_file.hpp"
#include "jobs/study_sample.hpp"
#include "jobs/study_schema.hpp"
#include "jobs/study_spec.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;

using testing_support::file_bytes;
using testing_support::spawn_gwsweep;
using testing_support::wait_exit;
using testing_support::wait_for_file;

// The test's scratch directory; file() names are strings, as the runner's options take them.
class ScratchDir {
 public:
  std::string file(const std::string& name) const { return temp_.file(name).string(); }

 private:
  testing_support::TempDir temp_{"run"};
};

// A 6-D tripod study with every kind of perturbation (tests/support/study_text.hpp).
std::string study_text(std::uint64_t samples_per_point, std::uint64_t seed = 5) {
  return testing_support::rich_study_text(samples_per_point, seed);
}

std::string write_study(const ScratchDir& dir, std::uint64_t samples_per_point,
                        std::uint64_t seed = 5, const std::string& name = "study.toml") {
  const std::string path = dir.file(name);
  std::ofstream(path) << study_text(samples_per_point, seed);
  return path;
}

RunOutcome run_in_process(const StudySpec& spec, const std::string& out, int threads,
                          std::uint64_t row_group_rows, bool resume = false) {
  RunOptions options;
  options.out = out;
  options.threads = threads;
  options.row_group_rows = row_group_rows;
  options.resume = resume;
  options.handle_signals = false;
  return run_study(spec, options);
}

// Every column of two files, compared value by value through our reader.
void expect_same_data(const std::string& a, const std::string& b) {
  ParquetReader ra(a), rb(b);
  ASSERT_EQ(ra.num_rows(), rb.num_rows());
  ASSERT_EQ(ra.schema().size(), rb.schema().size());
  const RowBatch da = ra.read_all(), db = rb.read_all();
  for (std::size_t c = 0; c < ra.schema().size(); ++c) {
    EXPECT_TRUE(da.columns[c] == db.columns[c]) << "column " << ra.schema()[c].name;
  }
}

TEST(StudyRunner, OneAndTwoThreadsWriteIdenticalFiles) {
  ScratchDir dir;
  const StudySpec spec = load_study_spec(write_study(dir, 700));
  const RunOutcome one = run_in_process(spec, dir.file("one.parquet"), 1, 300);
  const RunOutcome two = run_in_process(spec, dir.file("two.parquet"), 2, 300);
  EXPECT_TRUE(one.completed);
  EXPECT_TRUE(two.completed);
  EXPECT_EQ(one.samples_written, 1400u);
  expect_same_data(dir.file("one.parquet"), dir.file("two.parquet"));
  EXPECT_EQ(file_bytes(dir.file("one.parquet")), file_bytes(dir.file("two.parquet")));
  ParquetReader reader(dir.file("one.parquet"));
  EXPECT_EQ(reader.num_row_groups(), 5u);  // 4 x 300 + 200
  EXPECT_FALSE(fs::exists(checkpoint_path_for(dir.file("one.parquet"))));
}

TEST(StudyRunner, FacetCountOffChangesOnlyTheFacetColumnAndRounding) {
  ScratchDir dir;
  const StudySpec on = load_study_spec(write_study(dir, 40));
  const std::string off_path = dir.file("off.toml");
  std::ofstream(off_path) << study_text(40) << "[output]\nfacet_count = false\n";
  const StudySpec off = load_study_spec(off_path);
  run_in_process(on, dir.file("on.parquet"), 2, 64);
  run_in_process(off, dir.file("off.parquet"), 2, 64);
  ParquetReader ra(dir.file("on.parquet")), rb(dir.file("off.parquet"));
  const RowBatch a = ra.read_all(), b = rb.read_all();
  ASSERT_EQ(a.columns.size(), b.columns.size());
  int counted = 0;
  for (std::size_t c = 0; c < a.columns.size(); ++c) {
    if (ra.schema()[c].name != "n_facets") {
      // Without the count only the facets the metrics need are built (ConvexHull::
      // build_targeted): the same metrics up to rounding, everything else identical.
      if (const auto* x = std::get_if<std::vector<double>>(&a.columns[c])) {
        const auto& y = b.values<double>(c);
        ASSERT_EQ(x->size(), y.size());
        for (std::size_t i = 0; i < y.size(); ++i) {
          if (std::isinf((*x)[i]))
            EXPECT_EQ(y[i], (*x)[i]) << "column " << ra.schema()[c].name << " row " << i;
          else
            EXPECT_NEAR(y[i], (*x)[i], 1e-9 * std::max(1.0, std::abs((*x)[i])))
                << "column " << ra.schema()[c].name << " row " << i;
        }
        continue;
      }
      EXPECT_TRUE(a.columns[c] == b.columns[c]) << "column " << ra.schema()[c].name;
      continue;
    }
    const auto& with = a.values<std::int32_t>(c);
    const auto& without = b.values<std::int32_t>(c);
    ASSERT_EQ(with.size(), without.size());
    for (std::size_t i = 0; i < with.size(); ++i) {
      EXPECT_EQ(without[i], with[i] > 0 ? -1 : 0) << "row " << i;  // 0: nothing to count
      counted += with[i] > 0;
    }
  }
  EXPECT_GT(counted, 0);
}

TEST(StudyRunner, FileSchemaIsTheStudySchema) {
  ScratchDir dir;
  const std::string study = write_study(dir, 10);
  const StudySpec spec = load_study_spec(study);
  run_in_process(spec, dir.file("out.parquet"), 2, 64);
  ParquetReader reader(dir.file("out.parquet"));
  const TableSchema expected = study_schema(spec);
  ASSERT_EQ(reader.schema().size(), expected.size());
  for (std::size_t c = 0; c < expected.size(); ++c) {
    EXPECT_EQ(reader.schema()[c].name, expected[c].name);
    EXPECT_EQ(reader.schema()[c].type, expected[c].type);
    EXPECT_EQ(reader.schema()[c].unit, expected[c].unit);
  }
  const std::vector<std::string> some = {
      "sample",  "grid_point", "grid_marker_sigma", "marker_sigma", "mu_thumb",     "mass_D1_g",
      "thumb_x", "middle_nz",  "force_closure",     "q_eps",        "q_eps_signed", "n_facets",
      "q_w_D1",  "q_w_D4",     "q_w_light",         "q_w_R2",       "sites_R2",     "status"};
  for (const std::string& name : some) {
    EXPECT_TRUE(std::any_of(expected.begin(), expected.end(), [&](const ColumnSpec& c) {
      return c.name == name;
    })) << name;
  }
  const std::vector<KeyValue>& kv = reader.key_value_metadata();
  const auto value_of = [&](const std::string& key) {
    for (const KeyValue& e : kv) {
      if (e.key == key) return e.value;
    }
    return std::string("<absent>");
  };
  EXPECT_EQ(value_of("gwsweep.study_toml"), study_text(10));
  EXPECT_EQ(value_of("gwsweep.study_file"), fs::absolute(study).lexically_normal().string());
  EXPECT_EQ(value_of("gwsweep.seed"), "5");
  EXPECT_NE(value_of("gwsweep.version"), "<absent>");
}

TEST(StudyRunner, DuckDbReadsTheEngineValues) {
  GWSWEEP_REQUIRE_DUCKDB();
  ScratchDir dir;
  const StudySpec spec = load_study_spec(write_study(dir, 150));
  const std::string out = dir.file("out.parquet");
  run_in_process(spec, out, 2, 100);
  const test::JsonValue read = test::read_with_duckdb(out);
  const TableSchema schema = study_schema(spec);
  ASSERT_EQ(read["describe"].size(), schema.size());
  for (std::size_t c = 0; c < schema.size(); ++c) {
    EXPECT_EQ(read["describe"][c]["column_name"].as_string(), schema[c].name);
  }
  EXPECT_EQ(read["row_count"].as_int64(), 300);
  const auto column = [&](const std::string& name) {
    for (std::size_t c = 0; c < schema.size(); ++c) {
      if (schema[c].name == name) return c;
    }
    throw std::out_of_range(name);
  };
  // Recompute a few samples directly: draw, then a fresh GraspEvaluator with the drawn loads.
  for (std::uint64_t s : {0ull, 17ull, 151ull, 299ull}) {
    DrawnSample drawn;
    draw_sample(spec, s, drawn);
    GraspEvaluator evaluator(spec.eval, drawn.disturbances);
    std::vector<double> q_w(drawn.disturbances.size());
    const QualityResult q = evaluator.evaluate(drawn.contacts, q_w);
    const test::JsonValue& row = read["rows"][s];
    EXPECT_EQ(row[column("sample")].as_int64(), static_cast<std::int64_t>(s));
    EXPECT_EQ(row[column("grid_point")].as_int64(), s < 150 ? 0 : 1);
    EXPECT_EQ(row[column("marker_sigma")].as_double(), s < 150 ? 0.0 : 2.0);
    EXPECT_EQ(row[column("mu_thumb")].as_double(), drawn.mu[0]);
    EXPECT_EQ(row[column("mu_middle")].as_double(), drawn.mu[2]);
    EXPECT_EQ(row[column("index_y")].as_double(), drawn.contacts[1].point.y());
    EXPECT_EQ(row[column("mass_light_g")].as_double(), drawn.masses_g[2]);
    EXPECT_EQ(row[column("force_closure")].boolean, q.force_closure);
    EXPECT_EQ(row[column("q_eps")].as_double(), q.q_eps);
    EXPECT_EQ(row[column("q_eps_signed")].as_double(), q.q_eps_signed);
    EXPECT_EQ(row[column("n_facets")].as_int64(), q.n_facets);
    EXPECT_EQ(row[column("q_w_D1")].as_double(), q_w[0]);
    EXPECT_EQ(row[column("q_w_D4")].as_double(), q_w[1]);
    EXPECT_EQ(row[column("q_w_light")].as_double(), q_w[2]);
    EXPECT_EQ(row[column("q_w_R2")].as_double(), q_w[3]);
    ASSERT_EQ(drawn.bins[3].size(), 2u);
    EXPECT_EQ(row[column("sites_R2")].as_string(),
              "bin" + std::to_string(drawn.bins[3][0]) + "+bin" + std::to_string(drawn.bins[3][1]));
    EXPECT_EQ(row[column("status")].as_string(), "ok");
  }
}

// A study long enough (about 2 s on one thread) that a child can be stopped part way.
constexpr std::uint64_t kLongSamplesPerPoint = 6000;
constexpr std::uint64_t kLongRowGroup = 500;

TEST(StudyRunner, KillNineThenResumeGivesTheUninterruptedFile) {
  ScratchDir dir;
  const std::string study = write_study(dir, kLongSamplesPerPoint);
  const StudySpec spec = load_study_spec(study);
  run_in_process(spec, dir.file("reference.parquet"), 2, kLongRowGroup);

  const std::string out = dir.file("killed.parquet");
  const pid_t child = spawn_gwsweep({"run", study, "--out", out, "--threads", "1", "--quiet",
                                     "--row-group-rows", std::to_string(kLongRowGroup)},
                                    dir.file("child.log"));
  ASSERT_TRUE(wait_for_file(checkpoint_path_for(out), child)) << file_bytes(dir.file("child.log"));
  // Nothing under the final name while the run is going.
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::exists(PartialFile::partial_path_for(out)));
  ::kill(child, SIGKILL);
  const int status = wait_exit(child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  ASSERT_FALSE(fs::exists(out)) << "the child finished before it was killed";

  const RunOutcome resumed = run_in_process(spec, out, 2, kLongRowGroup, /*resume=*/true);
  EXPECT_TRUE(resumed.completed);
  EXPECT_GT(resumed.resumed_from, 0u);
  EXPECT_LT(resumed.resumed_from, spec.total_samples());
  EXPECT_EQ(resumed.resumed_from % kLongRowGroup, 0u);
  expect_same_data(dir.file("reference.parquet"), out);
  EXPECT_EQ(file_bytes(dir.file("reference.parquet")), file_bytes(out));
  EXPECT_FALSE(fs::exists(PartialFile::partial_path_for(out)));
  EXPECT_FALSE(fs::exists(checkpoint_path_for(out)));
}

TEST(StudyRunner, SigintLeavesAResumablePartialAndNoFinalFile) {
  ScratchDir dir;
  const std::string study = write_study(dir, kLongSamplesPerPoint);
  const StudySpec spec = load_study_spec(study);
  run_in_process(spec, dir.file("reference.parquet"), 2, kLongRowGroup);

  const std::string out = dir.file("stopped.parquet");
  const std::vector<std::string> args = {"run",
                                         study,
                                         "--out",
                                         out,
                                         "--threads",
                                         "1",
                                         "--quiet",
                                         "--row-group-rows",
                                         std::to_string(kLongRowGroup)};
  const pid_t child = spawn_gwsweep(args, dir.file("child.log"));
  ASSERT_TRUE(wait_for_file(checkpoint_path_for(out), child));
  ::kill(child, SIGINT);
  const int status = wait_exit(child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child should stop cleanly on SIGINT";
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string log = file_bytes(dir.file("child.log"));
  EXPECT_NE(log.find("gwsweep: error: interrupted after "), std::string::npos) << log;
  EXPECT_NE(log.find("--resume"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::exists(PartialFile::partial_path_for(out)));
  EXPECT_TRUE(fs::exists(checkpoint_path_for(out)));

  // A different study (another seed) must not continue this file, and must leave it alone.
  const StudySpec other =
      load_study_spec(write_study(dir, kLongSamplesPerPoint, 6, "other_study.toml"));
  try {
    run_in_process(other, out, 2, kLongRowGroup, /*resume=*/true);
    ADD_FAILURE() << "resume accepted a different study";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("different study"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(PartialFile::partial_path_for(out)));

  // A torn tail after the checkpoint (what a crash mid-row-group leaves) is cut off on resume.
  std::ofstream(PartialFile::partial_path_for(out), std::ios::app | std::ios::binary)
      << "half a row group";
  // The program itself resumes it, to the uninterrupted file.
  std::vector<std::string> resume_args = args;
  resume_args.push_back("--resume");
  EXPECT_EQ(wait_exit(spawn_gwsweep(resume_args, dir.file("resume.log"))), 0)
      << file_bytes(dir.file("resume.log"));
  EXPECT_EQ(file_bytes(dir.file("reference.parquet")), file_bytes(out));
  EXPECT_FALSE(fs::exists(PartialFile::partial_path_for(out)));
}

// Without a terminal on stderr there is no progress line: a complete run prints nothing at all.
TEST(StudyRunner, ProgramIsSilentWithoutATerminal) {
  ScratchDir dir;
  const std::string study = write_study(dir, 50);
  const std::string out = dir.file("quiet.parquet");
  EXPECT_EQ(wait_exit(spawn_gwsweep({"run", study, "--out", out}, dir.file("log"))), 0);
  EXPECT_EQ(file_bytes(dir.file("log")), "");
  EXPECT_EQ(ParquetReader(out).num_rows(), 100u);
  // A bad option value is a usage error (status 2) naming the option.
  EXPECT_EQ(
      WEXITSTATUS(wait_exit(spawn_gwsweep({"run", study, "--threads", "0"}, dir.file("log")))), 2);
  EXPECT_NE(file_bytes(dir.file("log")).find("--threads"), std::string::npos);
  // A bad study file is a data error (status 1) in one line naming the key.
  std::ofstream(dir.file("bad.toml")) << "seed = 1\nsampels_per_point = 3\n";
  EXPECT_EQ(WEXITSTATUS(wait_exit(spawn_gwsweep({"run", dir.file("bad.toml")}, dir.file("log")))),
            1);
  EXPECT_EQ(file_bytes(dir.file("log")),
            "gwsweep: error: " + dir.file("bad.toml") +
                ":2: field 'sampels_per_point': unknown key (expected one of: seed, object, "
                "samples_per_point, contact, space, grasp, disturbances, perturb, sweep, output, "
                "metrics, analysis)\n");
}

// --resume with nothing there (never run, or killed before anything was written) is a run from
// sample 0.
TEST(StudyRunner, ResumeWithNothingThereRunsFromTheStart) {
  ScratchDir dir;
  const StudySpec spec = load_study_spec(write_study(dir, 10));
  run_in_process(spec, dir.file("reference.parquet"), 1, 8);
  const RunOutcome r = run_in_process(spec, dir.file("none.parquet"), 1, 8, /*resume=*/true);
  EXPECT_TRUE(r.completed);
  EXPECT_FALSE(r.already_complete);
  EXPECT_EQ(r.resumed_from, 0u);
  EXPECT_EQ(file_bytes(dir.file("reference.parquet")), file_bytes(dir.file("none.parquet")));
}

// Killed (SIGKILL, by the test hook, at a chosen point rather than after a guessed time) before
// the first checkpoint, inside a row group, right after a checkpoint, and between a checkpoint's
// temporary file and its rename: each time --resume gives the uninterrupted file, and no
// temporary is left behind.
TEST(StudyRunner, ResumeFromAnyKillPointGivesTheUninterruptedFile) {
  ScratchDir dir;
  constexpr std::uint64_t kRowGroup = 16;
  const std::string study = write_study(dir, 40);  // 2 grid points: 80 samples, 5 row groups
  const StudySpec spec = load_study_spec(study);
  run_in_process(spec, dir.file("reference.parquet"), 1, kRowGroup);
  const std::string reference = file_bytes(dir.file("reference.parquet"));
  const std::vector<std::pair<std::string, std::string>> kill_points = {
      {"GWSWEEP_TEST_KILL_AFTER_ROWS", "1"},   {"GWSWEEP_TEST_KILL_AFTER_ROWS", "15"},
      {"GWSWEEP_TEST_KILL_AFTER_ROWS", "16"},  {"GWSWEEP_TEST_KILL_AFTER_ROWS", "17"},
      {"GWSWEEP_TEST_KILL_AFTER_ROWS", "79"},  {"GWSWEEP_TEST_KILL_IN_CHECKPOINT", "1"},
      {"GWSWEEP_TEST_KILL_IN_CHECKPOINT", "3"}};
  int case_number = 0;
  for (const auto& kill : kill_points) {
    SCOPED_TRACE(kill.first + "=" + kill.second);
    const std::string out = dir.file("killed" + std::to_string(case_number++) + ".parquet");
    const std::vector<std::string> args = {"run",
                                           study,
                                           "--out",
                                           out,
                                           "--threads",
                                           "1",
                                           "--quiet",
                                           "--row-group-rows",
                                           std::to_string(kRowGroup)};
    const int status = wait_exit(spawn_gwsweep(args, dir.file("child.log"), {kill}));
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << file_bytes(dir.file("child.log"));
    ASSERT_FALSE(fs::exists(out));
    ASSERT_TRUE(fs::exists(PartialFile::partial_path_for(out)));
    std::vector<std::string> resume = args;
    resume.push_back("--resume");
    EXPECT_EQ(wait_exit(spawn_gwsweep(resume, dir.file("resume.log"))), 0)
        << file_bytes(dir.file("resume.log"));
    EXPECT_EQ(file_bytes(out), reference);
    for (const auto& entry : fs::directory_iterator(dir.file("")))
      EXPECT_EQ(
          entry.path().filename().string().find(fs::path(out).filename().string() + ".partial"),
          std::string::npos)
          << "left behind: " << entry.path();
  }
}

TEST(StudyRunner, ResumeOfAFinishedFileSaysItIsComplete) {
  ScratchDir dir;
  const std::string study = write_study(dir, 10);
  const std::string out = dir.file("done.parquet");
  ASSERT_EQ(wait_exit(spawn_gwsweep({"run", study, "--out", out, "--quiet"}, dir.file("a.log"))),
            0);
  const std::string before = file_bytes(out);
  EXPECT_EQ(wait_exit(spawn_gwsweep({"run", study, "--out", out, "--quiet", "--resume"},
                                    dir.file("b.log"))),
            0);
  EXPECT_EQ(file_bytes(dir.file("b.log")), "gwsweep: " + out + " is complete: nothing to resume\n");
  EXPECT_EQ(file_bytes(out), before);
}

TEST(StudyRunner, ADifferentRowGroupSizeNamesBothValues) {
  ScratchDir dir;
  const std::string study = write_study(dir, 40);
  const std::string out = dir.file("k.parquet");
  const int status =
      wait_exit(spawn_gwsweep({"run", study, "--out", out, "--quiet", "--row-group-rows", "16"},
                              dir.file("a.log"), {{"GWSWEEP_TEST_KILL_AFTER_ROWS", "40"}}));
  ASSERT_TRUE(WIFSIGNALED(status));
  try {
    run_in_process(load_study_spec(study), out, 1, 32, /*resume=*/true);
    ADD_FAILURE() << "resumed with another row-group size";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(
        std::string(e.what()).find("--row-group-rows: it was written with 16, this run has 32"),
        std::string::npos)
        << e.what();
  }
}

// Runs `study` (80 samples) into `out` with row groups of 16, killed by the test hook once
// `rows` rows reached the writer: "79" leaves four checkpoints (four journal records), "17" one.
void run_killed_after_rows(const ScratchDir& dir, const std::string& study, const std::string& out,
                           const std::string& rows) {
  const std::vector<std::string> args = {
      "run", study, "--out", out, "--threads", "1", "--quiet", "--row-group-rows", "16"};
  const int status = wait_exit(
      spawn_gwsweep(args, dir.file("child.log"), {{"GWSWEEP_TEST_KILL_AFTER_ROWS", rows}}));
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << file_bytes(dir.file("child.log"));
}

// The journal's last record torn (cut short, damaged) or followed by half a record: resume takes
// the valid records before the damage and still writes the uninterrupted file.
TEST(StudyRunner, ResumeIgnoresATornJournalRecord) {
  ScratchDir dir;
  const std::string study = write_study(dir, 40);  // 80 samples
  const StudySpec spec = load_study_spec(study);
  run_in_process(spec, dir.file("reference.parquet"), 1, 16);
  const std::string reference = file_bytes(dir.file("reference.parquet"));
  for (int variant = 0; variant < 3; ++variant) {
    SCOPED_TRACE("variant " + std::to_string(variant));
    const std::string out = dir.file("torn" + std::to_string(variant) + ".parquet");
    run_killed_after_rows(dir, study, out, "79");
    const std::string journal = checkpoint_path_for(out);
    std::string bytes = file_bytes(journal);
    ASSERT_GT(bytes.size(), 100u);
    if (variant == 0) bytes.resize(bytes.size() - 5);  // the last record cut short
    if (variant == 1) bytes.back() = static_cast<char>(bytes.back() ^ 0x01);  // its CRC fails
    if (variant == 2) bytes += std::string("\x40\x00\x00\x00\x01\x02\x03\x04half", 12);
    std::ofstream(journal, std::ios::binary | std::ios::trunc) << bytes;
    const RunOutcome resumed = run_in_process(spec, out, 1, 16, /*resume=*/true);
    EXPECT_TRUE(resumed.completed);
    EXPECT_EQ(resumed.resumed_from, variant == 2 ? 64u : 48u);
    EXPECT_EQ(file_bytes(out), reference);
    EXPECT_FALSE(fs::exists(journal));
  }
}

// A checkpoint appends one record to the journal and rewrites nothing: the journal after four
// checkpoints begins with the journal after one. (The checkpoint file used to be rewritten
// whole, footer and all, at every row group.)
TEST(StudyRunner, CheckpointsAppendToTheJournal) {
  ScratchDir dir;
  const std::string study = write_study(dir, 40);
  run_killed_after_rows(dir, study, dir.file("one.parquet"), "17");
  run_killed_after_rows(dir, study, dir.file("four.parquet"), "79");
  const std::string one = file_bytes(checkpoint_path_for(dir.file("one.parquet")));
  const std::string four = file_bytes(checkpoint_path_for(dir.file("four.parquet")));
  ASSERT_FALSE(one.empty());
  ASSERT_GT(four.size(), one.size());
  EXPECT_EQ(four.compare(0, one.size(), one), 0) << "an earlier record was rewritten";
  const CheckpointJournalContents c =
      read_checkpoint_journal(checkpoint_path_for(dir.file("four.parquet")));
  EXPECT_EQ(c.row_groups.size(), 4u);
  EXPECT_EQ(c.ignored_bytes, 0u);
}

// A study with many disturbance sets gets chunks small enough that two chunks of records stay
// within kChunkMemoryBytes (with a thousand sets, 4096-sample chunks took 0.9 GB), while a
// usual study keeps kChunkSamples; the file is still the same on 1 and 2 threads.
TEST(StudyRunner, ManyDisturbancesGetSmallerChunks) {
  ScratchDir dir;
  const StudySpec usual = load_study_spec(write_study(dir, 10));
  EXPECT_EQ(chunk_samples_for(usual, study_schema(usual).size()), kChunkSamples);

  std::string text = study_text(20);
  for (int k = 0; k < 1000; ++k) {
    text += "[disturbances.extra.X" + std::to_string(k) + "]\nmasses = [{site = \"bin" +
            std::to_string(k % 6) + "\", mass_g = " + std::to_string(50 + k % 100) + "}]\n";
  }
  std::ofstream(dir.file("many.toml")) << text;
  const StudySpec many = load_study_spec(dir.file("many.toml"));
  ASSERT_EQ(many.disturbances.size(), 1004u);
  const std::uint64_t chunk = chunk_samples_for(many, study_schema(many).size());
  EXPECT_LT(chunk, kChunkSamples);
  EXPECT_GE(chunk, 16u);
  // Two chunks of records: each record holds at least a Disturbance and a Q_w per set.
  EXPECT_LE(2 * chunk * 1004 * (sizeof(Disturbance) + sizeof(double)), kChunkMemoryBytes);

  run_in_process(many, dir.file("one.parquet"), 1, 32);
  run_in_process(many, dir.file("two.parquet"), 2, 32);
  EXPECT_EQ(file_bytes(dir.file("one.parquet")), file_bytes(dir.file("two.parquet")));
  EXPECT_EQ(ParquetReader(dir.file("one.parquet")).num_rows(), 40u);
}

}  // namespace
}  // namespace gwsweep
