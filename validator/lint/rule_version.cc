// version-missing, version-not-accepted: the #version line against the spec's list.
#include <algorithm>

#include "common/glsl_version.h"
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

  // The line to suggest: the spec's first version, in the first profile it accepts for it.
  static std::string suggested(const spec::Spec& spec) {
    const int first = spec.glsl_versions.front();
    GlslProfile p = profile_of(first, "");
    const auto accepts = [&](GlslProfile q) {
      return std::find(spec.glsl_profiles.begin(), spec.glsl_profiles.end(),
                       glsl_profile_name(q)) != spec.glsl_profiles.end();
    };
    if (!accepts(p) && first >= 140 && !is_es_version(first))
      p = accepts(GlslProfile::Core) ? GlslProfile::Core : GlslProfile::Compatibility;
    return version_line(first, p);
  }

  void check(const LintInput& in, const SourceFile& file, DiagnosticSink& sink) const {
    const auto v = frontend::find_version(file);
    const auto& spec = in.spec;
    if (v.number == 0) {
      sink.report(rules::kVersionMissing, Location{file.path, 1, 1},
                  "no #version line: the shader is read as GLSL 1.10, which the spec does not "
                  "accept",
                  "start the file with '" + suggested(spec) + "'");
      return;
    }
    if (std::find(spec.glsl_versions.begin(), spec.glsl_versions.end(), v.number) ==
        spec.glsl_versions.end()) {
      sink.report(rules::kVersionNotAccepted, v.where,
                  "#version " + std::to_string(v.number) + " is not one the spec accepts (" +
                      accepted_list(spec) + ")",
                  "use '" + suggested(spec) + "'");
      return;
    }
    const GlslProfile profile = profile_of(v.number, v.profile);
    const std::string name = glsl_profile_name(profile);
    if (std::find(spec.glsl_profiles.begin(), spec.glsl_profiles.end(), name) ==
        spec.glsl_profiles.end()) {
      const std::string said =
          v.profile.empty() ? "no profile (" + name + ")" : "profile '" + v.profile + "'";
      std::string hint = "write '" + suggested(spec) + "'";
      for (const auto& accepted : spec.glsl_profiles)
        if (accepted != "es" && v.number >= 140 && !is_es_version(v.number)) {
          hint = "write '#version " + std::to_string(v.number) + " " + accepted + "'";
          break;
        }
      sink.report(rules::kVersionNotAccepted, v.where,
                  "#version " + std::to_string(v.number) + " with " + said +
                      " is not accepted: the spec's host creates a " + profiles_list(spec) +
                      " context",
                  hint);
    }
  }

  static std::string profiles_list(const spec::Spec& spec) {
    std::string s;
    for (const auto& p : spec.glsl_profiles) s += (s.empty() ? "" : " or ") + p;
    return s;
  }
};

}  // namespace

std::unique_ptr<Rule> make_version_rule() { return std::make_unique<VersionRule>(); }

}  // namespace fiatlux::lint
