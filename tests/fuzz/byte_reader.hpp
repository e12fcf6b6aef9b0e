#pragma once
// Decodes structured values from a fuzzer's bytes; past the end every value is 0 or empty,
// so every input decodes to something.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace ibl::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  // A value in [lo, hi].
  int range(int lo, int hi) { return lo + byte() % (hi - lo + 1); }
  // A string: one length byte, then up to that many bytes.
  std::string string() {
    std::size_t n = byte();
    n = std::min(n, size_ - pos_);
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }
  float number() {
    std::uint8_t b[4] = {byte(), byte(), byte(), byte()};
    float v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }
  bool atEnd() const { return pos_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace ibl::fuzz
