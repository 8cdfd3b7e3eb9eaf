// The diagnosis on synthetic output (synthetic.h): each catalogued mistake is named from the
// output it predicts, the fitted quantities come out as the output has them, and an output no
// mistake explains is described instead. A new mistake in the catalogue is tested here without
// more: NamesEachMistakeOnSyntheticOutput draws it and expects its name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "check/check.h"
#include "check/internal/diagnose.h"
#include "check/internal/mistakes.h"
#include "synthetic.h"

namespace fiatlux::check {
namespace {

using synthetic::all_probes;
using synthetic::convention_sets;
using synthetic::default_spec;
using synthetic::observe;
using synthetic::synthesize;

void names_each_mistake(const model::Conventions& conventions, bool only_new) {
  const auto spec = default_spec();
  const auto probes = all_probes(16, conventions);
  for (const auto& e : mistake_catalogue()) {
    if (e.accepted || e.needs_mesh || e.needs_arrays || !mistake_applies(e, conventions)) continue;
    if (only_new && mistake_applies(e, {})) continue;
    auto obs = observe(probes, e.hypothesis);
    const auto settings = eval_settings(spec);
    auto terms = score_terms(spec, obs, settings);
    diagnose_terms(spec, obs, settings, terms);
    int failing = 0;
    for (const auto& t : terms) {
      if (t.status != TermStatus::Fail) continue;
      ++failing;
      ASSERT_TRUE(t.diagnosis.has_value()) << e.id << " " << t.id;
      const auto& m = t.diagnosis->mistakes;
      EXPECT_NE(std::find(m.begin(), m.end(), e.id), m.end())
          << e.id << " on term " << t.id << ": " << t.diagnosis->explanation;
    }
    EXPECT_GT(failing, 0) << e.id << " fails no term";
  }
}

TEST(Diagnose, NamesEachMistakeOnSyntheticOutput) { names_each_mistake({}, false); }

TEST(Diagnose, NamesEachConventionsOwnMistakes) {
  for (const auto& [name, c] : convention_sets()) {
    SCOPED_TRACE(name);
    names_each_mistake(c, true);
  }
}

TEST(Diagnose, FitsTheAttenuationExponent) {
  const auto probes = all_probes();
  for (auto [d, want] : {std::pair{model::Deviation::kAttenuationLinear, -1.0},
                         std::pair{model::Deviation::kCount, -2.0}}) {
    Hypothesis h;
    if (d != model::Deviation::kCount) h.variant = model::Variant::of(d);
    auto obs = observe(probes, h);
    std::vector<const Observation*> att;
    for (const auto& o : obs)
      if (o.probe->term == probes::Term::Attenuation) att.push_back(&o);
    auto k = fitted_attenuation_exponent(att);
    ASSERT_TRUE(k.has_value());
    EXPECT_NEAR(*k, want, 0.05);
  }
}

TEST(Diagnose, FitsTheEffectiveShininess) {
  for (const auto& p : all_probes()) {
    if (p.term != probes::Term::Specular) continue;
    Observation o;
    o.probe = &p;
    o.result = synthesize(p, {});
    auto a = fitted_shininess(o);
    ASSERT_TRUE(a.has_value()) << p.id;
    EXPECT_NEAR(*a, p.scene.material.shininess, 0.02 * p.scene.material.shininess) << p.id;
  }
}

TEST(Diagnose, UnexplainedWhenNothingFits) {
  const auto spec = default_spec();
  const auto probes = all_probes();
  auto obs = observe(probes, {});
  for (auto& o : obs)
    if (o.probe->term == probes::Term::Diffuse)
      for (auto& c : o.result.color) c *= 1.5f;  // no catalogue entry scales the output
  const auto settings = eval_settings(spec);
  auto terms = score_terms(spec, obs, settings);
  diagnose_terms(spec, obs, settings, terms);
  for (const auto& t : terms) {
    if (t.id != "diffuse") continue;
    ASSERT_EQ(t.status, TermStatus::Fail);
    ASSERT_TRUE(t.diagnosis.has_value());
    EXPECT_FALSE(t.diagnosis->explained());
    EXPECT_FALSE(t.diagnosis->closest.empty());
    EXPECT_GT(t.diagnosis->residual, 1.0);
  }
}

// Each mistake fails the term its entry names (MistakeEntry::term): that term's probes show it.
TEST(Diagnose, EachMistakeFailsItsOwnTerm) {
  const auto spec = default_spec();
  const auto probes = all_probes();
  const auto settings = eval_settings(spec);
  for (const auto& e : mistake_catalogue()) {
    if (e.term.empty() || e.accepted || e.needs_mesh || e.needs_arrays || !mistake_applies(e, {}))
      continue;
    auto obs = observe(probes, e.hypothesis);
    const auto terms = score_terms(spec, obs, settings);
    const auto home = std::find_if(terms.begin(), terms.end(),
                                   [&](const TermResult& t) { return t.id == e.term; });
    ASSERT_NE(home, terms.end()) << e.id << ": no term " << e.term;
    EXPECT_EQ(home->status, TermStatus::Fail) << e.id << " on its term " << e.term;
  }
}

// A named mistake whose entry fits a quantity has it fitted: attenuation_linear's d^-1.
TEST(Diagnose, ANamedMistakeGetsItsEntrysFittedQuantity) {
  const auto spec = default_spec();
  const auto probes = all_probes();
  const auto* e = find_mistake("attenuation_linear");
  ASSERT_NE(e, nullptr);
  ASSERT_EQ(e->fitted, Fitted::AttenuationExponent);
  auto obs = observe(probes, e->hypothesis);
  const auto settings = eval_settings(spec);
  auto terms = score_terms(spec, obs, settings);
  diagnose_terms(spec, obs, settings, terms);
  bool seen = false;
  for (const auto& t : terms) {
    if (t.id != "attenuation") continue;
    ASSERT_TRUE(t.diagnosis.has_value());
    const auto& m = t.diagnosis->mistakes;
    EXPECT_NE(std::find(m.begin(), m.end(), "attenuation_linear"), m.end());
    ASSERT_TRUE(t.diagnosis->fitted.count("attenuation_exponent"));
    EXPECT_NEAR(t.diagnosis->fitted.at("attenuation_exponent"), -1.0, 0.05);
    seen = true;
  }
  EXPECT_TRUE(seen);
}

}  // namespace
}  // namespace fiatlux::check
