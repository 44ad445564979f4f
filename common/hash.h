#pragma once
// FNV-1a 64-bit over raw bytes: the trajectory and parameter hashes used by determinism tests.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace usc {

class Hasher {
 public:
  void bytes(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) { h_ ^= p[i]; h_ *= 0x100000001B3ull; }
  }
  void f64(double v) { bytes(&v, sizeof v); }
  void f32(float v) { bytes(&v, sizeof v); }
  void u64(uint64_t v) { bytes(&v, sizeof v); }
  template <class It> void range_f64(It b, It e) { for (; b != e; ++b) f64(static_cast<double>(*b)); }
  uint64_t value() const { return h_; }
  std::string hex() const { char buf[17]; std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_)); return buf; }

 private:
  uint64_t h_ = 0xCBF29CE484222325ull;
};

}  // namespace usc
