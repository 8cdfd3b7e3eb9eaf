// What the fuzz targets share: the fixtures they build once (the default spec, the reference pair
// compiled), the rules load_text_file applies before any parser sees a file, and ByteReader, which
// turns fuzzed bytes into strings and numbers for the report writers. Compiled both into the
// libFuzzer executables (fuzz/) and, without libFuzzer, into the regression replay test
// (tests/regressions/), so a crashing input is replayed through exactly the same code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>

#include "common/source.h"
#include "spec/spec.h"

namespace fiatlux::fuzz {

// The entry points, one per target (fuzz_<name>.cc). Each returns 0 and must not crash, leak or
// hit undefined behaviour on any input.
int spec_one(const std::uint8_t* data, std::size_t size);
int lint_one(const std::uint8_t* data, std::size_t size);
int hostlint_one(const std::uint8_t* data, std::size_t size);
int report_one(const std::uint8_t* data, std::size_t size);

// specs/cse167.json, loaded once (the source tree's path is compiled in).
const spec::Spec& default_spec();

// True when load_text_file would accept these bytes as a file's text: not over max_bytes, not
// empty (unless allowed), no NUL, valid UTF-8. The fuzzers skip other inputs, since no parser sees
// them in fiatlux.
bool acceptable_text(std::string_view text, std::size_t max_bytes, bool allow_empty);

// The shader pair in one input: the vertex shader, a separator byte 0x00 (which no accepted shader
// holds), the fragment shader. Without a separator both stages get the whole input.
void split_pair(std::string_view input, std::string& vertex, std::string& fragment);

// Reads typed values from fuzzed bytes; past the end every read returns zero or empty.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  bool flag() { return (byte() & 1) != 0; }
  int small(int max) { return max <= 0 ? 0 : byte() % (max + 1); }  // 0..max
  int integer() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | byte();
    std::int32_t s;
    std::memcpy(&s, &v, sizeof s);
    return s;
  }
  // A double that is often special: NaN, ±Inf, ±0, huge, tiny, or any bit pattern.
  double number() {
    switch (byte() % 10) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return std::numeric_limits<double>::infinity();
      case 2: return -std::numeric_limits<double>::infinity();
      case 3: return -0.0;
      case 4: return std::numeric_limits<double>::max();
      case 5: return std::numeric_limits<double>::denorm_min();
      case 6: return static_cast<double>(integer());
      case 7: return static_cast<double>(byte()) / 64.0;
      default: {
        std::uint64_t v = 0;
        for (int i = 0; i < 8; ++i) v = (v << 8) | byte();
        double d;
        std::memcpy(&d, &v, sizeof d);
        return d;
      }
    }
  }
  // A string of up to max_len bytes, made valid UTF-8 (every other fiatlux input is validated
  // before it reaches a report, see acceptable_text), with control characters, quotes, <&> and
  // multi-byte sequences as they come.
  std::string text(std::size_t max_len = 64);

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace fiatlux::fuzz
