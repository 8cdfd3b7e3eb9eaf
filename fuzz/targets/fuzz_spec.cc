// Fuzz target: the spec loader (spec::parse_spec), on any text load_spec would accept. A spec that
// loads is also run through the derived tables lint uses (expected_uniforms).
#include "common/limits.h"
#include "fuzz_input.h"
#include "lint/lint.h"

namespace fiatlux::fuzz {

int spec_one(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (!acceptable_text(text, limits::kMaxSpecBytes, false)) return 0;
  auto spec = spec::parse_spec("fuzz.json", std::string(text));
  if (!spec) {
    (void)spec.error().where.str();
    return 0;
  }
  (void)lint::expected_uniforms(*spec);
  return 0;
}

}  // namespace fiatlux::fuzz

#ifdef FIATLUX_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fiatlux::fuzz::spec_one(data, size);
}
#endif
