// The libraries and page scripts embedded at build time: all present, whole, inlinable.
#include "viz/web_assets.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace gwsweep::viz {
namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WebAssets, EveryNamedAssetIsEmbeddedByteForByte) {
  const std::filesystem::path web = std::filesystem::path(GWSWEEP_SOURCE_DIR) / "web";
  std::vector<std::string_view> names;
  for (const ModuleAsset& m : three_modules()) names.push_back(m.asset);
  for (const ModuleAsset& m : vega_interpreter_modules()) names.push_back(m.asset);
  for (std::string_view s : vega_scripts()) names.push_back(s);
  for (std::string_view s : library_licenses()) names.push_back(s);
  names.push_back("src/smoke_view.js");
  names.push_back("src/gws_view.js");
  for (std::string_view name : names) {
    const std::string_view text = web_asset(name);
    const bool source = name.substr(0, 4) == "src/";
    const std::filesystem::path file =
        source ? web / "src" / name.substr(4) : web / "node_modules" / name;
    EXPECT_EQ(text, read_file(file)) << name;
  }
}

// The GWS panel's bundle (viz/CMakeLists.txt: esbuild over web/src/gws_draw.js): one module
// that imports nothing (every three.js part it needs is inside), exports the panel, carries the
// pinned three.js and its license comment, and is smaller than three.js's own modules.
TEST(WebAssets, TheGwsPanelIsOneSelfContainedMinifiedModule) {
  ASSERT_EQ(gws_view_modules().size(), 1u);
  EXPECT_EQ(gws_view_modules()[0].specifier, "gwsweep/gws_draw.js");
  const std::string_view bundle = web_asset(gws_view_modules()[0].asset);
  EXPECT_EQ(bundle.find("from'"), std::string_view::npos);
  EXPECT_EQ(bundle.find("from \""), std::string_view::npos);
  EXPECT_EQ(bundle.find("import("), std::string_view::npos);
  EXPECT_NE(bundle.find("as drawGwsPanel}"), std::string_view::npos);
  EXPECT_NE(bundle.find("window.__THREE__=\"187\""), std::string_view::npos);
  EXPECT_NE(bundle.find("Copyright 2010-2026 Three.js Authors"), std::string_view::npos);
  EXPECT_NE(bundle.find("SPDX-License-Identifier: MIT"), std::string_view::npos);
  const std::size_t unbundled = web_asset("three/build/three.module.js").size() +
                                web_asset("three/build/three.core.js").size();
  EXPECT_LT(bundle.size(), unbundled / 2);
}

TEST(WebAssets, EveryScriptCanBeInlined) {
  // "</script" would end the element that inlines it; "<!--" puts the HTML parser into its
  // escaped script state.
  for (const WebAsset& a : web_assets()) {
    std::string lower(a.text);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    EXPECT_EQ(lower.find("</script"), std::string::npos) << a.name;
    EXPECT_EQ(lower.find("<!--"), std::string::npos) << a.name;
  }
}

TEST(WebAssets, UnknownNameIsAProgramError) {
  EXPECT_THROW(web_asset("three/build/nothing.js"), std::logic_error);
}

TEST(WebAssets, PinnedVersionsAreTheEmbeddedOnes) {
  // web/package.json pins exact versions; the embedded builds carry them.
  EXPECT_NE(web_asset("three/build/three.core.js").find("REVISION = '187'"), std::string::npos);
  EXPECT_NE(web_asset("vega-lite/build/vega-lite.min.js").find("\"6.5.0\""), std::string::npos);
}

}  // namespace
}  // namespace gwsweep::viz
