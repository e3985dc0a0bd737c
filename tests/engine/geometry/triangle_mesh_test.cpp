// load_obj_mesh: what tinyobjloader would read leniently is refused with the line and field
// (hardening issue item 4: `v nan -20 -20` used to become (0, -20, -20), and `inf`, `abc`, a
// vertex with two coordinates and a face with two vertices were accepted); material libraries are
// never opened; a FIFO or a directory is refused instead of blocking.

#include "engine/geometry/triangle_mesh.hpp"

#include <sys/stat.h>

#include <string>

#include <gtest/gtest.h>

#include "engine/formats/input_error.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

using testing_support::TempDir;

// A tetrahedron: the last line is replaced by the test's.
const std::string kTetrahedron =
    "# a tetrahedron\n"
    "mtllib ../../../../dev/zero\n"  // never opened: gwsweep does not read materials
    "v 0 0 0\n"
    "v 1 0 0 1.0\n"  // an optional w
    "v 0 1 0\n"
    "v 0 0 1\r\n"  // CRLF
    "f 1 3 2\n"
    "f 1/1 2/2 4/4\n"
    "f -4//1 -1//1 -2//1\n"  // relative indices, normals only
    "f 2 3 4\n";

std::string error_of(TempDir& dir, const std::string& text) {
  const auto path = dir.write("mesh.obj", text);
  try {
    load_obj_mesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TriangleMesh, AWellFormedObjLoadsWithoutReadingItsMaterials) {
  TempDir dir;
  const TriangleMesh mesh = load_obj_mesh(dir.write("mesh.obj", kTetrahedron));
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 4u);
}

TEST(TriangleMesh, MalformedVerticesAndFacesNameTheLineAndField) {
  TempDir dir;
  const std::string file = (dir.path() / "mesh.obj").string();
  const auto at_line_3 = [&](const std::string& line) {
    return error_of(dir, "v 0 0 0\nv 1 0 0\n" + line + "\nv 0 0 1\nf 1 2 3\nf 1 2 4\n");
  };
  EXPECT_EQ(at_line_3("v nan -20 -20"),
            file + ":3: field 'v': coordinate 'nan' is not a finite number");
  EXPECT_EQ(at_line_3("v inf 0 0"),
            file + ":3: field 'v': coordinate 'inf' is not a finite number");
  EXPECT_EQ(at_line_3("v 1e999 0 0"),
            file + ":3: field 'v': coordinate '1e999' is not a finite number");
  EXPECT_EQ(at_line_3("v abc 0 0"),
            file + ":3: field 'v': coordinate 'abc' is not a finite number");
  EXPECT_EQ(at_line_3("v 0 1"),
            file + ":3: field 'v': a vertex needs 3 coordinates (x y z), got 2");
  EXPECT_EQ(at_line_3("v 0 1 2 3 4"),
            file + ":3: field 'v': a vertex needs 3 coordinates (x y z), got 5");
  EXPECT_EQ(at_line_3("f 1 2"), file + ":3: field 'f': a face needs at least 3 vertices, got 2");
  EXPECT_EQ(at_line_3("f 1 x 2"),
            file +
                ":3: field 'f': vertex reference 'x' is not i, i/j, i//k or i/j/k with non-zero "
                "integers");
  EXPECT_EQ(at_line_3("f 1 0 2"),
            file +
                ":3: field 'f': vertex reference '0' is not i, i/j, i//k or i/j/k with non-zero "
                "integers");
  EXPECT_EQ(at_line_3("v 0 1 0"), "");         // the same file with a good line 3 loads
  EXPECT_EQ(at_line_3("v +0 1.0e+0 -0"), "");  // signs and exponents as exporters write them
}

TEST(TriangleMesh, AFifoOrADirectoryIsRefusedNotWaitedOn) {
  TempDir dir;
  const std::string fifo = (dir.path() / "mesh.obj").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    load_obj_mesh(fifo);  // would block forever if it opened the FIFO for reading
    ADD_FAILURE() << "a FIFO was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              fifo + ": cannot open mesh file: it is a FIFO (named pipe), not a regular file");
  }
  try {
    load_obj_mesh(dir.path());
    ADD_FAILURE() << "a directory was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.path().string() + ": cannot open mesh file: it is a directory, not a file");
  }
}

}  // namespace
}  // namespace gwsweep
