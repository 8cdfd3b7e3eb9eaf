// version-missing, version-not-accepted: the #version line against the spec's list.
#include <algorithm>

#include "lint/rules.h"

namespace fiatlux::lint {
namespace {

class VersionRule : public Rule {
 public:
  const char* name() const override { return "version"; }
  bool needs_link() const override { return false; }

  void run(const LintInput& in, DiagnosticSink& sink) const override {
    check(in, in.vertex, sink);
    check(in, in.fragment, sink);
  }

 private:
  static std::string accepted_list(const spec::Spec& spec) {
    std::string s;
    for (int v : spec.glsl_versions) s += (s.empty() ? "" : ", ") + std::to_string(v);
    return s;
  }

  void check(const LintInput& in, const SourceFile& file, DiagnosticSink& sink) const {
    const auto v = frontend::find_version(file);
    const auto& spec = in.spec;
    const std::string first = std::to_string(spec.glsl_versions.front());
    if (v.number == 0) {
      sink.report(rules::kVersionMissing, Location{file.path, 1, 1},
                  "no #version line: the shader is read as GLSL 1.10, which the spec does not "
                  "accept",
                  "start the file with '#version " + first + " core'");
      return;
    }
    if (std::find(spec.glsl_versions.begin(), spec.glsl_versions.end(), v.number) ==
        spec.glsl_versions.end()) {
      sink.report(rules::kVersionNotAccepted, v.where,
                  "#version " + std::to_string(v.number) + " is not one the spec accepts (" +
                      accepted_list(spec) + ")",
                  "use '#version " + first + " core'");
      return;
    }
    const std::string profile = v.profile.empty() ? "core" : v.profile;
    if (std::find(spec.glsl_profiles.begin(), spec.glsl_profiles.end(), profile) ==
        spec.glsl_profiles.end()) {
      sink.report(rules::kVersionNotAccepted, v.where,
                  "profile '" + v.profile +
                      "' is not accepted: the host creates a core context, "
                      "which rejects it (glslang alone accepts it)",
                  "write '#version " + std::to_string(v.number) + " core'");
    }
  }
};

}  // namespace

std::unique_ptr<Rule> make_version_rule() { return std::make_unique<VersionRule>(); }

}  // namespace fiatlux::lint
