#pragma once
// The page of `gwsweep report`: one self-contained HTML file (viz/html_page.hpp: Vega, Vega-Lite
// and vega-embed inlined, the report's data as a JSON block, no network) whose script
// (web/src/report_view.js) draws the sections of docs/report.md from the data.

#include <string>

#include "viz/report_data.hpp"

namespace gwsweep::viz {

/// The page's HTML text for `data`.
std::string report_page_html(const ReportData& data);

}  // namespace gwsweep::viz
