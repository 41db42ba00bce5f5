#include <gtest/gtest.h>

#include <cstring>

#include "core/blob_file.h"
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

// Only well-formed UTF-8 is read (RFC 3629): whatever is read can be written again, so a key of
// bytes 0xFF 0xBB 0xBF (a byte order mark with a flipped bit, found by fuzzing the trajectory
// reader) no longer makes nlohmann::json throw when the scenario inside is written out.
TEST(JsonReader, OnlyWellFormedUtf8IsRead) {
    JsonDocument doc;
    Diagnostic err;
    for (const char* bad : {"\xff\xbb\xbf", "\xf5\x80\x80\x80", "\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80", "\xf0\x8f\xbf\xbf", "\xf4\x90\x80\x80",
                            "\xe2\x82", "\x80"}) {
        const std::string text = std::string("{\"") + bad + "k\": 1}";
        EXPECT_FALSE(parseJson(text, doc, err)) << text;
        EXPECT_NE(err.message.find("invalid UTF-8"), std::string::npos) << err.message;
    }
    for (const char* good : {"\xc2\x80", "\xdf\xbf", "\xe0\xa0\x80", "\xed\x9f\xbf", "\xee\x80\x80", "\xf0\x90\x80\x80", "\xf4\x8f\xbf\xbf"}) {
        const std::string text = std::string("{\"") + good + "\": 1}";
        ASSERT_TRUE(parseJson(text, doc, err)) << err.message;
        EXPECT_NO_THROW((void)doc.root.dump()) << text;
    }
}

// The container of Seeker's checkpoints (core/blob_file.h).
TEST(BlobFile, RoundTripAndEveryDamageRefused) {
    EXPECT_EQ(seeker::crc32("123456789"), 0xCBF43926u);
    const float a[3] = {1.5f, -2.0f, 3.25f};
    const uint8_t b[2] = {7, 9};
    seeker::BlobFileWriter w;
    w.addF32("a", a, 3);
    w.addU8("b", b, 2);
    const std::string bytes = w.finish("SEEKTEST", {{"kind", "test"}});
    seeker::BlobFile f;
    std::string why;
    ASSERT_TRUE(f.parse(bytes, "SEEKTEST", why)) << why;
    EXPECT_EQ(f.header().value("kind", ""), "test");
    EXPECT_FALSE(f.header().contains("blobs"));
    std::string_view v;
    ASSERT_TRUE(f.get("a", seeker::BlobType::F32, 3, v, why)) << why;
    float back[3];
    std::memcpy(back, v.data(), sizeof back);
    EXPECT_EQ(back[2], 3.25f);
    EXPECT_FALSE(f.get("a", seeker::BlobType::F32, 4, v, why));
    EXPECT_NE(why.find("has 3 f32 values where 4 f32 belong"), std::string::npos) << why;
    EXPECT_FALSE(f.get("b", seeker::BlobType::F32, 2, v, why));
    EXPECT_FALSE(f.get("c", seeker::BlobType::U8, 1, v, why));
    EXPECT_FALSE(f.parse(bytes, "SEEKCKPT", why));  // another kind of file
    for (size_t cut = 0; cut < bytes.size(); ++cut) EXPECT_FALSE(f.parse(bytes.substr(0, cut), "SEEKTEST", why)) << cut;
    for (size_t at = 8; at < bytes.size(); ++at) {  // any one byte changed is caught
        std::string flipped = bytes;
        flipped[at] = char(flipped[at] ^ 0x01);
        EXPECT_FALSE(f.parse(flipped, "SEEKTEST", why)) << at;
    }
}

TEST(JsonReader, AByteOrderMarkIsSkippedAndUtf16Named) {
    JsonDocument doc;
    Diagnostic err;
    ASSERT_TRUE(parseJson("\xEF\xBB\xBF{\"a\": 1,\n \"b\": 2}", doc, err)) << err.message;
    EXPECT_EQ(doc.root["b"], 2);
    EXPECT_EQ(doc.locate("a").column, 7);  // counted as an editor shows it, after the mark
    EXPECT_FALSE(parseJson("{\"a\": tru}", doc, err));
    const int plain = err.column;
    EXPECT_FALSE(parseJson("\xEF\xBB\xBF{\"a\": tru}", doc, err));
    EXPECT_EQ(err.column, plain);
    EXPECT_FALSE(parseJson(std::string("\xFF\xFE{\0\"\0", 6), doc, err));
    EXPECT_EQ(err.message, "the file is UTF-16: save it as UTF-8");
    EXPECT_FALSE(parseJson("{\"a\": 1}\xEF\xBB\xBF", doc, err));  // only at the start
}
