#pragma once
// One self-contained HTML page: the libraries it needs inlined, its data as a JSON block, its
// own script, and a Content-Security-Policy that forbids every network fetch, so the page works
// offline and provably asks nothing of a network (docs/visualisation.md).
//
// Layout of the page, in order:
//   <meta http-equiv="Content-Security-Policy" content="kContentSecurityPolicy">
//   <script type="application/json" id="gwsweep-data">DATA</script>
//   classic scripts (UMD builds, e.g. Vega): inline <script> elements, in the given order;
//   ES modules: <script type="text/plain" data-gwsweep-module="SPECIFIER"> holding each module's
//     text, turned by a small loader into blob: URLs and an import map (an inline script cannot
//     be imported, and a data: URL of a few MB is more than Chromium accepts for a URL);
//   the page script, an inline <script type="module"> that can import those specifiers.
//   The page script reads the data with
//     JSON.parse(document.getElementById('gwsweep-data').textContent)
//   and sets window.gwsweepReady = true once it has drawn (the browser tests wait for it).

#include <string>
#include <string_view>
#include <vector>

#include "viz/web_assets.hpp"

namespace gwsweep::viz {

/// The page's policy: nothing may be fetched (default-src 'none'); inline scripts and styles,
/// blob: modules and data:/blob: images (canvas read-back, downloads of a PNG) are allowed.
inline constexpr std::string_view kContentSecurityPolicy =
    "default-src 'none'; script-src 'unsafe-inline' blob:; style-src 'unsafe-inline'; "
    "img-src data: blob:; font-src data:";

struct HtmlPage {
  std::string title;
  std::string style;      ///< CSS of the page
  std::string body_html;  ///< markup placed before the scripts (e.g. the containers)
  std::string data_json;  ///< the JSON data block (viz/json_writer.hpp)
  std::vector<std::string_view> classic_scripts;  ///< asset names, e.g. vega_scripts()
  std::vector<ModuleAsset> modules;               ///< e.g. three_modules()
  std::string_view page_script;                   ///< asset name, e.g. "src/gws_view.js"
};

/// The page's text. Throws std::logic_error when an inlined text (an asset or the data) holds
/// "</script" or "<!--", which would end or confuse its <script> element (never true of the
/// pinned libraries: tests/viz/web_assets_test.cpp checks every embedded file).
std::string html_page_text(const HtmlPage& page);

/// `text` with & < > " escaped, for HTML text and attribute values.
std::string html_escape(std::string_view text);

}  // namespace gwsweep::viz
