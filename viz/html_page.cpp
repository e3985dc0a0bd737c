#include "viz/html_page.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace gwsweep::viz {
namespace {

bool contains_ignoring_case(std::string_view text, std::string_view needle) {
  const auto it =
      std::search(text.begin(), text.end(), needle.begin(), needle.end(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) ==
               std::tolower(static_cast<unsigned char>(b));
      });
  return it != text.end();
}

// Inside a <script> element the HTML parser ends the element at "</script" and changes state at
// "<!--"; such text cannot be inlined as it is.
std::string_view inlinable(std::string_view text, std::string_view what) {
  if (contains_ignoring_case(text, "</script") || contains_ignoring_case(text, "<!--"))
    throw std::logic_error(std::string(what) +
                           " contains '</script' or '<!--' and cannot be inlined in a page");
  return text;
}

// three.module.js imports its core by a relative path, which does not resolve against the blob:
// URL it is loaded from; the bare specifier is mapped in the import map instead.
std::string module_text(const ModuleAsset& module) {
  std::string text(web_asset(module.asset));
  if (module.specifier == "three") {
    const std::string from = "from './three.core.js'";
    const std::string to = "from 'three/build/three.core.js'";
    std::size_t replaced = 0;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
      text.replace(at, from.size(), to);
      at += to.size();
      ++replaced;
    }
    if (replaced == 0)
      throw std::logic_error(
          "three.module.js no longer imports './three.core.js': update "
          "viz/html_page.cpp for the new three.js layout");
  }
  return text;
}

// Turns each text/plain module block into a blob: URL, declares them in an import map, and
// must run before the page's module script is parsed (it does: it is a classic script placed
// before it).
constexpr std::string_view kModuleLoader = R"JS(
(function () {
  const imports = {};
  for (const block of document.querySelectorAll('script[data-gwsweep-module]')) {
    const blob = new Blob([block.textContent], { type: 'text/javascript' });
    imports[block.dataset.gwsweepModule] = URL.createObjectURL(blob);
  }
  const map = document.createElement('script');
  map.type = 'importmap';
  map.textContent = JSON.stringify({ imports });
  document.currentScript.after(map);
})();
)JS";

}  // namespace

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string html_page_text(const HtmlPage& page) {
  std::string out;
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta http-equiv=\"Content-Security-Policy\" content=\"";
  out += kContentSecurityPolicy;
  out += "\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<title>" + html_escape(page.title) + "</title>\n";
  out += "<style>\n";
  out += inlinable(page.style, "the page's style");
  out += "\n</style>\n</head>\n<body>\n";
  out += page.body_html;
  out += "\n<script type=\"application/json\" id=\"gwsweep-data\">";
  out += inlinable(page.data_json, "the page's data");
  out += "</script>\n";
  // The libraries' license texts travel with the page, as their licenses ask.
  out += "<script type=\"text/plain\" id=\"gwsweep-licenses\">\n";
  for (std::string_view name : library_licenses()) {
    out += std::string(name) + ":\n";
    out += inlinable(web_asset(name), name);
    out += "\n";
  }
  out += "</script>\n";
  for (std::string_view name : page.classic_scripts) {
    out += "<script>\n";
    out += inlinable(web_asset(name), name);
    out += "\n</script>\n";
  }
  if (!page.modules.empty()) {
    for (const ModuleAsset& module : page.modules) {
      out += "<script type=\"text/plain\" data-gwsweep-module=\"" + html_escape(module.specifier) +
             "\">\n";
      out += inlinable(module_text(module), module.asset);
      out += "\n</script>\n";
    }
    out += "<script>";
    out += kModuleLoader;
    out += "</script>\n";
  }
  out += "<script type=\"module\">\n";
  out += inlinable(web_asset(page.page_script), page.page_script);
  out += "\n</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace gwsweep::viz
