// A #version above the grader's driver's: compiled at the driver's highest when nothing newer is
// used, else the check's own error (never the student's fail).
#include <algorithm>
#include <cctype>

#include "check/internal/check_steps.h"

namespace fiatlux::check {
namespace {

// The driver refused the shaders' #version only: "GLSL 4.60 is not supported. Supported versions
// are: 1.10, ..., 4.50, 1.00 ES, ...". Returns the highest desktop version it lists (0 when the
// messages say something else).
int driver_version_limit(const DiagnosticSink& driver) {
  int best = 0;
  bool refused = false;
  for (const auto& d : driver.items()) {
    const auto& m = d.message;
    if (m.find("is not supported") == std::string::npos || m.find("GLSL") == std::string::npos)
      continue;
    refused = true;
    auto at = m.find("Supported versions are:");
    if (at == std::string::npos) continue;
    // "1.10, 1.20, ..., 4.50, 1.00 ES, and 3.00 ES": digits '.' digits, not followed by " ES".
    for (size_t i = at; i + 3 < m.size(); ++i) {
      if (!std::isdigit(static_cast<unsigned char>(m[i])) || m[i + 1] != '.' ||
          (i > 0 && std::isdigit(static_cast<unsigned char>(m[i - 1]))))
        continue;
      size_t j = i + 2;
      int minor = 0, digits = 0;
      while (j < m.size() && std::isdigit(static_cast<unsigned char>(m[j])) && digits < 2) {
        minor = minor * 10 + (m[j] - '0');
        ++j;
        ++digits;
      }
      if (digits != 2 || m.compare(j, 3, " ES") == 0) continue;
      best = std::max(best, (m[i] - '0') * 100 + minor);
    }
  }
  return refused ? (best > 0 ? best : 450) : 0;
}

// The shader with its #version number replaced (same line count, so every location stands).
SourceFile with_version(const SourceFile& f, int from, int to) {
  SourceFile out = f;
  const auto v = frontend::find_version(f);
  if (v.number != from || v.where.line <= 0) return out;
  size_t start = 0;
  for (int line = 1; line < v.where.line && start != std::string::npos; ++line)
    start = out.text.find('\n', start) + 1;
  const auto end = out.text.find('\n', start);
  const std::string line = out.text.substr(start, end == std::string::npos ? end : end - start);
  const auto at = line.find(std::to_string(from));
  if (at == std::string::npos) return out;
  out.text.replace(start + at, std::to_string(from).size(), std::to_string(to));
  return out;
}

}  // namespace

// A #version the spec accepts but the grader's driver does not reach (4.60 on llvmpipe's 4.50):
// the grader's limit, never the student's fault. When glslang accepts the pair at the driver's
// highest version, the source uses nothing newer: `program` is built there and a note says so.
// Otherwise the check cannot run: verdict error, and false. True when there was nothing to do.
bool build_at_driver_version(harness::Harness& harness, const SourceFile& vertex,
                             const SourceFile& fragment, const std::vector<std::string>& outputs,
                             harness::DriverProgram& program, CheckResult& out) {
  const int limit = driver_version_limit(out.driver);
  const int version = out.lint.compiled.reflection.version;
  if (limit <= 0 || version <= limit) return true;
  const SourceFile v2 = with_version(vertex, version, limit);
  const SourceFile f2 = with_version(fragment, version, limit);
  DiagnosticSink at_limit;
  if (!frontend::compile(v2, f2, at_limit).ok()) {
    out.verdict = Verdict::Error;
    out.error = "the grader's GL driver (" + out.renderer.renderer + ") supports GLSL up to " +
                std::to_string(limit) + " and these shaders use #version " +
                std::to_string(version) + " features it lacks: the check cannot run here";
    return false;
  }
  DiagnosticSink retry;
  program = harness.build(v2, f2, retry, outputs);
  out.driver = std::move(retry);
  out.notes.push_back("the grader's GL driver supports GLSL up to " + std::to_string(limit) +
                      "; the shaders use nothing newer, so they were compiled as #version " +
                      std::to_string(limit));
  return true;
}

}  // namespace fiatlux::check
