#pragma once
// A 64-bit checksum over byte ranges (FNV-1a on 8-byte words with a final mix): fast enough for
// gigabyte checkpoints and enough to tell a truncated or corrupted file. Not cryptographic.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace froude::io {

class Checksum {
public:
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      mix(w);
    }
    std::uint64_t tail = 0;
    if (n > i) std::memcpy(&tail, p + i, n - i); // (an empty range may come with a null pointer)
    mix(tail ^ (std::uint64_t(n) << 56)); // the length, so "ab" + "" differs from "a" + "b"
  }
  std::uint64_t value() const {
    std::uint64_t h = h_;
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    return h;
  }

private:
  void mix(std::uint64_t w) { h_ = (h_ ^ w) * 0x100000001b3ULL; }
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

} // namespace froude::io
