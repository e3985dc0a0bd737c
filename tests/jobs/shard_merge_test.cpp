// Shards and their merge: for 1, 2, 3, 7 and 12 shards (uneven sizes, empty shards), run in any
// order on different thread counts, the merge is the single run's file byte for byte; a killed
// shard resumes; every bad set of shards is refused naming the file.
#include "jobs/shard_merge.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/output_target.hpp"
#include "jobs/shard_set.hpp"
#include "jobs/study_runner.hpp"
#include "jobs/study_spec.hpp"
#include "parquet/parquet_reader.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/study_text.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;
using testing_support::file_bytes;

constexpr std::uint64_t kRowGroup = 16;  // 70 samples per point x 2 points: 9 row groups

class ShardMerge : public ::testing::Test {
 protected:
  std::string file(const std::string& name) const { return dir_.file(name).string(); }

  std::string write_study(std::uint64_t seed, const std::string& name) {
    std::ofstream(file(name)) << testing_support::rich_study_text(70, seed);
    return file(name);
  }

  // Runs the study (or one shard of it) in this process into `out`.
  static RunOutcome run(const StudySpec& spec, const std::string& out, int threads,
                        std::optional<ShardId> shard, std::uint64_t row_group_rows = kRowGroup) {
    RunOptions options;
    options.out = out;
    options.threads = threads;
    options.row_group_rows = row_group_rows;
    options.handle_signals = false;
    options.shard = shard;
    return run_study(spec, options);
  }

  // Writes shards 1..n of `spec` as "<prefix>K.parquet", the last first, threads alternating.
  std::vector<std::string> run_shards(const StudySpec& spec, std::uint64_t n,
                                      const std::string& prefix) {
    std::vector<std::string> paths(n);
    for (std::uint64_t k = n; k >= 1; --k) {
      paths[k - 1] = file(prefix + std::to_string(k) + ".parquet");
      const RunOutcome outcome =
          run(spec, paths[k - 1], 1 + static_cast<int>(k % 2), ShardId{k, n});
      EXPECT_TRUE(outcome.completed);
    }
    return paths;
  }

  std::string merge_error(const std::vector<std::string>& paths) {
    try {
      merge_shards(paths, regular_file_target(file("bad-merge.parquet")));
    } catch (const std::runtime_error& e) {
      EXPECT_FALSE(fs::exists(file("bad-merge.parquet")));
      EXPECT_FALSE(fs::exists(file("bad-merge.parquet.partial")));
      return e.what();
    }
    ADD_FAILURE() << "merged a bad set of shards";
    return "";
  }

  testing_support::TempDir dir_{"shards"};
};

TEST_F(ShardMerge, MergeOfAnySplitIsTheSingleRunByteForByte) {
  const StudySpec spec = load_study_spec(write_study(5, "study.toml"));
  ASSERT_TRUE(run(spec, file("single.parquet"), 2, std::nullopt).completed);
  const std::string single = file_bytes(file("single.parquet"));
  for (const std::uint64_t n : {1u, 2u, 3u, 7u, 12u}) {  // 12 > 9 row groups: empty shards
    SCOPED_TRACE(std::to_string(n) + " shards");
    const std::string prefix = std::string("n") + std::to_string(n) + "-";
    std::vector<std::string> paths = run_shards(spec, n, prefix);
    // Each shard is a complete result file of its own rows, its range in the metadata.
    std::uint64_t rows = 0;
    for (std::uint64_t k = 1; k <= n; ++k) {
      const ParquetReader reader(paths[k - 1]);
      const SampleRange range = shard_sample_range(140, kRowGroup, {k, n});
      EXPECT_EQ(reader.num_rows(), range.size());
      rows += reader.num_rows();
      const auto info = read_shard_info(reader.key_value_metadata(), paths[k - 1]);
      ASSERT_TRUE(info);
      EXPECT_EQ(info->range, range);
      if (range.size() > 0) {
        const RowBatch batch = ParquetReader(paths[k - 1]).read_all();
        EXPECT_EQ(batch.values<std::int64_t>(0).front(), static_cast<std::int64_t>(range.first));
      }
    }
    EXPECT_EQ(rows, 140u);
    std::reverse(paths.begin(), paths.end());  // any order
    const MergeOutcome merged =
        merge_shards(paths, regular_file_target(file(prefix + "merged.parquet")));
    EXPECT_EQ(merged.rows, 140u);
    EXPECT_EQ(merged.row_groups, 9u);
    EXPECT_EQ(file_bytes(file(prefix + "merged.parquet")), single);
  }
}

TEST_F(ShardMerge, AKilledShardResumesToTheSameMerge) {
  const std::string study = write_study(5, "study.toml");
  const StudySpec spec = load_study_spec(study);
  ASSERT_TRUE(run(spec, file("single.parquet"), 1, std::nullopt).completed);
  std::vector<std::string> paths = run_shards(spec, 3, "s");
  // Shard 2/3 (row groups 3..5, samples 48-96) again, killed by the test hook inside its second
  // row group, then resumed.
  fs::remove(paths[1]);
  const std::vector<std::string> args = {"run",
                                         study,
                                         "--out",
                                         paths[1],
                                         "--quiet",
                                         "--threads",
                                         "1",
                                         "--shard",
                                         "2/3",
                                         "--row-group-rows",
                                         std::to_string(kRowGroup)};
  const int status = testing_support::wait_exit(testing_support::spawn_gwsweep(
      args, file("child.log"), {{"GWSWEEP_TEST_KILL_AFTER_ROWS", "20"}}));
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << file_bytes(file("child.log"));
  ASSERT_FALSE(fs::exists(paths[1]));
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  EXPECT_EQ(testing_support::wait_exit(testing_support::spawn_gwsweep(resume, file("r.log"))), 0)
      << file_bytes(file("r.log"));
  // It continued from the checkpoint after the first row group (the kill came in the second).
  EXPECT_EQ(file_bytes(file("r.log")),
            "gwsweep: resumed " + paths[1] + " from its checkpoint at row 16 of 48\n");
  merge_shards(paths, regular_file_target(file("merged.parquet")));
  EXPECT_EQ(file_bytes(file("merged.parquet")), file_bytes(file("single.parquet")));
}

TEST_F(ShardMerge, ResumingAPartialShardAsAnotherShardIsRefused) {
  const std::string study = write_study(5, "study.toml");
  const std::string out = file("x.parquet");
  const int status = testing_support::wait_exit(testing_support::spawn_gwsweep(
      {"run", study, "--out", out, "--quiet", "--shard", "2/3", "--row-group-rows", "16"},
      file("child.log"), {{"GWSWEEP_TEST_KILL_AFTER_ROWS", "20"}}));
  ASSERT_TRUE(WIFSIGNALED(status));
  RunOptions options;
  options.out = out;
  options.threads = 1;
  options.row_group_rows = kRowGroup;
  options.handle_signals = false;
  options.resume = true;
  options.shard = ShardId{3, 3};
  try {
    run_study(load_study_spec(study), options);
    ADD_FAILURE() << "resumed shard 2/3 as shard 3/3";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("was written by a different study (it differs in "
                                         "gwsweep.shard)"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ShardMerge, EachBadSetOfShardsIsRefusedNamingTheFile) {
  const StudySpec spec = load_study_spec(write_study(5, "study.toml"));
  const std::vector<std::string> three = run_shards(spec, 3, "s");
  // Missing: shard 2/3.
  EXPECT_EQ(
      merge_error({three[0], three[2]}),
      "1 of 3 shards missing: 2/3 (samples 48-96) (the shards given start with " + three[0] + ")");
  // Repeated: shard 1/3 under another name.
  fs::copy_file(three[0], file("copy.parquet"));
  EXPECT_EQ(merge_error({three[0], three[1], three[2], file("copy.parquet")}),
            three[0] + " and " + file("copy.parquet") + " are both shard 1/3");
  // Foreign: shard 2/3 of the same study with another seed.
  const StudySpec other = load_study_spec(write_study(6, "other.toml"));
  ASSERT_TRUE(run(other, file("foreign.parquet"), 1, ShardId{2, 3}).completed);
  EXPECT_NE(merge_error({three[0], file("foreign.parquet"), three[2]})
                .find(file("foreign.parquet") + ": from another study than " + three[0] +
                      " (they differ in gwsweep.study_file)"),
            std::string::npos);
  // Another split.
  ASSERT_TRUE(run(spec, file("half.parquet"), 1, ShardId{1, 2}).completed);
  EXPECT_EQ(merge_error({three[0], file("half.parquet")}),
            file("half.parquet") + " is shard 1/2 but " + three[0] +
                " is shard 1/3: shards of different splits");
  // Another row-group size.
  ASSERT_TRUE(run(spec, file("big.parquet"), 1, ShardId{2, 3}, 32).completed);
  EXPECT_EQ(
      merge_error({three[0], file("big.parquet"), three[2]}),
      file("big.parquet") + " was written with --row-group-rows 32, " + three[0] + " with 16");
  // Not a shard at all: a whole run's file.
  ASSERT_TRUE(run(spec, file("whole.parquet"), 1, std::nullopt).completed);
  EXPECT_EQ(merge_error({file("whole.parquet")}),
            file("whole.parquet") +
                ": not a shard (its metadata has no gwsweep.shard): shards are written by gwsweep "
                "run --shard K/N");
  // Not a Parquet file.
  std::ofstream(file("junk.parquet")) << "not parquet at all, but long enough";
  EXPECT_NE(merge_error({file("junk.parquet")}).find(file("junk.parquet")), std::string::npos);
}

}  // namespace
}  // namespace gwsweep
