// The marker CSV reader: a good file, tolerated variations, and every kind of bad input giving
// one line that names the file, the line and the field.

#include "engine/formats/marker_csv.hpp"

#include <gtest/gtest.h>

#include "engine/formats/input_error.hpp"
#include "tests/support/test_meshes.hpp"

namespace gwsweep {
namespace {

#define EXPECT_HAS(haystack, needle)                    \
  EXPECT_NE((haystack).find(needle), std::string::npos) \
      << "missing '" << (needle) << "' in: " << (haystack)

std::string read_error(const std::filesystem::path& dir, const std::string& text) {
  const auto path = testing::write_file(dir, "m.csv", text);
  try {
    read_marker_csv(path);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    return what;
  }
  return "";
}

TEST(MarkerCsv, ReadsGraspsInFileOrder) {
  const std::filesystem::path dir = testing::scratch_dir();
  const auto path = testing::write_file(dir, "m.csv",
                                        "# comment\n"
                                        "grasp,finger,mx,my,mz\n"
                                        "g2,thumb,1,2,3\n"
                                        "g2, index ,-1.5e1,+2,0.25\n"
                                        "\n"
                                        "g1,thumb,4,5,6\r\n");
  const MarkerFile f = read_marker_csv(path);
  ASSERT_EQ(f.grasps.size(), 2u);
  EXPECT_EQ(f.grasps[0].grasp, "g2");
  ASSERT_EQ(f.grasps[0].markers.size(), 2u);
  EXPECT_EQ(f.grasps[0].markers[1].finger, "index");
  EXPECT_EQ(f.grasps[0].markers[1].marker, Vec3(-15, 2, 0.25));
  EXPECT_EQ(f.grasps[0].markers[1].line, 4);
  EXPECT_EQ(f.grasps[1].grasp, "g1");
  EXPECT_EQ(f.grasps[1].markers[0].marker, Vec3(4, 5, 6));
  EXPECT_EQ(f.grasps[1].markers[0].line, 6);
}

TEST(MarkerCsv, ColumnsInAnyOrder) {
  const std::filesystem::path dir = testing::scratch_dir();
  const MarkerFile f =
      read_marker_csv(testing::write_file(dir, "m.csv", "mz,my,mx,finger,grasp\n3,2,1,thumb,g\n"));
  EXPECT_EQ(f.grasps.at(0).markers.at(0).marker, Vec3(1, 2, 3));
  EXPECT_EQ(f.grasps.at(0).grasp, "g");
}

TEST(MarkerCsv, BundledExamplesRead) {
  for (const char* name :
       {"examples/markers/tripod_markers_sphere.csv", "examples/markers/tripod_markers_box.csv"}) {
    const MarkerFile f = read_marker_csv(testing::source_path(name));
    ASSERT_EQ(f.grasps.size(), 4u) << name;
    for (const MarkerGraspRecord& g : f.grasps) {
      ASSERT_EQ(g.markers.size(), 3u) << name;
      EXPECT_EQ(g.markers[0].finger, "thumb");
      EXPECT_EQ(g.markers[1].finger, "index");
      EXPECT_EQ(g.markers[2].finger, "middle");
    }
  }
}

TEST(MarkerCsv, BadInput) {
  const std::filesystem::path dir = testing::scratch_dir();
  const std::string h = "grasp,finger,mx,my,mz\n";
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {"", "m.csv: empty file: no header"},
      {h, "m.csv:1: no marker rows after the header"},
      {"grasp,finger,mx,my\ng,thumb,1,2\n",
       "m.csv:1: field 'mz': required column missing from the header"},
      {"grasp,finger,mx,my,mz,mw\n", "m.csv:1: field 'mw': unknown column"},
      {"grasp,finger,mx,my,mx,mz\n", "m.csv:1: field 'mx': duplicate column"},
      {h + "g,thumb,1,abc,3\n", "m.csv:2: field 'my': 'abc' is not a number"},
      {h + "g,thumb,1,2,3x\n", "m.csv:2: field 'mz': '3x' is not a number"},
      {h + "g,thumb,nan,2,3\n", "m.csv:2: field 'mx': 'nan' is not finite"},
      {h + "g,thumb,1,-inf,3\n", "m.csv:2: field 'my': '-inf' is not finite"},
      {h + "g,thumb,1,1e999,3\n", "m.csv:2: field 'my': '1e999' is out of the range of a double"},
      {h + "g,thumb,1,,3\n", "m.csv:2: field 'my': empty value, expected a number"},
      {h + "g,thumb,1,2\n", "m.csv:2: field 'mz': missing (row has 4 fields, header has 5)"},
      {h + "g,thumb,1,2,3,4\n", "m.csv:2: row has 6 fields, header has 5"},
      {h + ",thumb,1,2,3\n", "m.csv:2: field 'grasp': empty"},
      {h + "g, ,1,2,3\n", "m.csv:2: field 'finger': empty"},
      {h + "\"g\",thumb,1,2,3\n", "m.csv:2: quoted fields are not supported"},
      {h + "g1,thumb,1,2,3\ng2,thumb,1,2,3\ng1,index,1,2,3\n",
       "m.csv:4: field 'grasp': rows of grasp 'g1' are not contiguous (it started at line 2)"},
      {h + "g1,thumb,1,2,3\ng1,thumb,1,2,4\n",
       "m.csv:3: field 'finger': finger 'thumb' appears twice in grasp 'g1' (first at line 2)"},
  };
  for (const Case& c : cases) EXPECT_HAS(read_error(dir, c.text), c.expected);

  try {
    read_marker_csv(dir / "absent.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_HAS(std::string(e.what()), "absent.csv: cannot open marker file");
  }
}

}  // namespace
}  // namespace gwsweep
