#include "core/zip_check.h"

#include <array>

namespace seeker {

namespace {

std::array<uint32_t, 256> makeCrcTable() {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
        uint32_t c = n;
        for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        t[n] = c;
    }
    return t;
}

uint64_t le(std::string_view b, size_t at, int bytes) {
    uint64_t v = 0;
    for (int k = bytes - 1; k >= 0; --k) v = (v << 8) | uint8_t(b[at + size_t(k)]);
    return v;
}

constexpr uint32_t kLocalHeader = 0x04034b50, kCentralHeader = 0x02014b50, kEnd = 0x06054b50;
constexpr uint32_t kZip64End = 0x06064b50, kZip64Locator = 0x07064b50;
constexpr size_t kMaxEntries = 100000;

}  // namespace

uint32_t crc32(std::string_view data) {
    static const std::array<uint32_t, 256> table = makeCrcTable();
    uint32_t c = 0xFFFFFFFFu;
    for (char ch : data) c = table[(c ^ uint8_t(ch)) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

bool checkStoredZip(std::string_view b, std::string& why, std::vector<ZipEntry>* list) {
    const size_t n = b.size();
    auto fits = [n](uint64_t at, uint64_t len) { return at <= n && len <= n - at; };
    // The end record: the last 22 bytes, or earlier when the archive has a comment.
    size_t end = std::string_view::npos;
    for (size_t back = 22; back <= n && back <= 22 + 65535; ++back)
        if (le(b, n - back, 4) == kEnd) {
            end = n - back;
            break;
        }
    if (end == std::string_view::npos) return why = "no zip end record (the file is cut short or is not an archive)", false;
    if (le(b, end + 4, 2) != 0 || le(b, end + 6, 2) != 0 || le(b, end + 8, 2) != le(b, end + 10, 2))
        return why = "it is a multi-part archive", false;
    uint64_t entries = le(b, end + 10, 2), dirSize = le(b, end + 12, 4), dirOffset = le(b, end + 16, 4);
    if (entries == 0xFFFF || dirSize == 0xFFFFFFFF || dirOffset == 0xFFFFFFFF) {
        // Zip64: a locator just before the end record points at the zip64 end record.
        if (end < 20 || le(b, end - 20, 4) != kZip64Locator) return why = "its zip64 end record is missing", false;
        const uint64_t at = le(b, end - 20 + 8, 8);
        if (!fits(at, 56) || le(b, size_t(at), 4) != kZip64End) return why = "its zip64 end record is damaged", false;
        entries = le(b, size_t(at) + 32, 8);
        dirSize = le(b, size_t(at) + 40, 8);
        dirOffset = le(b, size_t(at) + 48, 8);
    }
    if (entries == 0 || entries > kMaxEntries) return why = "its zip directory lists " + std::to_string(entries) + " entries", false;
    if (!fits(dirOffset, dirSize)) return why = "its zip directory lies outside the file", false;
    if (list) list->clear();
    size_t p = size_t(dirOffset);
    const size_t dirEnd = size_t(dirOffset + dirSize);
    for (uint64_t e = 0; e < entries; ++e) {
        if (p + 46 > dirEnd || le(b, p, 4) != kCentralHeader) return why = "its zip directory is damaged at entry " + std::to_string(e), false;
        const uint64_t flags = le(b, p + 8, 2), method = le(b, p + 10, 2), crc = le(b, p + 16, 4), disk = le(b, p + 34, 2);
        uint64_t csize = le(b, p + 20, 4), usize = le(b, p + 24, 4), local = le(b, p + 42, 4);
        const size_t nameLen = size_t(le(b, p + 28, 2)), extraLen = size_t(le(b, p + 30, 2)), commentLen = size_t(le(b, p + 32, 2));
        if (p + 46 + nameLen + extraLen + commentLen > dirEnd) return why = "its zip directory is damaged at entry " + std::to_string(e), false;
        std::string name(b.substr(p + 46, nameLen));
        for (char& c : name)
            if (uint8_t(c) < 0x20 || uint8_t(c) >= 0x7F) c = '?';  // names reach messages
        // Zip64 sizes and offset, in the order the spec gives, for the fields that overflowed.
        for (size_t x = p + 46 + nameLen, xEnd = x + extraLen; x + 4 <= xEnd;) {
            const uint64_t id = le(b, x, 2), len = le(b, x + 2, 2);
            if (x + 4 + len > xEnd) break;
            if (id == 0x0001) {
                size_t q = x + 4;
                auto take = [&](uint64_t& field) {
                    if (field == 0xFFFFFFFF && q + 8 <= x + 4 + len) {
                        field = le(b, q, 8);
                        q += 8;
                    }
                };
                take(usize);
                take(csize);
                take(local);
            }
            x += 4 + size_t(len);
        }
        // Only a data descriptor (bit 3) and UTF-8 names (bit 11) are allowed: no encryption.
        if ((flags & ~uint64_t(0x0808)) != 0) return why = "entry '" + name + "' uses zip features Seeker does not write (encryption?)", false;
        if (disk != 0) return why = "entry '" + name + "' belongs to a multi-part archive", false;
        // LibTorch stores tensors uncompressed and deflates a few small records (code, debug).
        if (method != 0 && method != 8) return why = "entry '" + name + "' uses an unknown compression method", false;
        if (method == 0 && csize != usize) return why = "entry '" + name + "' has inconsistent sizes", false;
        if (!fits(local, 30) || le(b, size_t(local), 4) != kLocalHeader)
            return why = "entry '" + name + "' has no local header where the directory says", false;
        if (le(b, size_t(local) + 6, 2) != flags || le(b, size_t(local) + 8, 2) != method)
            return why = "entry '" + name + "' has a local header that disagrees with the directory", false;
        const uint64_t dataAt = local + 30 + le(b, size_t(local) + 26, 2) + le(b, size_t(local) + 28, 2);
        if (!fits(dataAt, csize)) return why = "entry '" + name + "' runs past the end of the file (cut short?)", false;
        // Stored entries (every tensor) are checked here; deflated ones by the reader as it inflates.
        if (method == 0 && crc32(b.substr(size_t(dataAt), size_t(usize))) != crc) return why = "entry '" + name + "' fails its checksum", false;
        if (list) list->push_back(ZipEntry{name, size_t(dataAt), size_t(csize), method == 0});
        p += 46 + nameLen + extraLen + commentLen;
    }
    return true;
}

}  // namespace seeker
