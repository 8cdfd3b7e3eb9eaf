// highp-term-mediump: a GLSL ES fragment shader at mediump computing terms the spec's
// "highp_terms" lists. A warning at the precision declaration; the check decides with the model at
// 16 bits whether the term fails (check/precision.cc).
#include <algorithm>
#include <regex>

#include "common/glsl_version.h"
#include "common/strings.h"
#include "lint/precision.h"
#include "lint/rules.h"

namespace fiatlux::lint {

std::optional<Location> mediump_float_default(const SourceFile& fragment) {
  if (find_version(fragment).glsl_profile() != GlslProfile::ES) return std::nullopt;
  static const std::regex precision(R"(\bprecision\s+(mediump|lowp|highp)\s+float\s*;)");
  std::optional<Location> low;
  bool in_block = false;
  int number = 0;
  for (const auto& raw : split_lines(fragment.text)) {
    ++number;
    // The line with its comments blanked (columns kept).
    std::string line = raw;
    for (size_t i = 0; i < line.size(); ++i) {
      if (in_block) {
        if (line.compare(i, 2, "*/") == 0) line[i] = line[i + 1] = ' ', ++i, in_block = false;
        else line[i] = ' ';
      } else if (line.compare(i, 2, "/*") == 0) {
        line[i] = line[i + 1] = ' ', ++i, in_block = true;
      } else if (line.compare(i, 2, "//") == 0) {
        line.resize(i);
      }
    }
    for (std::sregex_iterator it(line.begin(), line.end(), precision), end; it != end; ++it) {
      if ((*it)[1] == "highp") return std::nullopt;
      if (!low) low = Location{fragment.path, number, static_cast<int>(it->position(0)) + 1};
    }
  }
  return low;
}

namespace {

class PrecisionRule : public Rule {
 public:
  const char* name() const override { return "precision"; }
  bool needs_link() const override { return false; }

  void run(const LintInput& in, DiagnosticSink& sink) const override {
    const auto& spec = in.spec;
    if (spec.highp_terms.empty()) return;
    const auto at = mediump_float_default(in.fragment);
    if (!at) return;
    std::string terms;
    for (const auto& t : spec.highp_terms) {
      const auto& scene = spec.scene_terms;
      if (!scene.empty() && std::find(scene.begin(), scene.end(), t) == scene.end()) continue;
      terms += (terms.empty() ? "" : ", ") + t;
    }
    if (terms.empty()) return;
    sink.report(rules::kHighpTermMediump, *at,
                "the spec requires highp for " + terms +
                    ", and this fragment shader computes at mediump: GPUs that honour mediump "
                    "compute with 16-bit floats",
                "declare `precision highp float;` (the check says, per term, whether 16 bits "
                "miss the tolerance)");
  }
};

}  // namespace

std::unique_ptr<Rule> make_precision_rule() { return std::make_unique<PrecisionRule>(); }

}  // namespace fiatlux::lint
