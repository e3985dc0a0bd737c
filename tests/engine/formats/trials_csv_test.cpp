// The trials CSV reader: a good file read back exactly, tolerated variations, the bundled example,
// every kind of bad input giving one line that names the file, the line and the column, the size
// limits, and require_factor_values.

#include "engine/formats/trials_csv.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "engine/formats/input_error.hpp"
#include "tests/support/test_meshes.hpp"

namespace gwsweep {
namespace {

#define EXPECT_HAS(haystack, needle)                    \
  EXPECT_NE((haystack).find(needle), std::string::npos) \
      << "missing '" << (needle) << "' in: " << (haystack)

// The message of the InputError that reading `text` gives ("" if none), checked to be one line
// naming the file.
std::string read_error(const std::filesystem::path& dir, const std::string& text) {
  const auto path = testing::write_file(dir, "t.csv", text);
  try {
    read_trials_csv(path);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    return what;
  }
  return "";
}

const std::string kHeader = "trial,finger,mx,my,mz,subject,disturbance\n";

TEST(TrialsCsv, ReadsTrialsExactly) {
  const std::filesystem::path dir = testing::scratch_dir();
  const auto path = testing::write_file(dir, "t.csv",
                                        "# comment\n"
                                        "subject , trial,mx,my,mz,finger,disturbance\n"
                                        "S1,t2,1,2,3,thumb,D1\n"
                                        "S1 ,t2,-1.5e1,+2,0.25, index ,D1\r\n"
                                        "\n"
                                        "  # indented comment\n"
                                        "S2,t1,7,8,9,index,D4\n"
                                        "S2,t1,4,5,6,thumb,D4\n");
  const TrialsFile f = read_trials_csv(path);
  EXPECT_EQ(f.path, path);
  EXPECT_EQ(f.factor_names, (std::vector<std::string>{"subject", "disturbance"}));
  EXPECT_EQ(f.fingers, (std::vector<std::string>{"thumb", "index"}));
  ASSERT_EQ(f.trials.size(), 2u);

  const TrialRecord& a = f.trials[0];
  EXPECT_EQ(a.id, "t2");
  EXPECT_EQ(a.first_line, 3);
  EXPECT_EQ(a.factors, (std::vector<std::string>{"S1", "D1"}));
  ASSERT_EQ(a.fingers.size(), 2u);
  EXPECT_EQ(a.fingers[0].finger, "thumb");
  EXPECT_EQ(a.fingers[0].marker, Vec3(1, 2, 3));
  EXPECT_EQ(a.fingers[0].line, 3);
  EXPECT_EQ(a.fingers[1].finger, "index");
  EXPECT_EQ(a.fingers[1].marker, Vec3(-15, 2, 0.25));
  EXPECT_EQ(a.fingers[1].line, 4);

  // File order index, thumb; read back in the first trial's order thumb, index.
  const TrialRecord& b = f.trials[1];
  EXPECT_EQ(b.id, "t1");
  EXPECT_EQ(b.first_line, 7);
  EXPECT_EQ(b.factors, (std::vector<std::string>{"S2", "D4"}));
  ASSERT_EQ(b.fingers.size(), 2u);
  EXPECT_EQ(b.fingers[0].finger, "thumb");
  EXPECT_EQ(b.fingers[0].marker, Vec3(4, 5, 6));
  EXPECT_EQ(b.fingers[0].line, 8);
  EXPECT_EQ(b.fingers[1].finger, "index");
  EXPECT_EQ(b.fingers[1].marker, Vec3(7, 8, 9));
  EXPECT_EQ(b.fingers[1].line, 7);

  EXPECT_EQ(f.factor_index("subject"), 0);
  EXPECT_EQ(f.factor_index("disturbance"), 1);
  EXPECT_EQ(f.factor_index("trial"), -1);
  EXPECT_EQ(f.factor_index("Subject"), -1);
}

TEST(TrialsCsv, FactorsAreTextAsWritten) {
  const std::filesystem::path dir = testing::scratch_dir();
  const TrialsFile f = read_trials_csv(testing::write_file(
      dir, "t.csv", "trial,finger,mx,my,mz,block,label\n7,thumb,0,0,0, 01 ,a b\n"));
  EXPECT_EQ(f.trials.at(0).id, "7");
  EXPECT_EQ(f.trials.at(0).factors, (std::vector<std::string>{"01", "a b"}));
}

TEST(TrialsCsv, NoFactorsAndByteOrderMark) {
  const std::filesystem::path dir = testing::scratch_dir();
  const TrialsFile f = read_trials_csv(testing::write_file(
      dir, "t.csv", "\xEF\xBB\xBF# bom, then a comment\r\nmz,my,mx,finger,trial\r\n3,2,1,f,t\r\n"));
  EXPECT_TRUE(f.factor_names.empty());
  ASSERT_EQ(f.trials.size(), 1u);
  EXPECT_TRUE(f.trials[0].factors.empty());
  EXPECT_EQ(f.trials[0].fingers.at(0).marker, Vec3(1, 2, 3));
  EXPECT_EQ(f.trials[0].fingers.at(0).line, 3);
}

TEST(TrialsCsv, BundledExampleReads) {
  const TrialsFile f = read_trials_csv(testing::source_path("examples/trials/tiny_trials.csv"));
  EXPECT_EQ(f.factor_names, (std::vector<std::string>{"subject", "condition", "block",
                                                      "position_in_block", "disturbance"}));
  EXPECT_EQ(f.fingers, (std::vector<std::string>{"thumb", "index", "middle"}));
  ASSERT_EQ(f.trials.size(), 8u);
  int per_subject[2] = {0, 0};
  for (const TrialRecord& t : f.trials) {
    ASSERT_EQ(t.fingers.size(), 3u) << t.id;
    ASSERT_EQ(t.factors.size(), 5u) << t.id;
    if (t.factors[0] == "S01") ++per_subject[0];
    if (t.factors[0] == "S02") ++per_subject[1];
    for (const TrialFinger& finger : t.fingers) {
      // 4 mm outside the sphere of radius 40 about the origin, a little below the equator.
      EXPECT_NEAR(finger.marker.norm(), 44.0, 0.01) << t.id << " " << finger.finger;
      EXPECT_LT(finger.marker.z(), 0.0) << t.id << " " << finger.finger;
      EXPECT_GT(finger.marker.z(), -15.0) << t.id << " " << finger.finger;
    }
  }
  EXPECT_EQ(per_subject[0], 4);
  EXPECT_EQ(per_subject[1], 4);
  EXPECT_EQ(f.trials[0].id, "S01_01");
  EXPECT_EQ(f.trials[0].first_line, 10);
  // The disturbance names are the reference apparatus's disturbance sets.
  EXPECT_NO_THROW(require_factor_values(f, "disturbance", {"D1", "D2", "D3", "D4"}));
}

TEST(TrialsCsv, BadInput) {
  const std::filesystem::path dir = testing::scratch_dir();
  const std::string h = kHeader;
  const std::string r = "t1,thumb,1,2,3,S1,D1\n";
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {"", "t.csv: empty file: no header"},
      {"# only a comment\n\n", "t.csv: empty file: no header"},
      {"# c\n" + h + "# c\n", "t.csv:2: no trial rows after the header"},
      {"trial,finger,mx,my,subject\nt,f,1,2,S\n",
       "t.csv:1: field 'mz': required column missing from the header"},
      {"trial,finger,mx,my,mz,mx\n", "t.csv:1: field 'mx': duplicate column"},
      {"trial,finger,mx,my,mz,subject,subject\n", "t.csv:1: field 'subject': duplicate column"},
      {"trial,finger,mx,my,mz,subject,Subject\n",
       "t.csv:1: field 'Subject': duplicate column: differs only in case from 'subject'"},
      {"trial,finger,mx,my,mz,,subject\n", "t.csv:1: column 6 of the header has no name"},
      {"trial,finger,mx,my,mz,sub ject\n",
       "t.csv:1: field 'sub ject': bad column name: only letters, digits and '_' are allowed"},
      {"trial,finger,mx,my,mz,sub-ject\n", "t.csv:1: field 'sub-ject': bad column name"},
      {"Trial,finger,mx,my,mz\n",
       "t.csv:1: field 'Trial': differs only in case from the required column 'trial'"},
      {"trial,finger,mx,my,mz,status\n",
       "t.csv:1: field 'status': reserved factor name: the output already has a column 'status'"},
      {"trial,finger,mx,my,mz,Q_EPS\n",
       "t.csv:1: field 'Q_EPS': reserved factor name: the output already has a column 'q_eps'"},
      {"trial,finger,mx,my,mz,Trial\n",
       "t.csv:1: field 'Trial': duplicate column: differs only in case from 'trial'"},
      {"trial,Finger,mx,my,mz\n",
       "t.csv:1: field 'Finger': differs only in case from the required column 'finger'"},
      {"trial,finger,mx,my,mz,sample\n", "t.csv:1: field 'sample': reserved factor name"},
      {"trial,finger,mx,my,mz,grid_point\n", "t.csv:1: field 'grid_point': reserved factor name"},
      {"trial,finger,mx,my,mz,q_w_applied\n", "t.csv:1: field 'q_w_applied': reserved factor name"},
      {"trial,finger,mx,my,mz,q_w_D1\n",
       "t.csv:1: field 'q_w_D1': reserved factor name: output columns starting with 'q_w_' are "
       "taken"},
      {"trial,finger,mx,my,mz,grid_mu\n",
       "t.csv:1: field 'grid_mu': reserved factor name: output columns starting with 'grid_'"},
      {"trial,finger,mx,my,mz,mu_thumb\n", "t.csv:1: field 'mu_thumb': reserved factor name"},
      {"trial,finger,mx,my,mz,contact_x\n", "t.csv:1: field 'contact_x': reserved factor name"},
      {"trial,finger,mx,my,mz,normal_x\n", "t.csv:1: field 'normal_x': reserved factor name"},
      {"trial,finger,mx,my,mz,Marker_x\n",
       "t.csv:1: field 'Marker_x': reserved factor name: output columns starting with 'marker_'"},
      {"trial,finger,\"mx\",my,mz\n", "t.csv:1: quoted fields are not supported"},
      {h + "t1,thumb,1,2,3,S1\n",
       "t.csv:2: field 'disturbance': missing (row has 6 fields, header has 7)"},
      {h + "t1,thumb\n", "t.csv:2: field 'mx': missing (row has 2 fields, header has 7)"},
      {h + "t1,thumb,1,2,3,S1,D1,x\n", "t.csv:2: row has 8 fields, header has 7"},
      {h + ",thumb,1,2,3,S1,D1\n", "t.csv:2: field 'trial': empty"},
      {h + "t1, ,1,2,3,S1,D1\n", "t.csv:2: field 'finger': empty"},
      {h + "t1,thumb,1,2,3,,D1\n", "t.csv:2: field 'subject': empty"},
      {h + "t1,thumb,1,2,3,S1,\t\n", "t.csv:2: field 'disturbance': empty"},
      {h + "t1,thumb,1,abc,3,S1,D1\n", "t.csv:2: field 'my': 'abc' is not a number"},
      {h + "t1,thumb,1,2,3x,S1,D1\n", "t.csv:2: field 'mz': '3x' is not a number"},
      {h + "t1,thumb,nan,2,3,S1,D1\n", "t.csv:2: field 'mx': 'nan' is not finite"},
      {h + "t1,thumb,1,-inf,3,S1,D1\n", "t.csv:2: field 'my': '-inf' is not finite"},
      {h + "t1,thumb,1,1e999,3,S1,D1\n",
       "t.csv:2: field 'my': '1e999' is out of the range of a double"},
      {h + "t1,thumb,1,,3,S1,D1\n", "t.csv:2: field 'my': empty value, expected a number"},
      {h + "t1,thumb,1,2,3,\"S1\",D1\n", "t.csv:2: quoted fields are not supported"},
      {h + r + "t2,thumb,1,2,3,S1,D1\nt1,index,1,2,3,S1,D1\n",
       "t.csv:4: field 'trial': rows of trial 't1' are not contiguous (it started at line 2)"},
      {h + r + "t1,thumb,1,2,4,S1,D1\n",
       "t.csv:3: field 'finger': finger 'thumb' appears twice in trial 't1' (first at line 2)"},
      {h + r + "t1,index,1,2,3,S1,D1\nt2,thumb,1,2,3,S1,D1\nt3,thumb,1,2,3,S1,D1\n",
       "t.csv:4: field 'finger': trial 't2' lacks finger 'index', which the first trial 't1' has"},
      {h + r + "t1,index,1,2,3,S1,D1\nt2,thumb,1,2,3,S1,D1\n",
       "t.csv:4: field 'finger': trial 't2' lacks finger 'index', which the first trial 't1' has"},
      {h + r + "t2,thumb,1,2,3,S1,D1\nt2,ring,1,2,3,S1,D1\n",
       "t.csv:4: field 'finger': trial 't2' has finger 'ring', which the first trial 't1' "
       "(fingers thumb) lacks"},
      {h + r + "t1,index,1,2,3,S2,D1\n",
       "t.csv:3: field 'subject': changes within trial 't1': 'S1' at line 2, 'S2' here"},
      {h + r + "t1,index,1,2,3,S1,D2\n",
       "t.csv:3: field 'disturbance': changes within trial 't1': 'D1' at line 2, 'D2' here"},
  };
  for (const Case& c : cases) EXPECT_HAS(read_error(dir, c.text), c.expected);

  try {
    read_trials_csv(dir / "absent.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_HAS(std::string(e.what()), "absent.csv: cannot open trials file");
  }
}

TEST(TrialsCsv, ErrorsCarryFileLineAndField) {
  const std::filesystem::path dir = testing::scratch_dir();
  const auto path = testing::write_file(dir, "t.csv", kHeader + "\nt1,thumb,1,x,3,S1,D1\n");
  try {
    read_trials_csv(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "my");
    EXPECT_EQ(std::string(e.what()), path.string() + ":3: field 'my': 'x' is not a number");
  }
}

TEST(TrialsCsv, EchoedTextIsCutAndCleaned) {
  const std::filesystem::path dir = testing::scratch_dir();
  const std::string long_id = std::string(70, 'a') + "\x01";
  const std::string id_with_control = "t\x01\x7f";
  // A long id: cut to 60 characters and marked with "..." and its length.
  EXPECT_HAS(read_error(dir, kHeader + long_id + ",thumb,1,2,3,S1,D1\nt2,thumb,1,2,3,S1,D1\n" +
                                 long_id + ",index,1,2,3,S1,D1\n"),
             "t.csv:4: field 'trial': rows of trial '" + std::string(60, 'a') +
                 "...' (71 bytes) are not contiguous");
  // Control bytes shown as \xNN.
  EXPECT_HAS(read_error(dir, kHeader + id_with_control + ",thumb,1,2,3,S1,D1\n" + id_with_control +
                                 ",thumb,1,2,3,S1,D1\n"),
             "t.csv:3: field 'finger': finger 'thumb' appears twice in trial 't\\x01\\x7F'");
  // A long column name in the field part is cut too.
  const std::string long_name = "f" + std::string(80, 'x');
  EXPECT_HAS(read_error(dir, "trial,finger,mx,my,mz," + long_name + "," + long_name + "\n"),
             "t.csv:1: field 'f" + std::string(59, 'x') + "...' (81 bytes): duplicate column");
  // A long factor value in a message.
  EXPECT_HAS(read_error(dir, kHeader + "t1,thumb,1,2,3," + std::string(65, 's') +
                                 ",D1\nt1,index,1,2,3,S1,D1\n"),
             "t.csv:3: field 'subject': changes within trial 't1': '" + std::string(60, 's') +
                 "...' (65 bytes) at line 2, 'S1' here");
  // A bad column name with a control byte.
  EXPECT_HAS(read_error(dir, "trial,finger,mx,my,mz,a\x02z\n"),
             "t.csv:1: field 'a\\x02z': bad column name");
}

TEST(TrialsCsv, Limits) {
  const std::filesystem::path dir = testing::scratch_dir();
  // Columns: 64 are fine, 65 are not.
  std::string header = "trial,finger,mx,my,mz";
  std::string row = "t,f,0,0,0";
  for (int i = 0; i < 59; ++i) {
    header += ",c" + std::to_string(i);
    row += ",v";
  }
  const TrialsFile wide =
      read_trials_csv(testing::write_file(dir, "t.csv", header + "\n" + row + "\n"));
  EXPECT_EQ(wide.factor_names.size(), 59u);
  EXPECT_HAS(read_error(dir, header + ",c59\n" + row + ",v\n"),
             "t.csv:1: header has 65 columns, at most 64 are allowed");

  // Fields: 256 bytes are fine, 257 are not.
  const std::string f256(256, 'f');
  const TrialsFile long_field =
      read_trials_csv(testing::write_file(dir, "t.csv", kHeader + "t1," + f256 + ",1,2,3,S1,D1\n"));
  EXPECT_EQ(long_field.fingers.at(0), f256);
  EXPECT_HAS(read_error(dir, kHeader + "t1,thumb,1,2,3," + f256 + "s,D1\n"),
             "t.csv:2: field 'subject': longer than 256 bytes (257)");
  EXPECT_HAS(read_error(dir, kHeader + "t1,thumb,1,2," + std::string(300, '1') + ",S1,D1\n"),
             "t.csv:2: field 'mz': longer than 256 bytes (300)");
  EXPECT_HAS(read_error(dir, "trial,finger,mx,my,mz," + std::string(257, 'n') + "\n"),
             "t.csv:1: field '" + std::string(60, 'n') +
                 "...' (257 bytes): column name longer than 256 bytes");

  // Fingers: 16 per trial are fine, a 17th is not.
  std::string fingers = kHeader;
  for (int i = 0; i < 16; ++i) fingers += "t1,f" + std::to_string(i) + ",1,2,3,S1,D1\n";
  EXPECT_EQ(read_trials_csv(testing::write_file(dir, "t.csv", fingers)).fingers.size(), 16u);
  EXPECT_HAS(read_error(dir, fingers + "t1,f16,1,2,3,S1,D1\n"),
             "t.csv:18: field 'finger': trial 't1' has more than 16 fingers");

  // Lines: a data line over 64 KiB is refused without being kept whole; a long comment is skipped.
  const std::string padding(kMaxTrialLineBytes + 1, ' ');
  EXPECT_HAS(read_error(dir, kHeader + "t1,thumb,1,2,3,S1,D1" + padding + "\n"),
             "t.csv:2: line longer than 65536 bytes");
  EXPECT_HAS(read_error(dir, kHeader + padding + "\n" + "t1,thumb,1,2,3,S1,D1\n"),
             "t.csv:2: line longer than 65536 bytes");
  const TrialsFile commented = read_trials_csv(testing::write_file(
      dir, "t.csv", "# " + std::string(100000, 'c') + "\n" + kHeader + "t1,thumb,1,2,3,S1,D1\n"));
  EXPECT_EQ(commented.trials.at(0).first_line, 3);
  // Exactly the limit, with a CRLF ending, is fine.
  std::string exact = "t1,thumb,1,2,3,S1,D1";
  exact += std::string(kMaxTrialLineBytes - exact.size(), ' ');
  EXPECT_EQ(
      read_trials_csv(testing::write_file(dir, "t.csv", kHeader + exact + "\r\n")).trials.size(),
      1u);
}

TEST(TrialsCsv, RowLimit) {
  const std::filesystem::path dir = testing::scratch_dir();
  const auto path = dir / "t.csv";
  {
    std::ofstream out(path);
    out << "trial,finger,mx,my,mz\n";
    // 1,000,000 rows: trials of 16 fingers each.
    for (long i = 0; i < kMaxTrialRows; ++i) out << 't' << i / 16 << ",f" << i % 16 << ",0,0,0\n";
  }
  const TrialsFile full = read_trials_csv(path);
  EXPECT_EQ(full.trials.size(), static_cast<std::size_t>(kMaxTrialRows / 16));
  EXPECT_EQ(full.trials.back().fingers.back().line, kMaxTrialRows + 1);
  {
    std::ofstream out(path, std::ios::app);
    out << "# comments do not count\n"
        << "tx,f0,0,0,0\n";
  }
  try {
    read_trials_csv(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":1000003: more than 1000000 data rows");
  }
}

TEST(TrialsCsv, RequireFactorValues) {
  const std::filesystem::path dir = testing::scratch_dir();
  const auto path = testing::write_file(dir, "t.csv",
                                        kHeader +
                                            "t1,thumb,1,2,3,S1,D1\n"
                                            "t2,thumb,1,2,3,S1,D2\n"
                                            "\n"
                                            "t3,thumb,1,2,3,S2,D5\n");
  const TrialsFile f = read_trials_csv(path);
  EXPECT_NO_THROW(require_factor_values(f, "subject", {"S1", "S2"}));
  EXPECT_NO_THROW(require_factor_values(f, "disturbance", {"D5", "D2", "D1"}));

  try {
    require_factor_values(f, "disturbance", {"D1", "D2", "D3", "D4"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.field(), "disturbance");
    EXPECT_EQ(
        std::string(e.what()),
        path.string() + ":5: field 'disturbance': 'D5' of trial 't3' is not one of D1, D2, D3, D4");
  }
  try {
    require_factor_values(f, "subject", {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        path.string() + ":2: field 'subject': 'S1' of trial 't1' is not allowed (no value is)");
  }
  try {
    require_factor_values(f, "condition", {"a"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(std::string(e.what()),
              path.string() +
                  ": field 'condition': no such factor column (the factors are subject, "
                  "disturbance)");
  }
  const TrialsFile bare =
      read_trials_csv(testing::write_file(dir, "b.csv", "trial,finger,mx,my,mz\nt,f,0,0,0\n"));
  try {
    require_factor_values(bare, "disturbance", {"D1"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_HAS(std::string(e.what()),
               "b.csv: field 'disturbance': no such factor column (the file has no factor "
               "columns)");
  }
}

}  // namespace
}  // namespace gwsweep
