#include "viz/report_page.hpp"

#include "viz/html_page.hpp"
#include "viz/web_assets.hpp"

namespace gwsweep::viz {
namespace {

// The sections, in reading order; report_view.js fills each by its id.
constexpr std::string_view kBody = R"(<header>
<h1>gwsweep report</h1>
<p class="source" id="source"></p>
</header>
<main>
<section><h2>Settings</h2><div id="settings"></div></section>
<section><h2>Fractions per grid point</h2><div id="fractions"></div></section>
<section><h2>Distributions</h2><div id="distributions" class="grid"></div></section>
<section><h2>Sensitivity</h2><div id="sensitivity" class="grid"></div></section>
<section><h2>Analyses</h2><div id="analyses"></div></section>
<section><h2>Samples for GWS pictures</h2><div id="samples"></div></section>
</main>
<div id="gws-tooltip"></div>
)";

constexpr std::string_view kStyle = R"(
body { font: 14px/1.4 system-ui, sans-serif; margin: 0 2em 3em; color: #222; }
h1 { margin-bottom: 0.2em; }
h2 { border-bottom: 1px solid #ccc; margin-top: 1.6em; }
.source { color: #555; margin-top: 0; }
.grid { display: flex; flex-wrap: wrap; gap: 1em 2em; }
.note { color: #555; font-size: 13px; max-width: 60em; }
table { border-collapse: collapse; margin: 0.6em 0; }
th, td { padding: 2px 8px; border-bottom: 1px solid #eee; text-align: left; }
table.numbers td { font-variant-numeric: tabular-nums; }
table.settings td:last-child { font-family: ui-monospace, monospace; word-break: break-all; }
pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto; font-size: 12px; }
#gws-panels { display: flex; flex-wrap: wrap; gap: 12px; }
.gws-panel { border: 1px solid #ccc; padding: 6px; }
.gws-panel h2 { font-size: 15px; margin: 2px 0; border: none; }
.gws-panel p { font-size: 12px; margin: 2px 0; max-width: 460px; }
.gws-views { display: flex; gap: 6px; }
canvas { display: block; }
.gws-note { color: #a33; }
.gws-row-note, .gws-values { color: #555; }
#gws-tooltip { position: fixed; pointer-events: none; background: #fffbe6; border: 1px solid #aa8;
  padding: 3px 6px; font-size: 12px; display: none; white-space: pre; }
)";

}  // namespace

std::string report_page_html(const ReportData& data) {
  HtmlPage page;
  page.title = "gwsweep report: " + data.source;
  page.style = std::string(kStyle);
  page.body_html = std::string(kBody);
  const std::string source_line = "<p class=\"source\" id=\"source\"></p>";
  page.body_html.replace(page.body_html.find(source_line), source_line.size(),
                         "<p class=\"source\" id=\"source\">" + html_escape(data.source) + ", " +
                             std::to_string(data.rows) + " rows</p>");
  page.data_json = report_data_json(data);
  for (std::string_view script : vega_scripts()) page.classic_scripts.push_back(script);
  // Vega's expressions without eval, which the page's policy forbids.
  for (const ModuleAsset& module : vega_interpreter_modules()) page.modules.push_back(module);
  // The chosen samples' GWS pictures: three.js and the panel of gwsweep plot gws.
  for (const ModuleAsset& module : gws_view_modules()) page.modules.push_back(module);
  page.page_script = "src/report_view.js";
  return html_page_text(page);
}

}  // namespace gwsweep::viz
