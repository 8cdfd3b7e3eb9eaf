// A lint finding is linked from the failing terms it may explain (check.cc, link_lint_to_terms):
// by the terms its uniform feeds, never from a passing term.
#include <gtest/gtest.h>

#include <algorithm>

#include "check/check.h"

namespace fiatlux::check {
namespace {

spec::Spec default_spec() {
  auto spec = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  EXPECT_TRUE(spec.ok());
  return *spec;
}

TermResult term(const char* id, TermStatus status) {
  TermResult t;
  t.id = id;
  t.status = status;
  return t;
}

bool links(const TermResult& t, int i) {
  return std::find(t.lint_refs.begin(), t.lint_refs.end(), i) != t.lint_refs.end();
}

TEST(LintLinks, AFindingLinksOnlyToTheFailingTermsItsUniformFeeds) {
  CheckResult r;
  auto& sink = r.lint.diagnostics;
  sink.report({Severity::Warning, "uniform-missing", {"f.frag", 1, 1}, "no eye", "", "eye"});
  sink.report({Severity::Error,
               "uniform-misspelled",
               {"f.frag", 30, 5},
               "atten",
               "",
               "pointLight.attenuation"});
  sink.report(
      {Severity::Error, "uniform-unknown", {"f.frag", 8, 1}, "mode reads zero", "", "mode"});
  sink.report({Severity::Warning, "compile-warning", {"f.frag", 9, 1}, "no subject"});
  r.terms = {term("ambient", TermStatus::Fail), term("specular", TermStatus::Fail),
             term("attenuation", TermStatus::Fail), term("diffuse", TermStatus::Pass)};
  link_lint_to_terms(default_spec(), r);
  const auto& ambient = r.terms[0];
  const auto& specular = r.terms[1];
  const auto& attenuation = r.terms[2];
  const auto& diffuse = r.terms[3];
  EXPECT_TRUE(links(specular, 0)) << "a missing eye may explain the specular";
  EXPECT_FALSE(links(ambient, 0)) << "the eye does not feed the ambient term";
  EXPECT_TRUE(links(attenuation, 1));
  EXPECT_FALSE(links(specular, 1));
  for (const auto* t : {&ambient, &specular, &attenuation})
    EXPECT_TRUE(links(*t, 2)) << "an unknown uniform reading zero may explain any term: " << t->id;
  EXPECT_TRUE(diffuse.lint_refs.empty()) << "a passing term needs no explanation";
  for (const auto& t : r.terms) EXPECT_FALSE(links(t, 3)) << "no subject, no link";
  bool noted = false;
  for (const auto& n : specular.notes)
    noted |= n.find("may be explained by warning uniform-missing at f.frag:1:1: no eye") !=
             std::string::npos;
  EXPECT_TRUE(noted);
}

}  // namespace
}  // namespace fiatlux::check
