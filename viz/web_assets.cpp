#include "viz/web_assets.hpp"

#include <stdexcept>
#include <string>

#include "viz/embedded_files.hpp"

namespace gwsweep::viz {

std::vector<WebAsset> web_assets() {
  std::vector<WebAsset> out;
  out.reserve(generated::kEmbeddedFileCount);
  for (std::size_t i = 0; i < generated::kEmbeddedFileCount; ++i) {
    const generated::EmbeddedFile& f = generated::kEmbeddedFiles[i];
    out.push_back({f.name, std::string_view(f.data, f.size)});
  }
  return out;
}

std::string_view web_asset(std::string_view name) {
  for (std::size_t i = 0; i < generated::kEmbeddedFileCount; ++i) {
    const generated::EmbeddedFile& f = generated::kEmbeddedFiles[i];
    if (name == f.name) return std::string_view(f.data, f.size);
  }
  throw std::logic_error("no embedded web asset named '" + std::string(name) +
                         "' (viz/CMakeLists.txt lists them)");
}

namespace {

// three.module.js imports './three.core.js', a relative specifier that cannot be resolved from
// the blob: URL the page loads it from; html_page.cpp rewrites it to this bare one.
constexpr ModuleAsset kThreeModules[] = {
    {"three", "three/build/three.module.js"},
    {"three/build/three.core.js", "three/build/three.core.js"},
    {"three/addons/controls/OrbitControls.js", "three/examples/jsm/controls/OrbitControls.js"},
};

// The GWS panel and the parts of three.js it uses, bundled into one minified module at build
// time (viz/CMakeLists.txt): one module to parse instead of three.js's 2.1 MB of source.
constexpr ModuleAsset kGwsViewModules[] = {
    {"gwsweep/gws_draw.js", "bundle/gws_draw.js"},
};

constexpr std::string_view kVegaScripts[] = {
    "vega/build/vega.min.js",
    "vega-lite/build/vega-lite.min.js",
    "vega-embed/build/vega-embed.min.js",
};

// vega-interpreter evaluates Vega expressions without eval (the pages' policy has no
// 'unsafe-eval'); it imports three helpers from vega-util, which the shim takes from the UMD
// build's global `vega`.
constexpr ModuleAsset kVegaInterpreterModules[] = {
    {"vega-util", "src/vega_util_shim.js"},
    {"vega-interpreter", "vega-interpreter/build/vega-interpreter.js"},
};

constexpr std::string_view kLicenses[] = {
    "three/LICENSE",
    "vega/LICENSE",
    "vega-lite/LICENSE",
    "vega-embed/LICENSE",
    "vega-interpreter/LICENSE",
};

}  // namespace

std::span<const ModuleAsset> three_modules() { return kThreeModules; }
std::span<const ModuleAsset> gws_view_modules() { return kGwsViewModules; }
std::span<const std::string_view> vega_scripts() { return kVegaScripts; }
std::span<const ModuleAsset> vega_interpreter_modules() { return kVegaInterpreterModules; }
std::span<const std::string_view> library_licenses() { return kLicenses; }

}  // namespace gwsweep::viz
