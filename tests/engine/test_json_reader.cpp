#include <gtest/gtest.h>

#include "json/json_reader.h"

using namespace seeker;

TEST(JsonReader, RecordsPositionsOfNestedValues) {
    JsonDocument doc;
    Diagnostic err;
    ASSERT_TRUE(parseJson("{\n  \"a\": {\"b\": [1, 2,\n   3]}\n}", doc, err));
    EXPECT_EQ(doc.root["a"]["b"][2], 3);
    EXPECT_EQ(doc.locate("a").line, 2);
    EXPECT_EQ(doc.locate("a").column, 8);
    EXPECT_EQ(doc.locate("a.b[2]").line, 3);
    EXPECT_EQ(doc.locate("a.b[2]").column, 4);
    // Unknown paths fall back to the nearest ancestor.
    EXPECT_EQ(doc.locate("a.b[7].c").line, 2);
}

TEST(JsonReader, SyntaxErrorsHaveLineAndColumn) {
    JsonDocument doc;
    Diagnostic err;
    EXPECT_FALSE(parseJson("{\n  \"a\": 1,\n  \"b\": tru\n}", doc, err));
    EXPECT_EQ(err.line, 3);
    EXPECT_NE(err.message.find("literal"), std::string::npos);
    EXPECT_FALSE(parseJson("{\"a\": 1, \"a\": 2}", doc, err));
    EXPECT_NE(err.message.find("duplicate"), std::string::npos);
    EXPECT_FALSE(parseJson("{\"a\": 1e999}", doc, err));
    EXPECT_NE(err.message.find("out of range"), std::string::npos);
    EXPECT_FALSE(parseJson("{\"a\": NaN}", doc, err));
    EXPECT_FALSE(parseJson("", doc, err));
    EXPECT_FALSE(parseJson("{\"a\": \"x\x01\"}", doc, err));
    EXPECT_FALSE(parseJson("{\"a\": 1} trailing", doc, err));
}

TEST(JsonReader, DeepNestingIsRefusedNotOverflowed) {
    std::string deep(100000, '[');
    JsonDocument doc;
    Diagnostic err;
    EXPECT_FALSE(parseJson(deep, doc, err));
    EXPECT_NE(err.message.find("nesting"), std::string::npos);
}

TEST(JsonReader, Utf8AndEscapes) {
    JsonDocument doc;
    Diagnostic err;
    ASSERT_TRUE(parseJson(R"({"s": "caf\u00e9 \ud83d\ude00 é"})", doc, err));
    EXPECT_EQ(doc.root["s"].get<std::string>(), "café 😀 é");
    EXPECT_FALSE(parseJson("{\"s\": \"\xff\"}", doc, err));
}
