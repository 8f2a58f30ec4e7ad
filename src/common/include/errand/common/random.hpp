#pragma once
// errand's reproducible random numbers. std:: distributions differ between standard libraries, so
// the same seed would give different results on different machines; this generator (SplitMix64)
// and its derived draws are fully specified here and give the same generated homes, noise floors
// and sampled sentences everywhere.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace errand {

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // In [0, 1).
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // In [low, high).
  double uniform(double low, double high) { return low + (high - low) * unit(); }
  // In [0, n); 0 when n is 0.
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
  bool chance(double probability) { return unit() < probability; }

 private:
  std::uint64_t state_;
};

// A stable 64-bit hash of a text (FNV-1a), for values that must depend on a name only.
[[nodiscard]] inline std::uint64_t stable_hash(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace errand
