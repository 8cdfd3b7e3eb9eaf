// Fuzz target: the lint front end. The input is a shader pair (split_pair: vertex, 0x00,
// fragment) compiled by glslang, reflected, and checked by every lint rule against the default
// spec; the diagnostics then go through the text and JSON writers as `fiatlux lint` prints them.
#include "common/limits.h"
#include "fuzz_input.h"
#include "lint/lint.h"
#include "report/lint_report.h"

namespace fiatlux::fuzz {

int lint_one(const std::uint8_t* data, std::size_t size) {
  std::string vertex, fragment;
  split_pair(std::string_view(reinterpret_cast<const char*>(data), size), vertex, fragment);
  if (!acceptable_text(vertex, limits::kMaxShaderBytes, false) ||
      !acceptable_text(fragment, limits::kMaxShaderBytes, false))
    return 0;
  const SourceFile v{"fuzz.vert", vertex}, f{"fuzz.frag", fragment};
  auto result = lint::run_lint(default_spec(), v, f);
  (void)report::lint_text(result.diagnostics, report::TextStyle{true});
  (void)report::lint_json(result.diagnostics).dump(2);
  return 0;
}

}  // namespace fiatlux::fuzz

#ifdef FIATLUX_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fiatlux::fuzz::lint_one(data, size);
}
#endif
