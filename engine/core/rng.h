#pragma once
// Our own generator and distributions: std:: distributions differ between standard
// libraries, and an episode seed must give the same targets on every build.
#include <cmath>
#include <cstdint>

namespace seeker {

inline uint64_t splitmix64(uint64_t& state) {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// xoshiro256** (Blackman & Vigna), seeded through splitmix64.
class Rng {
public:
    explicit Rng(uint64_t seed = 0) { reseed(seed); }

    void reseed(uint64_t seed) {
        uint64_t sm = seed;
        for (auto& w : s_) w = splitmix64(sm);
        hasSpareNormal_ = false;
    }

    // A generator for an independent purpose derived from one seed ("stream" names the purpose).
    static Rng derived(uint64_t seed, uint64_t stream) {
        uint64_t sm = seed ^ (stream * 0xD1B54A32D192ED03ull);
        return Rng(splitmix64(sm));
    }

    uint64_t next() {
        const uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    // Uniform in [0, 1) with 53 random bits.
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Uniform integer in [0, n), n > 0 (Lemire's rejection keeps it unbiased).
    uint64_t below(uint64_t n) {
        uint64_t x = next();
        __uint128_t m = __uint128_t(x) * n;
        uint64_t l = uint64_t(m);
        if (l < n) {
            uint64_t t = -n % n;
            while (l < t) {
                x = next();
                m = __uint128_t(x) * n;
                l = uint64_t(m);
            }
        }
        return uint64_t(m >> 64);
    }
    // Standard normal (Marsaglia polar method).
    double normal() {
        if (hasSpareNormal_) {
            hasSpareNormal_ = false;
            return spareNormal_;
        }
        double u, v, s;
        do {
            u = uniform(-1.0, 1.0);
            v = uniform(-1.0, 1.0);
            s = u * u + v * v;
        } while (s >= 1.0 || s == 0.0);
        const double f = std::sqrt(-2.0 * std::log(s) / s);
        spareNormal_ = v * f;
        hasSpareNormal_ = true;
        return u * f;
    }

    struct State {
        uint64_t s[4];
        bool hasSpare;
        double spare;
    };
    State state() const { return {{s_[0], s_[1], s_[2], s_[3]}, hasSpareNormal_, spareNormal_}; }
    void setState(const State& st) {
        for (int i = 0; i < 4; ++i) s_[i] = st.s[i];
        hasSpareNormal_ = st.hasSpare;
        spareNormal_ = st.spare;
    }

private:
    static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    uint64_t s_[4];
    bool hasSpareNormal_ = false;
    double spareNormal_ = 0.0;
};

}  // namespace seeker
