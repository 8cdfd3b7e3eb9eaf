// Fuzz target: the host-code scanner and rules (`fiatlux lint --host`). The input is one host
// file (read as C++, Rust, JavaScript and Python in turn), checked against the reference shader
// pair (compiled once) and the default spec.
#include <fstream>
#include <sstream>

#include "common/limits.h"
#include "fuzz_input.h"
#include "hostlint/hostlint.h"
#include "lint/lint.h"

namespace fiatlux::fuzz {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const lint::LintResult& reference_pair() {
  static const lint::LintResult result = [] {
    const std::string dir = std::string(FIATLUX_SOURCE_DIR) + "/shaders/reference/";
    const SourceFile v{dir + "shader.vert", read_file(dir + "shader.vert")};
    const SourceFile f{dir + "shader.frag", read_file(dir + "shader.frag")};
    return lint::run_lint(default_spec(), v, f);
  }();
  return result;
}

}  // namespace

int hostlint_one(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (!acceptable_text(text, limits::kMaxHostBytes, true)) return 0;
  // The same bytes as each host language's file: every lexer meets them.
  for (const char* name : {"fuzz.cpp", "fuzz.rs", "fuzz.js", "fuzz.py"}) {
    const std::vector<SourceFile> host{SourceFile{name, std::string(text)}};
    DiagnosticSink sink;
    hostlint::run_host_lint(default_spec(), reference_pair().compiled, host, sink);
    sink.sort();
    for (const auto& d : sink.items()) (void)d.where.str();
  }
  return 0;
}

}  // namespace fiatlux::fuzz

#ifdef FIATLUX_LIBFUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fiatlux::fuzz::hostlint_one(data, size);
}
#endif
