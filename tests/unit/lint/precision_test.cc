// highp-term-mediump: a GLSL ES fragment shader at mediump computing a term the spec requires at
// highp, reported once at the precision declaration; and how the default precision is read.
#include <gtest/gtest.h>

#include "common/rule_ids.h"
#include "lint/lint.h"
#include "lint/precision.h"

namespace fiatlux::lint {
namespace {

const std::string kSource = FIATLUX_SOURCE_DIR;
const std::string kCorpus = kSource + "/tests/conventions/glsl_es_highp/";

spec::Spec highp_spec() {
  auto spec = spec::load_spec(kCorpus + "spec.json");
  EXPECT_TRUE(spec.ok()) << (spec.ok() ? "" : spec.error().format());
  return spec.ok() ? *spec : spec::Spec{};
}

SourceFile file(const std::string& path) {
  auto f = load_text_file(path, "shader");
  EXPECT_TRUE(f.ok()) << path;
  return f.ok() ? *f : SourceFile{path, ""};
}

std::vector<Diagnostic> findings(const LintResult& r) {
  std::vector<Diagnostic> out;
  for (const auto& d : r.diagnostics.items())
    if (d.rule == rules::kHighpTermMediump.id) out.push_back(d);
  return out;
}

TEST(HighpTermMediump, AMediumpShaderIsWarnedAtItsPrecisionLine) {
  const auto dir = kCorpus + "mediump_specular_100/";
  auto r = run_lint(highp_spec(), file(dir + "shader.vert"), file(dir + "shader.frag"));
  const auto got = findings(r);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].severity, Severity::Warning);
  EXPECT_EQ(got[0].where.str(), dir + "shader.frag:3:1");
  EXPECT_EQ(got[0].message,
            "the spec requires highp for specular, and this fragment shader computes at mediump: "
            "GPUs that honour mediump compute with 16-bit floats");
  EXPECT_NE(got[0].hint.find("precision highp float;"), std::string::npos);
  EXPECT_EQ(r.errors(), 0);
}

TEST(HighpTermMediump, AHighpShaderOrASpecWithoutHighpTermsIsNotWarned) {
  const auto highp = kCorpus + "correct_300es/";
  EXPECT_TRUE(
      findings(run_lint(highp_spec(), file(highp + "shader.vert"), file(highp + "shader.frag")))
          .empty());
  spec::Spec none = highp_spec();
  none.highp_terms.clear();
  const auto mediump = kCorpus + "mediump_specular_100/";
  EXPECT_TRUE(findings(run_lint(none, file(mediump + "shader.vert"), file(mediump + "shader.frag")))
                  .empty());
}

TEST(MediumpFloatDefault, ReadsTheDefaultOutsideComments) {
  auto at = [](const std::string& text) { return mediump_float_default({"f.frag", text}); };
  const auto plain = at("#version 100\nprecision mediump float;\nvoid main() {}\n");
  ASSERT_TRUE(plain.has_value());
  EXPECT_EQ(plain->str(), "f.frag:2:1");
  const auto indented = at("#version 300 es\n  precision   lowp float ;\n");
  ASSERT_TRUE(indented.has_value());
  EXPECT_EQ(indented->str(), "f.frag:2:3");
  // WebGL's idiom: highp where the GPU has it.
  EXPECT_FALSE(
      at("#version 100\n#ifdef GL_FRAGMENT_PRECISION_HIGH\nprecision highp float;\n"
         "#else\nprecision mediump float;\n#endif\n"));
  EXPECT_FALSE(at("#version 100\n// precision mediump float;\nprecision highp float;\n"));
  EXPECT_FALSE(at("#version 100\n/* precision mediump float;\n*/ precision highp float;\n"));
  const auto after_comment = at("#version 100\n/* highp\n */ precision mediump float;\n");
  ASSERT_TRUE(after_comment.has_value());
  EXPECT_EQ(after_comment->str(), "f.frag:3:5");
  // Desktop GLSL has no default precision to speak of.
  EXPECT_FALSE(at("#version 330 core\nprecision mediump float;\n"));
  EXPECT_FALSE(at("#version 100\nprecision mediump int;\n"));
}

}  // namespace
}  // namespace fiatlux::lint
