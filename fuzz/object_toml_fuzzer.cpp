// Fuzzes the object reader (`gwsweep eval --object O.toml`): load_object_spec on the bytes written
// to a scratch file, then the object's named disturbances, as eval computes them. The scratch
// folder links the example and seed meshes, so `path = "cube.obj"` in an input loads a real mesh.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <system_error>

#include "engine/evaluation/mass_disturbances.hpp"
#include "engine/formats/input_error.hpp"
#include "engine/formats/object_loader.hpp"
#include "fuzz/fuzz_support.hpp"

namespace {

void link_meshes_once() {
  static const bool linked = [] {
    namespace fs = std::filesystem;
    for (const fs::path& dir : {gwsweep::fuzz::source_dir() / "examples" / "objects",
                                gwsweep::fuzz::source_dir() / "fuzz" / "meshes"}) {
      for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".obj") continue;
        std::error_code ignored;  // already there: fine
        fs::create_symlink(entry.path(), gwsweep::fuzz::scratch_dir() / entry.path().filename(),
                           ignored);
      }
    }
    return true;
  }();
  static_cast<void>(linked);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gwsweep;
  link_meshes_once();
  const std::filesystem::path path = fuzz::write_scratch_file("object.toml", data, size);
  try {
    const ObjectSpec object = load_object_spec(path);
    fuzz::require(object.torque_frame.reference.allFinite() &&
                      std::isfinite(object.torque_frame.torque_scale) &&
                      object.torque_frame.torque_scale > 0.0,
                  "object accepted with a bad torque frame");
    for (const Disturbance& d : object_disturbances(object)) {
      fuzz::require(d.force.allFinite() && d.torque.allFinite(), "non-finite disturbance");
    }
  } catch (const InputError& e) {
    fuzz::rejected(e);
  }
  return 0;
}
