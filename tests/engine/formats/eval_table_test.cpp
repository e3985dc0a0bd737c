// The eval table writer: the schema (one list of columns), 17-digit numbers that read back
// exactly, inf for unresisted disturbances, and rows in input order.

#include "engine/formats/eval_table.hpp"

#include <cmath>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace gwsweep {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Fixed seed: the random-value test is reproducible.
constexpr unsigned kSeed = 20240611;
constexpr int kRandomValues = 2000;

EvalRow row(std::string grasp, bool closure, double q_eps, double q_eps_signed, int facets,
            std::vector<double> q_w) {
  EvalRow r;
  r.grasp = std::move(grasp);
  r.quality.force_closure = closure;
  r.quality.q_eps = q_eps;
  r.quality.q_eps_signed = q_eps_signed;
  r.quality.n_facets = facets;
  r.q_w = std::move(q_w);
  return r;
}

std::string table(const std::vector<EvalRow>& rows, std::size_t disturbances) {
  std::ostringstream out;
  write_eval_table(out, rows, disturbances);
  return out.str();
}

std::string printf_17g(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

TEST(EvalTable, ColumnsAreTheDocumentedSchema) {
  EXPECT_EQ(eval_table_columns(0), (std::vector<std::string>{"grasp", "force_closure", "q_eps",
                                                             "q_eps_signed", "n_facets"}));
  const auto columns = eval_table_columns(3);
  ASSERT_EQ(columns.size(), 8u);
  EXPECT_EQ(columns[5], "q_w_0");
  EXPECT_EQ(columns[7], "q_w_2");
}

TEST(EvalTable, HeaderIsTheColumnList) {
  for (std::size_t k : {0u, 1u, 4u}) {
    const std::string text = table({}, k);
    std::string expected;
    for (const std::string& c : eval_table_columns(k))
      expected += (expected.empty() ? "" : ",") + c;
    EXPECT_EQ(text, expected + "\n");
  }
}

TEST(EvalTable, WritesOneRowPerGraspInOrder) {
  const std::string text = table({row("b_first", true, 0.5, 0.5, 12, {1.0, kInf}),
                                  row("a_second", false, 0.0, -0.25, 0, {3.924, 0.0})},
                                 2);
  EXPECT_EQ(text,
            "grasp,force_closure,q_eps,q_eps_signed,n_facets,q_w_0,q_w_1\n"
            "b_first,1,0.5,0.5,12,1,inf\n"
            "a_second,0,0,-0.25,0,3.924,0\n");
}

TEST(EvalTable, PrintsTheShortestTextThatReadsBack) {
  EXPECT_EQ(format_metric(0.1), "0.1");
  EXPECT_EQ(format_metric(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_metric(-2.5e-300), "-2.5e-300");
  EXPECT_EQ(format_metric(1e22), "1e+22");
  EXPECT_EQ(format_metric(0.0), "0");
  EXPECT_EQ(format_metric(100.0), "100");
  EXPECT_EQ(format_metric(4.9406564584124654e-324), "5e-324");  // the smallest subnormal
  EXPECT_EQ(format_metric(1.7976931348623157e308), "1.7976931348623157e+308");
}

TEST(EvalTable, PrintsNonFiniteValuesByName) {
  EXPECT_EQ(format_metric(kInf), "inf");
  EXPECT_EQ(format_metric(-kInf), "-inf");
  EXPECT_EQ(format_metric(std::nan("")), "nan");
  EXPECT_EQ(format_metric(-std::nan("")), "nan");
}

// Random doubles over many magnitudes: the text reads back to the same bits, and is never longer
// than printf's %.17g (which also reads back exactly).
TEST(EvalTable, NumbersRoundTripBitForBit) {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < kRandomValues; ++i) {
    const double value = std::ldexp(mantissa(rng), exponent(rng));
    const std::string text = format_metric(value);
    EXPECT_LE(text.size(), printf_17g(value).size()) << text;
    const double back = std::strtod(text.c_str(), nullptr);
    EXPECT_EQ(std::memcmp(&back, &value, sizeof value), 0) << text;
  }
}

TEST(EvalTable, QuotesIdsThatWouldBreakTheCsv) {
  const std::string text =
      table({row("a,b", false, 0, 0, 0, {}), row("say \"hi\"", false, 0, 0, 0, {})}, 0);
  EXPECT_NE(text.find("\n\"a,b\",0,"), std::string::npos) << text;
  EXPECT_NE(text.find("\n\"say \"\"hi\"\"\",0,"), std::string::npos) << text;
}

TEST(EvalTable, RejectsRowsWithTheWrongNumberOfQw) {
  std::ostringstream out;
  const std::vector<EvalRow> rows = {row("ok", true, 1, 1, 4, {1.0}),
                                     row("bad", true, 1, 1, 4, {})};
  EXPECT_THROW(write_eval_table(out, rows, 1), std::invalid_argument);
  EXPECT_TRUE(out.str().empty()) << "nothing is written when a row is wrong";
}

// ---- Named Q_w columns and contact columns (grasps from markers) ------------------------------

EvalTableLayout marker_layout() {
  EvalTableLayout layout;
  layout.disturbance_labels = {"D1", "1"};
  layout.fingers = {"thumb", "index"};
  return layout;
}

EvalContact contact(Vec3 point, Vec3 normal, double distance) {
  return EvalContact{point, normal, distance};
}

TEST(EvalTable, LayoutColumnsAreMetricsThenQwThenSevenPerFinger) {
  EXPECT_EQ(eval_table_columns(indexed_layout(2)), eval_table_columns(2));
  const std::vector<std::string> columns = eval_table_columns(marker_layout());
  const std::vector<std::string> expected = {"grasp",
                                             "force_closure",
                                             "q_eps",
                                             "q_eps_signed",
                                             "n_facets",
                                             "q_w_D1",
                                             "q_w_1",
                                             "thumb_x",
                                             "thumb_y",
                                             "thumb_z",
                                             "thumb_nx",
                                             "thumb_ny",
                                             "thumb_nz",
                                             "thumb_marker_distance",
                                             "index_x",
                                             "index_y",
                                             "index_z",
                                             "index_nx",
                                             "index_ny",
                                             "index_nz",
                                             "index_marker_distance"};
  EXPECT_EQ(columns, expected);
}

TEST(EvalTable, WritesContactColumnsInFingerOrderWithoutNegativeZero) {
  EvalRow r = row("g", true, 0.5, 0.5, 12, {2.0, kInf});
  r.contacts = {contact(Vec3(-40, 0, 0), Vec3(1, -0.0, -0.0), 4),
                contact(Vec3(0.1, 40, 0), Vec3(0, -1, 0), 0.25)};
  std::ostringstream out;
  write_eval_table(out, std::vector<EvalRow>{r}, marker_layout());
  std::string header;
  for (const std::string& c : eval_table_columns(marker_layout()))
    header += (header.empty() ? "" : ",") + c;
  EXPECT_EQ(out.str(), header + "\n" +
                           "g,1,0.5,0.5,12,2,inf,-40,0,0,1,0,0,4,"
                           "0.1,40,0,0,-1,0,0.25\n");
}

TEST(EvalTable, FindsDuplicateColumns) {
  EXPECT_EQ(duplicate_eval_column(marker_layout()), std::nullopt);
  EvalTableLayout twice = marker_layout();
  twice.disturbance_labels.push_back("D1");
  EXPECT_EQ(duplicate_eval_column(twice), "q_w_D1");
  EvalTableLayout clash = marker_layout();
  clash.fingers.push_back("q_w_D1");  // q_w_D1_x etc.: no clash
  EXPECT_EQ(duplicate_eval_column(clash), std::nullopt);
  clash.fingers.push_back("thumb");
  EXPECT_EQ(duplicate_eval_column(clash), "thumb_x");
  std::ostringstream out;
  EXPECT_THROW(write_eval_table(out, std::vector<EvalRow>{}, twice), std::invalid_argument);
  EXPECT_TRUE(out.str().empty());
}

TEST(EvalTable, RejectsRowsWithTheWrongNumberOfContacts) {
  EvalRow r = row("g", true, 1, 1, 4, {1.0, 1.0});
  r.contacts = {contact(Vec3::Zero(), Vec3::UnitZ(), 0)};
  std::ostringstream out;
  EXPECT_THROW(write_eval_table(out, std::vector<EvalRow>{r}, marker_layout()),
               std::invalid_argument);
  EXPECT_TRUE(out.str().empty());
}

TEST(EvalTable, QuotesColumnNamesThatWouldBreakTheCsv) {
  EvalTableLayout layout;
  layout.disturbance_labels = {"a,b"};
  std::ostringstream out;
  write_eval_table(out, std::vector<EvalRow>{}, layout);
  EXPECT_EQ(out.str(), "grasp,force_closure,q_eps,q_eps_signed,n_facets,\"q_w_a,b\"\n");
}

}  // namespace
}  // namespace gwsweep
