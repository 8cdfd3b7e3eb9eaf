// "highp_terms" on a real GL driver: a GLSL ES fragment shader at mediump fails a term the spec
// requires at highp only where the model at 16 bits misses the term's tolerance (the cause named:
// mediump); where the 16-bit model stays within, the term passes with a warning; a highp shader
// is untouched (check/precision.cc, lint highp-term-mediump).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "check/check.h"

namespace fiatlux::check {
namespace {

const std::string kCorpus = std::string(FIATLUX_SOURCE_DIR) + "/tests/conventions/glsl_es_highp/";
// Under the corpus spec's tolerance the 16-bit model misses every term that has point probes (by
// 7 times the tolerance for the ambient term, the least: its 8e-6 against the floor of 1e-6);
// with an absolute floor of 1e-4 it keeps the ambient term within.
const std::string kSafeTerm = "ambient";
constexpr double kSafeFloor = 1e-4;

SourceFile file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return {path, s.str()};
}

CheckResult check(const std::string& pair, const std::vector<std::string>& highp,
                  double absolute_floor = 0.0) {
  auto spec = spec::load_spec(kCorpus + "spec.json");
  EXPECT_TRUE(spec.ok()) << (spec.ok() ? "" : spec.error().format());
  spec->highp_terms = highp;
  if (absolute_floor > 0.0) spec->tolerance.absolute_floor = absolute_floor;
  CheckOptions o;
  o.quality = Quality::Quick;
  return run_check(*spec, file(kCorpus + pair + "/shader.vert"),
                   file(kCorpus + pair + "/shader.frag"), o);
}

const TermResult* term(const CheckResult& r, const std::string& id) {
  for (const auto& t : r.terms)
    if (t.id == id) return &t;
  return nullptr;
}

bool noted(const TermResult& t, const std::string& words) {
  return std::any_of(t.notes.begin(), t.notes.end(),
                     [&](const std::string& n) { return n.find(words) != std::string::npos; });
}

TEST(HighpTerms, AMediumpShaderFailsATermThe16BitModelMisses) {
  const auto r = check("mediump_specular_100", {"specular"});
  if (r.verdict == Verdict::Error) GTEST_SKIP() << "no GLSL ES context: " << r.error;
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_TRUE(r.lint.diagnostics.has_rule("highp-term-mediump"));
  const TermResult* s = term(r, "specular");
  ASSERT_NE(s, nullptr);
  ASSERT_EQ(s->status, TermStatus::Fail);
  EXPECT_EQ(s->fit.failed, 0) << "the output itself is right at highp";
  ASSERT_TRUE(s->diagnosis.has_value());
  EXPECT_EQ(s->diagnosis->mistakes, (std::vector<std::string>{"mediump_precision"}));
  EXPECT_NE(s->diagnosis->explanation.find("computes it at mediump (" + kCorpus +
                                           "mediump_specular_100/shader.frag:3:1)"),
            std::string::npos)
      << s->diagnosis->explanation;
  EXPECT_TRUE(noted(*s, "the spec requires highp for this term, which fails"));
  // Only the term the spec requires at highp: every other term passes.
  for (const auto& t : r.terms)
    if (t.id != "specular") EXPECT_NE(t.status, TermStatus::Fail) << t.id;
}

TEST(HighpTerms, AMediumpShaderThe16BitModelShowsSafeIsOnlyWarned) {
  const auto r = check("mediump_specular_100", {kSafeTerm}, kSafeFloor);
  if (r.verdict == Verdict::Error) GTEST_SKIP() << "no GLSL ES context: " << r.error;
  EXPECT_TRUE(r.lint.diagnostics.has_rule("highp-term-mediump"));
  const TermResult* t = term(r, kSafeTerm);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->status, TermStatus::Pass);
  EXPECT_TRUE(noted(*t, "stays within the tolerance: the spec requires highp for it"));
  EXPECT_EQ(r.verdict, Verdict::Pass);
}

TEST(HighpTerms, AHighpShaderIsUntouched) {
  const auto r = check("correct_300es", {"specular"});
  if (r.verdict == Verdict::Error) GTEST_SKIP() << "no GLSL ES context: " << r.error;
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_FALSE(r.lint.diagnostics.has_rule("highp-term-mediump"));
  for (const auto& t : r.terms) EXPECT_TRUE(t.notes.empty() || !noted(t, "mediump")) << t.id;
}

}  // namespace
}  // namespace fiatlux::check
