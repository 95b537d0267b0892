// The library's own JSON layer (formats/json_value.h, json_lexer.h, json_parse.cpp,
// json_number.cpp): the texts below are what nlohmann::json 3.11, which it replaced, accepted,
// rejected and wrote, so these tests pin that the replacement changed no observable behaviour.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "articulate/error.h"
#include "articulate/limits.h"
#include "formats/io_json.h"

namespace articulate::detail {
namespace {

std::string parseError(const std::string& text) {
  try {
    parseJson(text);
  } catch (const Error& error) {
    return error.what();
  }
  return "(parsed)";
}

std::uint64_t bits(double value) {
  std::uint64_t out = 0;
  std::memcpy(&out, &value, sizeof out);
  return out;
}

TEST(JsonParser, RejectsWhatNlohmannRejectedWithTheSameMessage) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"",
       "json: invalid JSON at byte 0 (end of input): syntax error while parsing value - unexpected end of "
       "input; expected '[', '{', or a literal"},
      {"   ",
       "json: invalid JSON at byte 3 (end of input): syntax error while parsing value - unexpected end of "
       "input; expected '[', '{', or a literal"},
      {"[1, tru]",
       "json: invalid JSON at byte 7: syntax error while parsing value - invalid literal; last read: '1, "
       "tru]'"},
      {"{\"a\" 1}",
       "json: invalid JSON at byte 5: syntax error while parsing object separator - unexpected number "
       "literal; expected ':'"},
      {"[1,]",
       "json: invalid JSON at byte 3: syntax error while parsing value - unexpected ']'; expected '[', '{', "
       "or a literal"},
      {"{\"a\":1,}",
       "json: invalid JSON at byte 7: syntax error while parsing object key - unexpected '}'; expected "
       "string literal"},
      {"  \"ab",
       "json: invalid JSON at byte 5 (end of input): syntax error while parsing value - invalid string: "
       "missing closing quote; last read: '\"ab'"},
      {"[-]",
       "json: invalid JSON at byte 2: syntax error while parsing value - invalid number; expected digit "
       "after '-'; last read: '-]'"},
      {"[01]",
       "json: invalid JSON at byte 2: syntax error while parsing array - unexpected number literal; expected "
       "']'"},
      {"[1.]",
       "json: invalid JSON at byte 3: syntax error while parsing value - invalid number; expected digit "
       "after '.'; last read: '1.]'"},
      {"[.5]",
       "json: invalid JSON at byte 1: syntax error while parsing value - invalid literal; last read: '[.'"},
      {"[+1]",
       "json: invalid JSON at byte 1: syntax error while parsing value - invalid literal; last read: '[+'"},
      {"[1e]",
       "json: invalid JSON at byte 3: syntax error while parsing value - invalid number; expected '+', '-', "
       "or digit after exponent; last read: '1e]'"},
      {"[1e+]",
       "json: invalid JSON at byte 4: syntax error while parsing value - invalid number; expected digit "
       "after exponent sign; last read: '1e+]'"},
      {"[NaN]",
       "json: invalid JSON at byte 1: syntax error while parsing value - invalid literal; last read: '[N'"},
      {"[Infinity]",
       "json: invalid JSON at byte 1: syntax error while parsing value - invalid literal; last read: '[I'"},
      {"{\"a\":1}x",
       "json: invalid JSON at byte 7: syntax error while parsing value - invalid literal; last read: '1}x'; "
       "expected end of input"},
      {"{\"a\":1}\n}",
       "json: invalid JSON at byte 8: syntax error while parsing value - unexpected '}'; expected end of "
       "input"},
      {"\xef"
       "\xbb"
       "",
       "json: invalid JSON at byte 2 (end of input): syntax error while parsing value - invalid BOM; must be "
       "0xEF 0xBB 0xBF if given; last read: '\xef"
       "\xbb"
       "'"},
      {"\"\\ud800\"",
       "json: invalid JSON at byte 7: syntax error while parsing value - invalid string: surrogate "
       "U+D800..U+DBFF must be followed by U+DC00..U+DFFF; last read: '\"\\ud800\"'"},
      {"\"\\ud800\\u0041\"",
       "json: invalid JSON at byte 12: syntax error while parsing value - invalid string: surrogate "
       "U+D800..U+DBFF must be followed by U+DC00..U+DFFF; last read: '\"\\ud800\\u0041'"},
      {"\"\\udc00\"",
       "json: invalid JSON at byte 6: syntax error while parsing value - invalid string: surrogate "
       "U+DC00..U+DFFF must follow U+D800..U+DBFF; last read: '\"\\udc00'"},
      {"\"\\u12g4\"",
       "json: invalid JSON at byte 5: syntax error while parsing value - invalid string: '\\u' must be "
       "followed by 4 hex digits; last read: '\"\\u12g'"},
      {"\"\\x\"",
       "json: invalid JSON at byte 2: syntax error while parsing value - invalid string: forbidden character "
       "after backslash; last read: '\"\\x'"},
      {"[\"a\x09"
       "b\"]",
       "json: invalid JSON at byte 3: syntax error while parsing value - invalid string: control character "
       "U+0009 (HT) must be escaped to \\u0009 or \\t; last read: '\"a<U+0009>'"},
      {"[\"\x01"
       "\"]",
       "json: invalid JSON at byte 2: syntax error while parsing value - invalid string: control character "
       "U+0001 (SOH) must be escaped to \\u0001; last read: '\"<U+0001>'"},
      {"\"\xc3"
       "(\"",
       "json: invalid JSON at byte 2: syntax error while parsing value - invalid string: ill-formed UTF-8 "
       "byte; last read: '\"\xc3"
       "('"},
      {"\"\xe0"
       "\x80"
       "\x80"
       "\"",
       "json: invalid JSON at byte 2: syntax error while parsing value - invalid string: ill-formed UTF-8 "
       "byte; last read: '\"\xe0"
       "\x80"
       "'"},
      {"\"\xed"
       "\xa0"
       "\x80"
       "\"",
       "json: invalid JSON at byte 2: syntax error while parsing value - invalid string: ill-formed UTF-8 "
       "byte; last read: '\"\xed"
       "\xa0"
       "'"},
      {"\"\xf4"
       "\x90"
       "\x80"
       "\x80"
       "\"",
       "json: invalid JSON at byte 2: syntax error while parsing value - invalid string: ill-formed UTF-8 "
       "byte; last read: '\"\xf4"
       "\x90"
       "'"},
      {"\"\xff"
       "\"",
       "json: invalid JSON at byte 1: syntax error while parsing value - invalid string: ill-formed UTF-8 "
       "byte; last read: '\"\xff"
       "'"},
      {"{\"a\": [1, 2e400]}", "a[1]: number 2e400 is too large for a double (at byte 10)"},
      {"[-1e999]", "[0]: number -1e999 is too large for a double (at byte 1)"},
      {"{\"a\":{\"b\":[0, 1, {\"c\": 1e309}]}}",
       "a.b[2].c: number 1e309 is too large for a double (at byte 23)"},
      {"{\"k\":1,\"k\":2}", "k: duplicate key"},
      {"{\"a\":[{\"k\":1,\"k\":2}]}", "a[0].k: duplicate key"},
      {"{1:2}",
       "json: invalid JSON at byte 1: syntax error while parsing object key - unexpected number literal; "
       "expected string literal"},
      {"[1 2]",
       "json: invalid JSON at byte 3: syntax error while parsing array - unexpected number literal; expected "
       "']'"},
      {"{\"a\":1 \"b\":2}",
       "json: invalid JSON at byte 9: syntax error while parsing object - unexpected string literal; "
       "expected '}'"},
      {"nul",
       "json: invalid JSON at byte 3 (end of input): syntax error while parsing value - invalid literal; "
       "last read: 'nul'"},
      {"[true false]",
       "json: invalid JSON at byte 10: syntax error while parsing array - unexpected false literal; expected "
       "']'"},
      {"\n\n  [1,\n  2,\n  x]",
       "json: invalid JSON at byte 15: syntax error while parsing value - invalid literal; last read: "
       "'2,<U+000A>  x'"}};
  for (const auto& [text, message] : cases) EXPECT_EQ(parseError(text), message) << text;
}

TEST(JsonParser, AcceptsValidDocuments) {
  const std::vector<std::string> valid = {"{}",
                                          "[]",
                                          " \t\r\n[ ]\n",
                                          "0",
                                          "-0",
                                          "1e5",
                                          "-1.5E-3",
                                          "1E+2",
                                          "\"\"",
                                          "true",
                                          "false",
                                          "null",
                                          "\xEF\xBB\xBF{}",  // a UTF-8 byte order mark is skipped
                                          std::string("{}\0 anything after a NUL byte is ignored", 40),
                                          "\"\\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u00e9 \\uD83D\\uDE00\"",
                                          "\"\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\"",
                                          "{\"a\": [1, {\"b\": null}], \"c\": {}}",
                                          "[18446744073709551615, -9223372036854775808, 1e308]"};
  for (const std::string& text : valid) EXPECT_EQ(parseError(text), "(parsed)") << text;
}

TEST(JsonParser, KeepsNumbersAndMembersAsWritten) {
  const JsonValue doc = parseJson(
      "{\"z\": -0, \"a\": -0.0, \"m\": 18446744073709551616, \"u\": 18446744073709551615, \"s\": "
      "\"\\u00e9\"}");
  ASSERT_EQ(doc.size(), 5u);
  EXPECT_EQ(doc.members()[0].first, "z");  // insertion order
  EXPECT_EQ(doc.members()[4].first, "s");
  EXPECT_TRUE(doc.find("z")->isInteger());
  EXPECT_EQ(bits(doc.find("z")->asDouble()), bits(0.0));  // an integer -0 is +0, as before
  EXPECT_EQ(bits(doc.find("a")->asDouble()), bits(-0.0));
  EXPECT_FALSE(doc.find("m")->isInteger());  // past 64 bits: a double
  EXPECT_EQ(doc.find("u")->integerText(), "18446744073709551615");
  EXPECT_EQ(doc.find("s")->asString(), "\xc3\xa9");
  std::vector<std::string> sorted;
  for (const JsonValue::Member* member : sortedMembers(doc)) sorted.push_back(member->first);
  EXPECT_EQ(sorted, (std::vector<std::string>{"a", "m", "s", "u", "z"}));
}

TEST(JsonParser, UnknownKeysAreReportedInKeyOrder) {
  const JsonValue doc = parseJson("{\"zz\": 1, \"ok\": 2, \"bb\": 3}");
  EXPECT_THROW(
      {
        try {
          ObjectReader reader(doc, "", {"ok"});
        } catch (const Error& error) {
          EXPECT_EQ(error.field(), "bb");
          throw;
        }
      },
      Error);
}

std::string nested(int depth) {
  return std::string(static_cast<size_t>(depth), '[') + std::string(static_cast<size_t>(depth), ']');
}

TEST(JsonParser, LimitsNestingWithoutRecursing) {
  EXPECT_EQ(parseError(nested(limits::kMaxJsonDepth)), "(parsed)");
  const std::string tooDeep = parseError(nested(limits::kMaxJsonDepth + 1));
  EXPECT_NE(tooDeep.find("nesting is deeper than 64 levels (articulate::limits::kMaxJsonDepth)"),
            std::string::npos)
      << tooDeep;
  EXPECT_EQ(tooDeep.rfind("[0][0]", 0), 0u) << tooDeep;
  // A million open brackets: rejected at the limit, long before any stack could run out.
  EXPECT_NE(parseError(std::string(1000000, '[')).find("kMaxJsonDepth"), std::string::npos);
}

TEST(JsonWriter, WritesTextByteIdenticalToNlohmann) {
  JsonValue doc;
  doc["name"] = "tricky \"numbers\"\t\x01 \xc3\xa9";
  doc["version"] = 1;
  JsonValue flags = JsonValue::array();
  flags.push_back(true);
  flags.push_back(false);
  flags.push_back(nullptr);
  doc["flags"] = flags;
  const double numbers[] = {1.0,
                            1e-05,
                            -0.0,
                            0.0,
                            1e300,
                            5e-324,
                            2.2250738585072014e-308,
                            0.1 + 0.2,
                            1e15,
                            1e16,
                            123456789012345678.0,
                            0.0001,
                            -1.5,
                            100.0,
                            1e21,
                            1.7976931348623157e308,
                            3.0e-5,
                            9007199254740993.0,
                            0.1,
                            1.0 / 3.0};
  doc["numbers"] = writeNumbers(numbers, 20);
  const double oneTwoThree[] = {1.0, 2.0, 3.0};
  doc["short"] = writeNumbers(oneTwoThree, 3);
  JsonValue& nestedArrays = doc["nested"] = JsonValue::array();
  const double pair[] = {1.5, 2.5}, half[] = {0.5};
  nestedArrays.push_back(writeNumbers(pair, 2));
  nestedArrays.push_back(JsonValue::object());
  nestedArrays.push_back(JsonValue::array());
  JsonValue ab;
  ab["a"] = 1.0;
  ab["b"] = writeNumbers(half, 1);
  nestedArrays.push_back(ab);
  doc["empty"] = JsonValue::object();
  JsonValue innermost = JsonValue::array();
  innermost.push_back(writeNumbers(oneTwoThree, 1));
  doc["deep"]["x"]["y"] = innermost;
  EXPECT_EQ(writeJson(doc),
            "{\n"
            "  \"name\": \"tricky \\\"numbers\\\"\\t\\u0001 \xc3"
            "\xa9"
            "\",\n"
            "  \"version\": 1,\n"
            "  \"flags\": [true, false, null],\n"
            "  \"numbers\": [\n"
            "    1.0,\n"
            "    1e-05,\n"
            "    -0.0,\n"
            "    0.0,\n"
            "    1e+300,\n"
            "    5e-324,\n"
            "    2.2250738585072014e-308,\n"
            "    0.30000000000000004,\n"
            "    1e+15,\n"
            "    1e+16,\n"
            "    1.2345678901234568e+17,\n"
            "    0.0001,\n"
            "    -1.5,\n"
            "    100.0,\n"
            "    1e+21,\n"
            "    1.7976931348623157e+308,\n"
            "    3e-05,\n"
            "    9.007199254740992e+15,\n"
            "    0.1,\n"
            "    0.3333333333333333\n"
            "  ],\n"
            "  \"short\": [1.0, 2.0, 3.0],\n"
            "  \"nested\": [\n"
            "    [1.5, 2.5],\n"
            "    {},\n"
            "    [],\n"
            "    {\"a\": 1.0, \"b\": [0.5]}\n"
            "  ],\n"
            "  \"empty\": {},\n"
            "  \"deep\": {\n"
            "    \"x\": {\n"
            "      \"y\": [[1.0]]\n"
            "    }\n"
            "  }\n"
            "}\n");
  EXPECT_EQ(writeTightJson(ab), "{\"a\":1.0,\"b\":[0.5]}");
}

TEST(JsonWriter, RejectsInvalidUtf8AsBefore) {
  JsonValue badKey;
  badKey["ok\xff"] = 1.0;
  EXPECT_THROW(
      {
        try {
          writeJson(badKey);
        } catch (const Error& error) {
          EXPECT_STREQ(
              error.what(),
              "json: cannot write a name that is not valid UTF-8 ([json.exception.type_error.316] invalid "
              "UTF-8 byte at index 2: 0xFF)");
          throw;
        }
      },
      Error);
  JsonValue truncated;
  truncated["x"] = "ab\xe2\x82";
  EXPECT_THROW(writeTightJson(truncated), InvalidUtf8);
  for (const char* bad : {"\xc0\x80", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xf5", "\x80"})
    EXPECT_THROW(writeTightJson(JsonValue(bad)), InvalidUtf8) << bad;
}

// parse(write(x)) gives x's bits back, for doubles of every magnitude and for decimal-looking ones.
TEST(JsonWriter, NumbersRoundTripBitForBit) {
  std::mt19937_64 random(20261217);
  for (int i = 0; i < 10000; ++i) {
    double x = 0;
    if (i % 2 == 0) {
      const std::uint64_t pattern = random();
      std::memcpy(&x, &pattern, sizeof x);
      if (!std::isfinite(x)) continue;
    } else {
      x = static_cast<double>(static_cast<std::int64_t>(random() % 2000001) - 1000000) /
          std::pow(10.0, static_cast<double>(random() % 12));
    }
    std::string text = "[";
    appendNumber(x, text);
    text += "]";
    const JsonValue back = parseJson(text);
    ASSERT_EQ(bits(back[0].asDouble()), bits(x)) << text;
  }
}

}  // namespace
}  // namespace articulate::detail
