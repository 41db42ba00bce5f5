#include <gtest/gtest.h>

#include "core/zip_check.h"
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

// The archive check that runs before LibTorch reads a checkpoint (core/zip_check.h).
namespace {
void put(std::string& s, uint64_t v, int bytes) {
    for (int k = 0; k < bytes; ++k) s.push_back(char((v >> (8 * k)) & 0xFF));
}
// A stored (uncompressed) zip of the given entries, as LibTorch writes them.
std::string storedZip(const std::vector<std::pair<std::string, std::string>>& entries) {
    std::string out, dir;
    for (const auto& [name, data] : entries) {
        const uint64_t at = out.size();
        const uint32_t crc = seeker::crc32(data);
        put(out, 0x04034b50, 4), put(out, 20, 2), put(out, 0, 2), put(out, 0, 2), put(out, 0, 4);
        put(out, crc, 4), put(out, data.size(), 4), put(out, data.size(), 4), put(out, name.size(), 2), put(out, 0, 2);
        out += name + data;
        put(dir, 0x02014b50, 4), put(dir, 20, 2), put(dir, 20, 2), put(dir, 0, 2), put(dir, 0, 2), put(dir, 0, 4);
        put(dir, crc, 4), put(dir, data.size(), 4), put(dir, data.size(), 4), put(dir, name.size(), 2), put(dir, 0, 2), put(dir, 0, 2);
        put(dir, 0, 2), put(dir, 0, 2), put(dir, 0, 4), put(dir, at, 4);
        dir += name;
    }
    const uint64_t dirAt = out.size();
    out += dir;
    put(out, 0x06054b50, 4), put(out, 0, 2), put(out, 0, 2), put(out, entries.size(), 2), put(out, entries.size(), 2);
    put(out, dir.size(), 4), put(out, dirAt, 4), put(out, 0, 2);
    return out;
}
}  // namespace

TEST(ZipCheck, Crc32AndSoundAndDamagedArchives) {
    EXPECT_EQ(seeker::crc32("123456789"), 0xCBF43926u);
    const std::string zip = storedZip({{"archive/data.pkl", "pickled bytes"}, {"archive/version", "3\n"}});
    std::string why;
    EXPECT_TRUE(seeker::checkStoredZip(zip, why)) << why;
    std::string flipped = zip;
    flipped[30 + 16 + 3] ^= 0x20;  // inside the first entry's data (after its header and name)
    EXPECT_FALSE(seeker::checkStoredZip(flipped, why));
    EXPECT_NE(why.find("'archive/data.pkl' fails its checksum"), std::string::npos) << why;
    for (size_t cut = 0; cut < zip.size(); ++cut) {
        EXPECT_FALSE(seeker::checkStoredZip(zip.substr(0, cut), why)) << cut;
        EXPECT_FALSE(why.empty());
    }
    std::string wrongOffset = zip;
    wrongOffset[wrongOffset.size() - 6] = char(0x7F);  // the directory's offset now points past the end
    EXPECT_FALSE(seeker::checkStoredZip(wrongOffset, why));
}
