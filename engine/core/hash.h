#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace seeker {

// FNV-1a, 64 bit: cheap, stable, good enough to fingerprint a whole simulated run.
class Fnv1a64 {
public:
    void bytes(const void* data, size_t n) {
        auto p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) {
            h_ ^= p[i];
            h_ *= 0x100000001B3ull;
        }
    }
    void f64(double v) {
        if (v == 0.0) v = 0.0;  // -0 and +0 hash alike
        bytes(&v, sizeof v);
    }
    void u64(uint64_t v) { bytes(&v, sizeof v); }
    void str(std::string_view s) { bytes(s.data(), s.size()); }
    uint64_t value() const { return h_; }
    std::string hex() const;

private:
    uint64_t h_ = 0xCBF29CE484222325ull;
};

// SHA-256 for content addresses (scenario hashes, artifact hashes).
std::string sha256Hex(std::string_view data);

}  // namespace seeker
