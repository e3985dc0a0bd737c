// The eval pipeline: blocks read while others are evaluated on all threads must give the table a
// serial loop gives, byte for byte, for any block size and thread count; the first bad line in
// file order is the error whatever block it falls in; exceptions inside the parallel region come
// out as exceptions (the first by position), never as std::terminate; and every printed number
// reads back to the very double that was computed.

#include "jobs/eval_pipeline.hpp"

#include <charconv>
#include <filesystem>
#include <limits>
#include <cstring>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/formats/input_error.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

constexpr unsigned kSeed = 20261217;
constexpr int kGrasps = 300;

// Random grasps of 2 to 4 contacts on a sphere of radius 40 (inward normals), some with a mu
// column value, as a grasps CSV.
std::string random_grasps_csv(int grasps) {
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_int_distribution<int> contacts(2, 4);
  std::uniform_real_distribution<double> mu(0.0, 1.0);
  std::ostringstream csv;
  csv.precision(17);
  csv << "grasp,x,y,z,nx,ny,nz,mu\n";
  for (int g = 0; g < grasps; ++g) {
    const int k = contacts(rng);
    for (int c = 0; c < k; ++c) {
      Vec3 u(gauss(rng), gauss(rng), gauss(rng));
      u.normalize();
      const Vec3 p = 40.0 * u;
      // Every third grasp has normals of length 2.5, which the readers normalise: the result
      // must not depend on where in memory either reader holds the normal (it once did, through
      // Eigen's stableNorm, in the sanitizer build).
      const Vec3 n = (g % 3 == 0 ? -2.5 : -1.0) * u;
      csv << "g" << g << ',' << p.x() << ',' << p.y() << ',' << p.z() << ',' << n.x() << ','
          << n.y() << ',' << n.z() << ',' << mu(rng) << '\n';
    }
  }
  return csv.str();
}

EvalPipelineModel tripod_model() {
  EvalPipelineModel model;
  model.eval.frame.torque_scale = 40.0;
  model.eval.space.kind = SpaceKind::projection;
  model.disturbances = {Disturbance{"0", Vec3(0, 0, -9.81), Vec3::Zero()},
                        Disturbance{"1", Vec3(0, 0, -9.81), Vec3(100, 0, 0)},
                        Disturbance{"2", Vec3(1, 2, 3), Vec3(-50, 20, 10)}};
  model.layout = indexed_layout(model.disturbances.size());
  return model;
}

// The table as a plain serial loop makes it: one evaluator, rows appended in file order.
std::string serial_table(const std::string& csv, const EvalPipelineModel& model) {
  std::istringstream in(csv);
  const std::vector<GraspRecord> grasps = parse_grasps_csv(in, "grasps.csv", 0.5);
  GraspEvaluator evaluator(model.eval, model.disturbances);
  std::string text = eval_table_header(model.layout);
  EvalRow row;
  for (const GraspRecord& grasp : grasps) {
    row.grasp = grasp.id;
    row.q_w.assign(model.disturbances.size(), 0.0);
    row.quality = evaluator.evaluate(grasp.contacts, row.q_w);
    append_eval_row(text, row, model.layout);
  }
  return text;
}

class EvalPipeline : public ::testing::Test {
 protected:
  const std::filesystem::path& dir() const { return temp_.path(); }
  testing_support::TempDir temp_{"eval_pipeline"};

  // The pipeline's table for `csv`, written to a file through a PartialFile and read back.
  std::string pipeline_table(const std::string& csv, const EvalPipelineModel& model,
                             EvalPipelineOptions options) {
    std::istringstream in(csv);
    GraspCsvReader reader(in, "grasps.csv", 0.5);
    const std::string path = (dir() / "table.csv").string();
    PartialFile out(regular_file_target(path));
    evaluate_grasps_csv(reader, model, out, options);
    out.commit();
    return testing_support::file_bytes(path);
  }
};

TEST_F(EvalPipeline, SameBytesAsASerialLoopForAnyBlockSizeAndThreadCount) {
  const std::string csv = random_grasps_csv(kGrasps);
  const EvalPipelineModel model = tripod_model();
  const std::string expected = serial_table(csv, model);
  ASSERT_GT(expected.size(), 1000u);
  for (const std::size_t block :
       {std::size_t{1}, std::size_t{7}, std::size_t{64}, std::size_t{4096}})
    for (const int threads : {1, 2, 3}) {
      EvalPipelineOptions options;
      options.block_grasps = block;
      options.threads = threads;
      EXPECT_EQ(pipeline_table(csv, model, options), expected)
          << "block " << block << ", threads " << threads;
    }
}

// Every number of the table reads back to the bits the evaluator computed (shortest digits lose
// nothing).
TEST_F(EvalPipeline, PrintedNumbersReadBackBitForBit) {
  const std::string csv = random_grasps_csv(kGrasps);
  const EvalPipelineModel model = tripod_model();
  const std::string table = pipeline_table(csv, model, {});
  std::istringstream in(csv);
  const std::vector<GraspRecord> grasps = parse_grasps_csv(in, "grasps.csv", 0.5);
  GraspEvaluator evaluator(model.eval, model.disturbances);
  std::istringstream lines(table);
  std::string line;
  std::getline(lines, line);  // header
  int compared = 0;
  for (const GraspRecord& grasp : grasps) {
    ASSERT_TRUE(std::getline(lines, line));
    std::vector<double> q_w(model.disturbances.size());
    const QualityResult quality = evaluator.evaluate(grasp.contacts, q_w);
    std::vector<double> expected = {quality.q_eps, quality.q_eps_signed};
    expected.insert(expected.end(), q_w.begin(), q_w.end());
    // Fields: grasp, force_closure, q_eps, q_eps_signed, n_facets, q_w_0..
    std::vector<std::string> fields;
    std::istringstream split(line);
    for (std::string f; std::getline(split, f, ',');) fields.push_back(f);
    ASSERT_EQ(fields.size(), 5 + q_w.size()) << line;
    std::vector<std::string> numbers = {fields[2], fields[3]};
    numbers.insert(numbers.end(), fields.begin() + 5, fields.end());
    for (std::size_t i = 0; i < numbers.size(); ++i) {
      if (numbers[i] == "inf") {
        EXPECT_EQ(expected[i], std::numeric_limits<double>::infinity());
        continue;
      }
      double back = 0.0;
      const auto [end, ec] =
          std::from_chars(numbers[i].data(), numbers[i].data() + numbers[i].size(), back);
      ASSERT_EQ(ec, std::errc()) << numbers[i];
      ASSERT_EQ(end, numbers[i].data() + numbers[i].size()) << numbers[i];
      EXPECT_EQ(std::memcmp(&back, &expected[i], sizeof back), 0) << numbers[i] << " in " << line;
      ++compared;
    }
  }
  EXPECT_GT(compared, kGrasps);
}

TEST_F(EvalPipeline, FirstBadLineInFileOrderIsTheErrorWhateverTheBlock) {
  std::string csv = random_grasps_csv(kGrasps);
  // Two bad rows far apart: the earlier one must be reported.
  std::vector<std::string> lines;
  std::istringstream in(csv);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const std::size_t early = lines.size() / 2, late = lines.size() - 3;
  lines[early] = "g_bad,1,abc,3,0,0,1,0.5";
  lines[late] = "g_late,1,2,3,0,0,0,0.5";  // a zero normal
  csv.clear();
  for (const std::string& l : lines) csv += l + "\n";
  for (const std::size_t block : {std::size_t{1}, std::size_t{5}, std::size_t{4096}})
    for (const int threads : {1, 2}) {
      EvalPipelineOptions options;
      options.block_grasps = block;
      options.threads = threads;
      try {
        pipeline_table(csv, tripod_model(), options);
        ADD_FAILURE() << "no error";
      } catch (const InputError& e) {
        EXPECT_EQ(e.line(), static_cast<int>(early + 1)) << e.what();
        EXPECT_EQ(e.field(), "y") << e.what();
      }
    }
}

TEST_F(EvalPipeline, ExceptionsInTheParallelLoopComeOutTheFirstByPosition) {
  const EvalPipelineModel model = tripod_model();
  const auto make_row = [](std::size_t i, GraspEvaluator&, EvalRow& row) {
    if (i == 50 || i == 100 || i == 777) throw std::runtime_error("row " + std::to_string(i));
    row.grasp = "r" + std::to_string(i);
    row.q_w.assign(3, 1.0);
  };
  for (const int threads : {1, 2, 4}) {
    const std::string path = (dir() / "rows.csv").string();
    PartialFile out(regular_file_target(path));
    EvalPipelineOptions options;
    options.threads = threads;
    try {
      evaluate_rows(1000, make_row, model, out, options);
      ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "row 50");
    }
    EXPECT_EQ(out.size(), 0u) << "an in-memory table is written only when complete";
  }
}

TEST_F(EvalPipeline, InMemoryRowsAreWrittenInIndexOrder) {
  const EvalPipelineModel model = tripod_model();
  const auto make_row = [](std::size_t i, GraspEvaluator&, EvalRow& row) {
    row.grasp = "r" + std::to_string(i);
    row.q_w.assign(3, static_cast<double>(i));
  };
  const std::string path = (dir() / "rows.csv").string();
  PartialFile out(regular_file_target(path));
  EvalPipelineOptions options;
  options.threads = 2;
  EXPECT_EQ(evaluate_rows(500, make_row, model, out, options), 500u);
  out.commit();
  std::istringstream lines(testing_support::file_bytes(path));
  std::string line;
  std::getline(lines, line);
  for (int i = 0; i < 500; ++i) {
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(line.substr(0, line.find(',')), "r" + std::to_string(i));
  }
  EXPECT_FALSE(std::getline(lines, line));
}

}  // namespace
}  // namespace gwsweep
