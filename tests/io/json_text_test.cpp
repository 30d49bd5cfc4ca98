// JSON numbers and strings written straight into a buffer (io/json_text.h): every number
// reads back bit for bit, is laid out as nlohmann::json lays out a double (so earlier lines
// are unchanged) and is never longer than nlohmann's text; strings are escaped as nlohmann
// escapes them; and short_number (geometry/number_text.h) is printf's "%.4g".

#include <poinsot/geometry/number_text.h>
#include <poinsot/io/json_text.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace poinsot {
namespace {

std::string number_text(double value) {
  std::string text;
  append_json_number(text, value);
  return text;
}

std::string nlohmann_text(double value) { return nlohmann::json(value).dump(); }

/// the significant digits of a JSON number's text (no sign, point, leading zeros, exponent).
std::string digits_of(const std::string& text) {
  std::string digits;
  for (const char c : text) {
    if (c == 'e') break;
    if (c >= '0' && c <= '9' && !(digits.empty() && c == '0')) digits += c;
  }
  while (!digits.empty() && digits.back() == '0') digits.pop_back();
  return digits;
}

void expect_number(double value) {
  const std::string text = number_text(value), theirs = nlohmann_text(value);
  double back = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), back);
  ASSERT_EQ(error, std::errc{}) << text;
  ASSERT_EQ(end, text.data() + text.size()) << text;
  EXPECT_EQ(std::memcmp(&back, &value, sizeof back), 0) << text << " does not read back as " << theirs;
  if (text != theirs) {
    // Grisu2 (nlohmann) is not always shortest nor the nearest of the shortest; std::to_chars
    // is both: the same layout, never more digits.
    EXPECT_LE(digits_of(text).size(), digits_of(theirs).size()) << text << " vs " << theirs;
    EXPECT_EQ(text.find('e') == std::string::npos, theirs.find('e') == std::string::npos) << text << " vs " << theirs;
  }
}

TEST(JsonText, NumbersLookLikeNlohmannsAndReadBackExactly) {
  EXPECT_EQ(number_text(0.0), "0.0");
  EXPECT_EQ(number_text(-0.0), "-0.0");
  EXPECT_EQ(number_text(2.0), "2.0");
  EXPECT_EQ(number_text(-2.5), "-2.5");
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(0.0001), "0.0001");
  EXPECT_EQ(number_text(1e-5), "1e-05");
  EXPECT_EQ(number_text(1.5e20), "1.5e+20");
  EXPECT_EQ(number_text(1e15), "1e+15");
  EXPECT_EQ(number_text(123456789012345.0), "123456789012345.0");
  EXPECT_EQ(number_text(1e300), "1e+300");
  EXPECT_EQ(number_text(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), "null");
  for (const double value : {0.0, -0.0, 1.0, 2.0, 0.5, 1e-4, 1e-5, 9.99e14, 1e15, 1e16, 1e22, 5e-324,
                             2.2250738585072014e-308, 1.7976931348623157e308, 0.1 + 0.2, 1.0 / 3.0, 123456.789})
    expect_number(value);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> uniform(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-330, 310);
  int differing = 0;
  for (int i = 0; i < 200000; ++i) {
    double value = 0.0;
    switch (i % 3) {
      case 0:
        value = uniform(random);
        break;
      case 1:
        value = uniform(random) * std::pow(10.0, exponent(random));
        if (!std::isfinite(value)) continue;
        break;
      default: {
        const std::uint64_t bits = random();
        std::memcpy(&value, &bits, sizeof value);
        if (!std::isfinite(value)) continue;
      }
    }
    expect_number(value);
    differing += number_text(value) != nlohmann_text(value);
  }
  EXPECT_LT(differing, 2000);  // Grisu2 misses the shortest digits rarely
}

TEST(JsonText, StringsAreEscapedAsNlohmannEscapesThem) {
  for (const std::string& text : {std::string("plain"), std::string(""), std::string("quote \" and \\ backslash"),
                                  std::string("new\nline\ttab\rcr\x1b[31m"), std::string("caf\xc3\xa9 \xe2\x82\xac"),
                                  std::string("bad \xff\xfe bytes"), std::string("cut \xe2\x82"), std::string(1, '\0'),
                                  std::string("\x7f del")}) {
    std::string ours;
    append_json_string(ours, text);
    EXPECT_EQ(ours, nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) << text;
  }
}

TEST(JsonText, ShortNumberIsPrintfsFourDigits) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> uniform(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-320, 300);
  for (int i = 0; i < 100000; ++i) {
    const double value =
        i < 10 ? std::vector<double>{0.0, -0.0, 1.0, 0.5, 1e-6, 123456.0, 0.00012345, 9999.5, 99995.0, 1e300}[i]
               : uniform(random) * std::pow(10.0, exponent(random) / 10);
    char expected[32];
    std::snprintf(expected, sizeof expected, "%.4g", value);
    EXPECT_EQ(short_number(value), expected);
  }
}

}  // namespace
}  // namespace poinsot
