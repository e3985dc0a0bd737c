// The page writer: the policy that forbids fetches, the data block that data cannot break out
// of, the libraries inlined, the module loader.
#include "viz/html_page.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "viz/json_writer.hpp"

namespace gwsweep::viz {
namespace {

HtmlPage smoke_page(const std::string& data) {
  HtmlPage page;
  page.title = "a <title> & more";
  page.data_json = data;
  page.modules.assign(three_modules().begin(), three_modules().end());
  page.modules.insert(page.modules.end(), vega_interpreter_modules().begin(),
                      vega_interpreter_modules().end());
  page.page_script = "src/smoke_view.js";
  return page;
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++n;
  return n;
}

TEST(HtmlPage, PolicyForbidsEveryFetch) {
  const std::string text = html_page_text(smoke_page("{}"));
  EXPECT_NE(text.find("<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none';"),
            std::string::npos);
  // Nothing on the page names a network address to load.
  EXPECT_EQ(text.find("src=\"http"), std::string::npos);
  EXPECT_EQ(text.find("href=\"http"), std::string::npos);
  EXPECT_NE(text.find("<title>a &lt;title&gt; &amp; more</title>"), std::string::npos);
}

TEST(HtmlPage, DataWrittenByTheJsonWriterCannotEndItsElement) {
  JsonWriter w;
  w.begin_object().member("name", "</script><script>alert(1)</script>").end_object();
  const std::string text = html_page_text(smoke_page(w.text()));
  const std::size_t start = text.find("<script type=\"application/json\" id=\"gwsweep-data\">");
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = text.find("</script>", start);
  EXPECT_EQ(text.substr(start, end - start).find("alert(1)</"), std::string::npos);
  EXPECT_NE(text.substr(start, end - start).find("\\u003c/script\\u003e"), std::string::npos);
}

TEST(HtmlPage, RawDataThatWouldEndItsElementIsRefused) {
  EXPECT_THROW(html_page_text(smoke_page("{\"a\":\"</script>\"}")), std::logic_error);
  EXPECT_THROW(html_page_text(smoke_page("{\"a\":\"<!--\"}")), std::logic_error);
}

TEST(HtmlPage, ModulesAreDeclaredForTheLoaderAndThreeImportsItsCoreByName) {
  const std::string text = html_page_text(smoke_page("{}"));
  EXPECT_EQ(count(text, "<script type=\"text/plain\" data-gwsweep-module="), 5u);
  EXPECT_NE(text.find("data-gwsweep-module=\"three\""), std::string::npos);
  EXPECT_EQ(text.find("from './three.core.js'"), std::string::npos);
  EXPECT_NE(text.find("from 'three/build/three.core.js'"), std::string::npos);
  EXPECT_NE(text.find("map.type = 'importmap'"), std::string::npos);
  // The loader runs before the page's module script.
  EXPECT_LT(text.find("map.type = 'importmap'"), text.find("<script type=\"module\">"));
  // The licenses travel with the libraries.
  EXPECT_NE(text.find("id=\"gwsweep-licenses\""), std::string::npos);
}

TEST(HtmlPage, ClassicScriptsAreInlinedInOrder) {
  HtmlPage page = smoke_page("{}");
  page.modules.clear();
  page.page_script = "src/vega_util_shim.js";  // any script: only the order is checked
  page.classic_scripts.assign(vega_scripts().begin(), vega_scripts().end());
  const std::string text = html_page_text(page);
  EXPECT_EQ(text.find("data-gwsweep-module"), std::string::npos);
  const std::size_t vega = text.find(web_asset("vega/build/vega.min.js").substr(0, 200));
  const std::size_t lite = text.find(web_asset("vega-lite/build/vega-lite.min.js").substr(0, 200));
  ASSERT_NE(vega, std::string::npos);
  ASSERT_NE(lite, std::string::npos);
  EXPECT_LT(vega, lite);
}

}  // namespace
}  // namespace gwsweep::viz
