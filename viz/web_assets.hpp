#pragma once
// The web libraries and page scripts that gwsweep's HTML pages inline, embedded into the program
// at build time (viz/CMakeLists.txt, viz/tools/embed_files.cpp), so a page is written without
// web/node_modules and opens without a network. Versions: web/package-lock.json.
//
// Names are paths under web/node_modules (e.g. "three/build/three.module.js"), for the pages'
// own scripts "src/<file>" for web/src/<file> (e.g. "src/gws_view.js"), and for a bundle made
// at build time "bundle/<file>" (viz/CMakeLists.txt).

#include <span>
#include <string_view>
#include <vector>

namespace gwsweep::viz {

struct WebAsset {
  std::string_view name;
  std::string_view text;
};

/// Every embedded file, in the order the build listed them.
std::vector<WebAsset> web_assets();

/// The embedded file called `name`. Throws std::logic_error naming it when there is none (a
/// program bug: the names are fixed at build time).
std::string_view web_asset(std::string_view name);

/// An ES module of a page: the specifier its importers use (e.g. "three") and the asset.
struct ModuleAsset {
  std::string_view specifier;
  std::string_view asset;
};

/// three.js and its orbit controls as ES modules, importable as "three" and
/// "three/addons/controls/OrbitControls.js".
std::span<const ModuleAsset> three_modules();

/// The GWS panel of the pages (web/src/gws_draw.js, importable as "gwsweep/gws_draw.js",
/// export drawGwsPanel) bundled with the parts of three.js it uses into one minified module
/// (asset "bundle/gws_draw.js", made by esbuild at build time): what a page that draws a GWS
/// needs.
std::span<const ModuleAsset> gws_view_modules();

/// Vega, Vega-Lite and vega-embed as classic scripts (their UMD builds: globals vega, vegaLite,
/// vegaEmbed), in load order.
std::span<const std::string_view> vega_scripts();

/// vega-interpreter as an ES module ("vega-interpreter", export expressionInterpreter) and the
/// "vega-util" shim it imports; with vega_scripts() before them. Charts must be embedded with
/// vegaEmbed(el, spec, {ast: true, expr: expressionInterpreter}): the pages' policy forbids eval,
/// which Vega's default expression compiler uses.
std::span<const ModuleAsset> vega_interpreter_modules();

/// The license texts of the embedded libraries, as "name: text" blocks (pages carry them).
std::span<const std::string_view> library_licenses();

}  // namespace gwsweep::viz
