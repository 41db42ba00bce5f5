#pragma once
// A structural check of a zip archive as LibTorch writes it: the central directory must be
// whole, every entry must lie inside the file behind a matching local header, and every stored
// (uncompressed) entry, which is every tensor, must match its CRC-32. Run before
// the bytes reach LibTorch, whose reader leaks or fails obscurely on damaged input; our message
// names the damaged entry instead.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace seeker {

uint32_t crc32(std::string_view data);

struct ZipEntry {
    std::string name;
    size_t dataOffset = 0;  // where the entry's (possibly compressed) bytes begin
    size_t size = 0;        // compressed size
    bool stored = true;     // uncompressed: bytes.substr(dataOffset, size) is the content
};

// True when sound, with the entries listed when `entries` is given; otherwise false with `why`
// saying what is wrong (a sentence fragment).
bool checkStoredZip(std::string_view bytes, std::string& why, std::vector<ZipEntry>* entries = nullptr);

}  // namespace seeker
