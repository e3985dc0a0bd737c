// Fuzzes the OBJ mesh loader (an object's `[surface] type = "mesh"`): load_obj_mesh on the bytes
// written to a scratch file (the loader takes a path).

#include <cstddef>
#include <cstdint>

#include "engine/formats/input_error.hpp"
#include "engine/geometry/triangle_mesh.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gwsweep;
  const std::filesystem::path path = fuzz::write_scratch_file("mesh.obj", data, size);
  try {
    const TriangleMesh mesh = load_obj_mesh(path, 1.0);
    fuzz::require(!mesh.triangles.empty(), "mesh accepted without a triangle");
    const int n = static_cast<int>(mesh.vertices.size());
    for (const Vec3& v : mesh.vertices) fuzz::require(v.allFinite(), "non-finite vertex");
    for (const auto& t : mesh.triangles) {
      for (int i : t) fuzz::require(i >= 0 && i < n, "triangle index out of range");
    }
  } catch (const InputError& e) {
    fuzz::rejected(e);
  }
  return 0;
}
