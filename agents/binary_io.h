#pragma once
// Little binary writer/reader for checkpoints: tagged fields so a corrupt or foreign file fails with
// a message naming the file and the field instead of loading garbage.
#include <Eigen/Core>

#include <cstdint>
#include <cstring>
#include <string>

#include "common/error.h"

namespace usc {

class BinWriter {
 public:
  void raw(const void* p, size_t n) { out_.append(static_cast<const char*>(p), n); }
  void tag(const char* t) { const uint32_t n = static_cast<uint32_t>(std::strlen(t)); raw(&n, 4); raw(t, n); }
  void u64(uint64_t v) { raw(&v, 8); }
  void i64(int64_t v) { raw(&v, 8); }
  void f64(double v) { raw(&v, 8); }
  void str(const std::string& s) { u64(s.size()); raw(s.data(), s.size()); }
  void floats(const float* p, int64_t n) { i64(n); raw(p, static_cast<size_t>(n) * sizeof(float)); }
  void doubles(const double* p, int64_t n) { i64(n); raw(p, static_cast<size_t>(n) * sizeof(double)); }
  template <class V> void vec(const V& v) { floats(v.data(), v.size()); }
  const std::string& data() const { return out_; }

 private:
  std::string out_;
};

class BinReader {
 public:
  BinReader(const std::string& data, const std::string& path) : d_(data), path_(path) {}
  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw UscError(path_ + ": " + field + ": " + why);
  }
  void raw(void* p, size_t n, const char* field) {
    if (pos_ + n > d_.size()) fail(field, "checkpoint is truncated");
    std::memcpy(p, d_.data() + pos_, n);
    pos_ += n;
  }
  void tag(const char* t) {
    uint32_t n = 0;
    raw(&n, 4, t);
    if (n != std::strlen(t) || pos_ + n > d_.size() || d_.compare(pos_, n, t) != 0)
      fail(t, "checkpoint is corrupt (field missing)");
    pos_ += n;
  }
  // True when the next field is tag t (nothing is consumed): optional blocks get a clear error.
  bool next_is(const char* t) const {
    uint32_t n = 0;
    if (pos_ + 4 > d_.size()) return false;
    std::memcpy(&n, d_.data() + pos_, 4);
    return n == std::strlen(t) && pos_ + 4 + n <= d_.size() && d_.compare(pos_ + 4, n, t) == 0;
  }
  uint64_t u64(const char* f) { uint64_t v; raw(&v, 8, f); return v; }
  int64_t i64(const char* f) { int64_t v; raw(&v, 8, f); return v; }
  double f64(const char* f) { double v; raw(&v, 8, f); return v; }
  std::string str(const char* f) {
    const uint64_t n = u64(f);
    if (n > d_.size() - pos_) fail(f, "checkpoint is truncated");
    std::string s = d_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  // Reads exactly `expect` floats into p (the caller's shape), naming the field on a mismatch.
  void floats(float* p, int64_t expect, const char* f) {
    const int64_t n = i64(f);
    if (n != expect)
      fail(f, "size " + std::to_string(n) + " in the checkpoint but " + std::to_string(expect) + " expected");
    raw(p, static_cast<size_t>(n) * sizeof(float), f);
  }
  void doubles(double* p, int64_t expect, const char* f) {
    const int64_t n = i64(f);
    if (n != expect)
      fail(f, "size " + std::to_string(n) + " in the checkpoint but " + std::to_string(expect) + " expected");
    raw(p, static_cast<size_t>(n) * sizeof(double), f);
  }
  template <class V> void vec(V& v, const char* f) { floats(v.data(), v.size(), f); }
  bool at_end() const { return pos_ == d_.size(); }

 private:
  const std::string& d_;
  std::string path_;
  size_t pos_ = 0;
};

}  // namespace usc
