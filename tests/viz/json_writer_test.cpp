// The JSON of the pages' data blocks: numbers read back exactly, infinities as strings, NaN
// refused, and no text that could end the <script> element holding it.
#include "viz/json_writer.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace gwsweep::viz {
namespace {

TEST(JsonWriter, NumbersAreShortestAndReadBackExactly) {
  const double values[] = {0.1,
                           1.0 / 3.0,
                           3.924000000000003,
                           1e-300,
                           -2.5e300,
                           0.0,
                           -0.0,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max()};
  for (double v : values) {
    const std::string text = shortest_number(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    EXPECT_EQ(std::signbit(std::strtod(text.c_str(), nullptr)), std::signbit(v)) << text;
  }
  EXPECT_EQ(shortest_number(0.1), "0.1");
  EXPECT_EQ(shortest_number(2.0), "2");
}

TEST(JsonWriter, InfinitiesAreStringsAndNaNIsRefused) {
  JsonWriter w;
  w.begin_array().value(std::numeric_limits<double>::infinity());
  w.value(-std::numeric_limits<double>::infinity()).end_array();
  EXPECT_EQ(w.text(), R"(["inf","-inf"])");
  JsonWriter nan;
  nan.begin_array();
  EXPECT_THROW(nan.value(std::nan("")), std::invalid_argument);
}

TEST(JsonWriter, ObjectsArraysAndCommas) {
  JsonWriter w;
  w.begin_object().member("a", 1).key("b").begin_array().value(true).null().value("x");
  w.end_array().key("c").begin_object().end_object().end_object();
  EXPECT_EQ(w.text(), R"({"a":1,"b":[true,null,"x"],"c":{}})");
}

TEST(JsonWriter, StringsCannotEndTheScriptElement) {
  const std::string text = json_string("</script><!-- \"q\" \\ \n\x01 & > é");
  EXPECT_EQ(text.find('<'), std::string::npos);
  EXPECT_EQ(text.find('>'), std::string::npos);
  EXPECT_EQ(text, R"("\u003c/script\u003e\u003c!-- \"q\" \\ \n\u0001 \u0026 \u003e é")");
}

}  // namespace
}  // namespace gwsweep::viz
