// parseDouble's fast path for plain decimals gives the very double std::from_chars gives, and the
// incremental line counter gives the same lines as counting from the start.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "xml/xml_support.hpp"

namespace hrt::xml::detail {
namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectAsFromChars(const std::string& text) {
  double fast = 0, reference = 0;
  ASSERT_TRUE(parseDouble(text, fast)) << text;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), reference);
  ASSERT_EQ(ec, std::errc()) << text;
  ASSERT_EQ(end, text.data() + text.size()) << text;
  EXPECT_TRUE(sameBits(fast, reference)) << text << ": " << fast << " vs " << reference;
}

TEST(XmlNumbers, PlainDecimalsMatchFromCharsBitForBit) {
  for (const char* s : {"0", "-0", "0.0", "-0.0", "1", "-1", "5.", ".5", "-.5", "0.1", "0.3", "-5.120597333333333",
                        "9007199254740992", "9007199254740993", "0.0000000000000000000001", "123456789012345678",
                        "1.7976931348623157", "3.141592653589793238", "100000000000000000000", "2.5e3", "1e-300"}) {
    expectAsFromChars(s);
  }
  std::mt19937_64 rng(7);
  char buffer[64];
  for (int i = 0; i < 200000; ++i) {
    const int digits = 1 + static_cast<int>(rng() % 19);
    const int point = static_cast<int>(rng() % static_cast<uint64_t>(digits + 1));
    std::string s = rng() % 2 ? "-" : "";
    for (int k = 0; k < digits; ++k) {
      if (k == point && k > 0) s += '.';
      s += static_cast<char>('0' + rng() % 10);
    }
    expectAsFromChars(s);
    // Shortest round-trip text of random doubles, as exporters write them.
    const double v = std::ldexp(static_cast<double>(rng() >> 11), -static_cast<int>(rng() % 60));
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed);
    if (r.ec == std::errc()) expectAsFromChars(std::string(buffer, r.ptr));
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(XmlNumbers, NonNumbersStayErrors) {
  double v = 0;
  for (const char* s : {"", "-", ".", "-.", "1.2.3", "1-2", "nan", "inf", "0x10", "1e999", "--1", "+-1", "1 2"}) {
    EXPECT_FALSE(parseDouble(s, v)) << s;
  }
}

TEST(XmlLines, IncrementalCountMatchesCountingFromTheStart) {
  std::string text;
  std::mt19937 rng(3);
  for (int i = 0; i < 5000; ++i) text += rng() % 7 == 0 ? '\n' : 'x';
  LineIndex lines(text);
  for (int i = 0; i < 3000; ++i) {
    const auto offset = static_cast<std::ptrdiff_t>(rng() % (text.size() + 10));
    const auto expected = 1 + std::count(text.begin(), text.begin() + std::min<std::ptrdiff_t>(offset, text.size()), '\n');
    ASSERT_EQ(lines.lineOf(offset), static_cast<uint32_t>(expected)) << offset;
  }
  EXPECT_EQ(lines.lineOf(-1), 0u);
}

}  // namespace
}  // namespace hrt::xml::detail
