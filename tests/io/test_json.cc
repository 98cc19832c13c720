// JsonValue dump/parse: round trips, layout, escapes, errors with positions.
#include "core/io/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace acrl {
namespace {

// The message of the JsonError that parsing `text` throws ("" if it parses).
std::string parseError(const std::string& text) {
  try {
    parseJson(text);
  } catch (const JsonError& e) {
    return e.what();
  }
  return "";
}

JsonValue sampleDocument() {
  JsonValue doc = JsonValue::object();
  doc["name"] = "batch \"one\"";
  doc["count"] = 3;
  doc["ratio"] = 0.1;
  doc["ok"] = true;
  doc["missing"] = JsonValue();
  JsonValue list = JsonValue::array();
  list.push(1);
  list.push("two");
  list.push(JsonValue::object());
  list.push(JsonValue::array());
  doc["list"] = list;
  doc["nested"]["deeper"]["x"] = -2.5e-7;
  return doc;
}

TEST(Json, CompactDumpHasNoWhitespace) {
  JsonValue doc = JsonValue::object();
  doc["b"] = JsonValue::array();
  doc["b"].push(true);
  doc["b"].push(JsonValue());
  doc["a"] = 1;
  EXPECT_EQ(doc.dump(0), "{\"a\":1,\"b\":[true,null]}");
}

TEST(Json, PrettyDumpIndentsEachLevel) {
  JsonValue doc = JsonValue::object();
  doc["a"] = 1;
  doc["b"].push(false);
  doc["b"].push("s");
  EXPECT_EQ(doc.dump(2), "{\n  \"a\": 1,\n  \"b\": [\n    false,\n    \"s\"\n  ]\n}");
}

TEST(Json, EmptyContainersDumpOnOneLine) {
  JsonValue doc = JsonValue::object();
  doc["o"] = JsonValue::object();
  doc["l"] = JsonValue::array();
  EXPECT_EQ(doc.dump(2), "{\n  \"l\": [],\n  \"o\": {}\n}");
}

TEST(Json, ObjectKeysAreWrittenSorted) {
  JsonValue doc = JsonValue::object();
  doc["zeta"] = 1;
  doc["alpha"] = 2;
  doc["mid"] = 3;
  EXPECT_EQ(doc.dump(0), "{\"alpha\":2,\"mid\":3,\"zeta\":1}");
}

TEST(Json, PrettyDumpParsesBackToSameDocument) {
  const JsonValue doc = sampleDocument();
  const JsonValue back = parseJson(doc.dump(2));
  EXPECT_EQ(back.at("name").asString(), "batch \"one\"");
  EXPECT_EQ(back.at("count").asNumber(), 3.0);
  EXPECT_EQ(back.at("ratio").asNumber(), 0.1);
  EXPECT_TRUE(back.at("ok").asBool());
  EXPECT_TRUE(back.at("missing").isNull());
  ASSERT_EQ(back.at("list").asArray().size(), 4u);
  EXPECT_EQ(back.at("list").asArray()[1].asString(), "two");
  EXPECT_TRUE(back.at("list").asArray()[2].isObject());
  EXPECT_TRUE(back.at("list").asArray()[3].isArray());
  EXPECT_EQ(back.at("nested").at("deeper").at("x").asNumber(), -2.5e-7);
}

TEST(Json, CompactAndPrettyDumpsParseToSameText) {
  const JsonValue doc = sampleDocument();
  EXPECT_EQ(parseJson(doc.dump(0)).dump(0), doc.dump(0));
  EXPECT_EQ(parseJson(doc.dump(2)).dump(0), doc.dump(0));
  EXPECT_EQ(parseJson(doc.dump(0)).dump(4), doc.dump(4));
}

TEST(Json, NumbersRoundTripExactly) {
  const double values[] = {
      0.1, 1e-12, 1e21, -0.0, 123456789012345678.0, 5e-324, 1.7976931348623157e308, 1.0 / 3.0};
  for (const double v : values) {
    const double back = parseJson(JsonValue(v).dump(0)).asNumber();
    EXPECT_EQ(back, v) << JsonValue(v).dump(0);
    EXPECT_EQ(std::signbit(back), std::signbit(v)) << JsonValue(v).dump(0);
  }
}

TEST(Json, NanAndInfinityAreWrittenAsNull) {
  JsonValue doc = JsonValue::object();
  doc["nan"] = std::numeric_limits<double>::quiet_NaN();
  doc["inf"] = std::numeric_limits<double>::infinity();
  doc["ninf"] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(doc.dump(0), "{\"inf\":null,\"nan\":null,\"ninf\":null}");
}

TEST(Json, DumpEscapesQuotesBackslashesAndControlCharacters) {
  const JsonValue s(std::string("q\"b\\n\nr\rt\t\x01\x1f"));
  EXPECT_EQ(s.dump(0), "\"q\\\"b\\\\n\\nr\\rt\\t\\u0001\\u001f\"");
}

// the writer uses the reader's table of two-character escapes: backspace and form feed too,
// and '/' stands as it is
TEST(Json, DumpWritesTheShortEscapesItReads) {
  EXPECT_EQ(JsonValue(std::string("\b\f/")).dump(0), "\"\\b\\f/\"");
}

TEST(Json, EscapedStringsRoundTrip) {
  const std::string text = std::string("ctl \x01\x02\b\f\n\r\t end \"q\" \\ / caf\xC3\xA9");
  EXPECT_EQ(parseJson(JsonValue(text).dump(0)).asString(), text);
}

TEST(Json, ParsesSimpleEscapes) {
  EXPECT_EQ(parseJson(R"("a\"b\\c\/d\be\ff\ng\rh\ti")").asString(), "a\"b\\c/d\be\ff\ng\rh\ti");
}

TEST(Json, ParsesUnicodeEscapeAsUtf8) {
  // U+00E9 is C3 A9 in UTF-8; U+20AC (euro sign) is E2 82 AC
  EXPECT_EQ(parseJson(R"("caf\u00e9")").asString(), "caf\xC3\xA9");
  EXPECT_EQ(parseJson(R"("\u20AC")").asString(), "\xE2\x82\xAC");
  EXPECT_EQ(parseJson(R"("\u0041")").asString(), "A");
}

TEST(Json, ParsesSurrogatePairAsOneFourByteCharacter) {
  // U+1F600 = D83D DE00 in UTF-16, F0 9F 98 80 in UTF-8
  EXPECT_EQ(parseJson(R"("\ud83d\ude00")").asString(), "\xF0\x9F\x98\x80");
}

TEST(Json, LoneHighSurrogateIsAnError) { EXPECT_NE(parseError(R"("\ud83d x")"), ""); }

TEST(Json, HighSurrogateFollowedByNonLowSurrogateIsAnError) {
  EXPECT_NE(parseError(R"("\ud83d\u0041")"), "");
}

TEST(Json, Utf8TextPassesThroughDumpUnescaped) {
  const std::string text = "caf\xC3\xA9 \xF0\x9F\x98\x80";
  EXPECT_EQ(JsonValue(text).dump(0), "\"" + text + "\"");
}

TEST(Json, ParsesLiteralsAndWhitespace) {
  const JsonValue v = parseJson(" \t\r\n[ true , false , null , -1.5e2 ]\n");
  ASSERT_EQ(v.asArray().size(), 4u);
  EXPECT_TRUE(v.asArray()[0].asBool());
  EXPECT_FALSE(v.asArray()[1].asBool());
  EXPECT_TRUE(v.asArray()[2].isNull());
  EXPECT_EQ(v.asArray()[3].asNumber(), -150.0);
}

TEST(Json, TrailingCommaInArrayReportsItsColumn) {
  // "[1,2,]": the unexpected ']' is character 6 of line 1
  const std::string what = parseError("[1,2,]");
  EXPECT_NE(what.find("line 1, column 6"), std::string::npos) << what;
}

TEST(Json, TrailingCommaInObjectReportsLineAndColumn) {
  // the '}' after the trailing comma opens line 3
  const std::string what = parseError("{\n  \"a\": 1,\n}");
  EXPECT_NE(what.find("line 3, column 1"), std::string::npos) << what;
}

TEST(Json, MissingColonReportsPosition) {
  // {"a" 1}: the '1' where ':' belongs is character 6
  const std::string what = parseError("{\"a\" 1}");
  EXPECT_NE(what.find("line 1, column 6"), std::string::npos) << what;
  EXPECT_NE(what.find("':'"), std::string::npos) << what;
}

TEST(Json, BadLiteralReportsPosition) {
  // [1, tru]: the 't' is character 5
  const std::string what = parseError("[1, tru]");
  EXPECT_NE(what.find("line 1, column 5"), std::string::npos) << what;
}

TEST(Json, MisspelledNullIsAnError) {
  EXPECT_NE(parseError("nul"), "");
  EXPECT_NE(parseError("Null"), "");
}

TEST(Json, UnterminatedStringIsAnErrorOnItsLine) {
  const std::string what = parseError("[\n\"abc");
  EXPECT_NE(what.find("unterminated string"), std::string::npos) << what;
  EXPECT_NE(what.find("line 2"), std::string::npos) << what;
}

TEST(Json, TrailingGarbageAfterDocumentReportsPosition) {
  // {"a":1} x: the 'x' is character 9
  const std::string what = parseError("{\"a\":1} x");
  EXPECT_NE(what.find("line 1, column 9"), std::string::npos) << what;
}

TEST(Json, EmptyTextIsAnError) {
  EXPECT_NE(parseError(""), "");
  EXPECT_NE(parseError("  \n "), "");
}

TEST(Json, UnclosedArrayIsAnError) { EXPECT_NE(parseError("[1, 2"), ""); }

TEST(Json, RawControlCharacterInStringIsAnError) { EXPECT_NE(parseError("\"a\nb\""), ""); }

TEST(Json, WrongTypedAccessThrows) {
  const JsonValue n(1.0);
  EXPECT_THROW(n.asString(), JsonError);
  EXPECT_THROW(n.asBool(), JsonError);
  EXPECT_THROW(n.asArray(), JsonError);
  EXPECT_THROW(n.asObject(), JsonError);
  EXPECT_THROW(JsonValue("s").asNumber(), JsonError);
}

TEST(Json, AtMissingKeyThrowsNamingIt) {
  const JsonValue doc = parseJson("{\"a\": 1}");
  try {
    doc.at("median");
    FAIL() << "expected JsonError";
  } catch (const JsonError& e) {
    EXPECT_NE(std::string(e.what()).find("median"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(doc.contains("a"));
  EXPECT_FALSE(doc.contains("median"));
}

TEST(Json, ModifyingACopyLeavesTheOriginalUnchanged) {
  JsonValue original = JsonValue::object();
  original["x"] = 1;
  original["list"].push(1);
  JsonValue copy = original;
  copy["x"] = 2;
  copy["list"].push(2);
  EXPECT_EQ(original.at("x").asNumber(), 1.0);
  EXPECT_EQ(original.at("list").asArray().size(), 1u);
  EXPECT_EQ(copy.at("x").asNumber(), 2.0);
  EXPECT_EQ(copy.at("list").asArray().size(), 2u);
}

TEST(Json, NumbersOutsideTheJsonGrammarAreErrors) {
  for (const char* text : {"+1", "01", "1.", ".5", "-", "1e", "1e+", "--1", "0x10"})
    EXPECT_THROW(parseJson(text), JsonError) << text;
  EXPECT_EQ(parseJson("-0.5e+2").asNumber(), -50.0);
  EXPECT_EQ(parseJson("0").asNumber(), 0.0);
  EXPECT_EQ(parseJson("10E-1").asNumber(), 1.0);
}

TEST(Json, LoneLowSurrogateIsAnError) { EXPECT_THROW(parseJson("\"\\udc00\""), JsonError); }

// ---- the hardened reader (H)

TEST(Json, ByteOrderMarkIsSkipped) {
  EXPECT_EQ(parseJson("\xEF\xBB\xBF{\"steps\": 3}").at("steps").asNumber(), 3.0);
}

TEST(Json, RepeatedMemberIsRefusedNamingBothLines) {
  // the last one used to win without a word
  const std::string e = parseError("{\n  \"steps\": 3,\n  \"smear\": 0.5,\n  \"steps\": 300\n}");
  EXPECT_EQ(e, "JSON line 4, column 3: member \"steps\" appears twice (first on line 2)");
  EXPECT_EQ(parseError("{\"a\": {\"x\": 1}, \"b\": {\"x\": 2}}"), "") << "one name per object";
}

TEST(Json, ErrorsNameTheSourceWhenGivenOne) {
  try {
    parseJson("{\n\"a\": }", "model.json");
    FAIL() << "expected JsonError";
  } catch (const JsonError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("model.json line 2, column 6: expected a value", 0), 0u)
        << e.what();
  }
}

TEST(Json, ValuesKnowTheLineAndColumnTheyWereReadFrom) {
  const JsonValue doc = parseJson("{\n  \"a\": 1,\n  \"b\": [true,\n   \"x\"]\n}");
  EXPECT_EQ(doc.line(), 1);
  EXPECT_EQ(doc.at("a").line(), 2);
  EXPECT_EQ(doc.at("a").column(), 8);
  EXPECT_EQ(doc.at("b").asArray()[1].line(), 4);
  EXPECT_EQ(doc.at("b").asArray()[1].column(), 4);
  EXPECT_EQ(JsonValue(1.0).line(), 0) << "built in code";
}

TEST(Json, JunkInTheTextIsShownEscapedAndCut) {
  const std::string e = parseError("{\"a\": \x1B[2J\xFF\xFE" + std::string(500, '\x01') + "}");
  EXPECT_NE(e.find("found \"\\x1B[2J\\xFF\\xFE\\x01"), std::string::npos) << e;
  for (const char c : e)
    ASSERT_TRUE(static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7F) << e;
  EXPECT_LT(e.size(), 200u) << e;
}

}  // namespace
}  // namespace acrl
