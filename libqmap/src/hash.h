// The project's seeded hash (never rand() or a standard-library distribution,
// whose output differs between libraries): splitmix64 finalisers chained over
// (seed, stream, index), then 53 bits to a double in [0, 1).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace qmap::detail {

inline std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// A scene seed is any finite double; its integer part (truncated toward 0)
// is the seed. Integer parts beyond the int64 range hash their IEEE bits.
inline std::uint64_t seedBits(double seed) {
    const double t = std::trunc(seed);
    if (std::fabs(t) < 9.2e18) {
        return static_cast<std::uint64_t>(static_cast<std::int64_t>(t));
    }
    std::uint64_t bits = 0;
    std::memcpy(&bits, &t, sizeof bits);
    return bits;
}

inline std::uint64_t hash(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
    return splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ index);
}

// Uniform in [0, 1).
inline double uniform01(std::uint64_t h) {
    return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace qmap::detail
