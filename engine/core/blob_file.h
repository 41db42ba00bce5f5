#pragma once
// A checksummed container for named binary arrays with a JSON header, read without trusting a
// byte of it (Seeker's checkpoints; no LibTorch involved, so a damaged or hostile file meets
// only this code, which is fuzzed):
//   8 bytes   magic, chosen by the file kind ("SEEKCKPT")
//   u64 LE    header length H (at most 16 MiB)
//   H bytes   header, JSON: the kind's own fields plus "blobs": [{"name", "type": "f32"|"u8",
//             "offset", "bytes", "crc32"}], offsets counted from the start of the data region
//   u32 LE    CRC-32 of the header bytes
//   data      the blobs, little-endian, back to back; the file ends where the last one ends
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/file_io.h"

namespace seeker {

uint32_t crc32(std::string_view data);

enum class BlobType { F32, U8 };

class BlobFileWriter {
public:
    void addF32(const std::string& name, const float* data, size_t count);
    void addU8(const std::string& name, const uint8_t* data, size_t count);
    // The whole file; `header` must be an object and must not hold "blobs".
    std::string finish(std::string_view magic, nlohmann::json header) const;

private:
    struct Entry {
        std::string name;
        BlobType type;
        std::string bytes;
    };
    std::vector<Entry> entries_;
};

class BlobFile {
public:
    // False with a reason (a sentence fragment) when the bytes are not a sound file of this
    // magic: cut short, checksums that do not match, a header that is not what it must be.
    bool parse(std::string_view bytes, std::string_view magic, std::string& why);
    // The same checks of an open file's header and table of contents, its arrays left on disk:
    // get() reads one when asked and checks its checksum then. `file` must outlive this object.
    bool parseHeaderOf(const InputFile& file, std::string_view magic, std::string& why);
    const nlohmann::json& header() const { return header_; }
    bool has(const std::string& name) const { return entries_.count(name) != 0; }
    // The blob's bytes when it exists with this type and exactly `count` elements (and, read from
    // a file, when it can be read and matches its checksum).
    bool get(const std::string& name, BlobType type, size_t count, std::string_view& out, std::string& why) const;

private:
    struct Entry {
        BlobType type;
        uint64_t offset, bytes;
        uint32_t crc;
    };
    // The header and table of a file of fileSize bytes whose first bytes are `head` (at least
    // the magic, the header and its checksum).
    bool parseHead(std::string_view head, uint64_t fileSize, std::string_view magic, std::string& why);
    nlohmann::json header_;
    std::map<std::string, Entry> entries_;
    uint64_t dataStart_ = 0;
    std::string_view bytes_;                           // parse(): the whole file
    const InputFile* file_ = nullptr;                  // parseHeaderOf(): the file
    mutable std::map<std::string, std::string> read_;  // the blobs read from file_
};

}  // namespace seeker
