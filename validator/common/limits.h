// Every bound fiatlux puts on untrusted input, in one place (docs/LIMITS.md is the same table for
// people). Student shaders, host code and course specs are read by parsers that would otherwise
// take as much memory, time or stack as the input asks for; each limit below is enforced where the
// input enters, with an Error naming the file (and, where there is one, the position).
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace fiatlux::limits {

// A vertex or fragment shader (common/source.cc, load_text_file's default). A course's shaders are
// a few KiB; glslang's preprocessor and our rules are linear in the size but hold it all in memory.
inline constexpr std::size_t kMaxShaderBytes = std::size_t{1} << 20;  // 1 MiB

// A spec file (spec/spec_loader.cc, load_spec). nlohmann keeps the whole document as a tree of
// nodes about ten times the text's size, and json_positions indexes every value.
inline constexpr std::size_t kMaxSpecBytes = std::size_t{4} << 20;  // 4 MiB

// How deeply a spec's JSON arrays and objects may nest (spec/spec_loader.cc, checked by
// json_depth_exceeded before nlohmann parses). The schema needs 5 levels; 64 leaves room for a
// course's own additions while a 100000-deep `[[[[...` is refused before any recursive code
// (nlohmann's tree, its destructor, the position index) sees it.
inline constexpr int kMaxJsonDepth = 64;

// Elements of one array of structs expanded into GL-style uniform names ("pointLights[63].pos")
// by the reflection (frontend/reflect.cc). Later elements are not checked; a hostile
// `uniform Light l[100000];` costs 64 elements, not 100000.
inline constexpr int kMaxExpandedArrayElements = 64;

// A host C++ file read by `fiatlux lint --host` (hostlint/sources.cc: 4 MiB, an empty file allowed).
inline constexpr std::size_t kMaxHostBytes = std::size_t{4} << 20;  // 4 MiB

// Samples per side of each probe, `fiatlux check --grid N` (cli/check_command.cc): below 4 a term
// has too few samples to decide; 256 × 256 is already 65536 samples a probe.
inline constexpr int kMinGrid = 4;
inline constexpr int kMaxGrid = 256;

// The byte offset of the first '[' or '{' that opens a level deeper than `max_depth`, or nullopt.
// Strings (with their escapes) are skipped, so brackets inside them do not count. Linear, no
// recursion: safe on any input, valid JSON or not.
inline std::optional<std::size_t> json_depth_exceeded(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

}  // namespace fiatlux::limits
