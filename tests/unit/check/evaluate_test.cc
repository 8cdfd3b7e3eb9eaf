// The check's scoring without GL: synthetic observations (synthetic.h), the stub backend, and
// proofs about the catalogue (which entries coincide, and that the probes separate the rest). The
// diagnosis's tests are in diagnose_test.cc.
#include <gtest/gtest.h>

#include <cmath>

#include "check/check.h"
#include "check/internal/diagnose.h"
#include "check/internal/mistakes.h"
#include "gl/stub_backend.h"
#include "model/reference.h"
#include "synthetic.h"

namespace fiatlux::check {
namespace {

using synthetic::all_probes;
using synthetic::convention_sets;
using synthetic::default_spec;
using synthetic::observe;
using synthetic::synthesize;

TEST(Evaluate, TheExactModelRoundedToFloatFits) {
  for (const auto& p : all_probes()) {
    auto fit = evaluate(p, synthesize(p, {}), {}, {});
    EXPECT_TRUE(fit.fits()) << p.id << ": " << fit.failed << " failed, ratio " << fit.max_ratio;
    EXPECT_GT(fit.decidable, fit.samples / 2) << p.id;
  }
}

TEST(Evaluate, OneWrongSampleFailsExactlyOnce) {
  const auto p = all_probes().front();
  auto r = synthesize(p, {});
  r.color[7].y += 1e-3f;
  auto fit = evaluate(p, r, {}, {});
  EXPECT_EQ(fit.failed, 1);
  ASSERT_TRUE(fit.worst.has_value());
  EXPECT_EQ(fit.worst->index, 7);
  EXPECT_EQ(fit.worst->probe, p.id);
  r.color[9].x = NAN;
  fit = evaluate(p, r, {}, {});
  EXPECT_EQ(fit.failed, 2);
  EXPECT_EQ(fit.nan, 1);
}

TEST(Evaluate, SamplesThatDidNotLandAreNotCompared) {
  const auto p = all_probes().front();
  auto r = synthesize(p, {});
  r.color[3] = glm::vec4(99.0f);
  r.landed[3] = false;
  auto fit = evaluate(p, r, {}, {});
  EXPECT_TRUE(fit.fits());
  EXPECT_EQ(fit.samples, static_cast<int>(p.samples.size()) - 1);
}

TEST(Evaluate, FinalClampIsAcceptedOnlyWhenTheSpecAllowsIt) {
  for (const auto& p : all_probes()) {
    if (p.term != probes::Term::Attenuation) continue;  // values far above 1 near the light
    auto r = synthesize(p, {});
    for (auto& c : r.color) c = glm::clamp(c, 0.0f, 1.0f);
    EvalSettings allowed, forbidden;
    forbidden.clamp_allowed = false;
    EXPECT_TRUE(evaluate(p, r, {}, allowed).fits()) << p.id;
    EXPECT_FALSE(evaluate(p, r, {}, forbidden).fits()) << p.id;
  }
}

// reflect(l, n)·v = reflect(−l, n)·(−v) for every input: no probe can tell the two apart. Proved
// on every sample of every probe, not assumed.
TEST(Catalogue, ReflectSignAndViewSignAreTheSameFunction) {
  const auto* a = find_mistake("reflect_wrong_sign");
  const auto* b = find_mistake("view_vector_reversed");
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->equivalent, std::vector<std::string>{"view_vector_reversed"});
  EXPECT_EQ(b->equivalent, std::vector<std::string>{"reflect_wrong_sign"});
  for (const auto& p : all_probes()) {
    for (const auto& s : p.samples) {
      const auto ca = model::shade(p.scene, {s.p, s.n}, a->hypothesis.variant).total;
      const auto cb = model::shade(p.scene, {s.p, s.n}, b->hypothesis.variant).total;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(ca[k], cb[k], 1e-12 * (1 + std::abs(ca[k])));
    }
  }
}

// Every other pair of entries is told apart by some probe: entry B's output does not fit entry A
// (and so the diagnosis can never name A for B's mistake).
void separates_every_pair(const model::Conventions& conventions, bool only_new) {
  const auto probes = all_probes(16, conventions);
  std::vector<const MistakeEntry*> entries;
  for (const auto& e : mistake_catalogue())
    if (!e.accepted && !e.needs_mesh && !e.needs_arrays && mistake_applies(e, conventions))
      entries.push_back(&e);
  // Under another convention, only the pairs involving one of its own mistakes are new.
  auto is_new = [&](const MistakeEntry* e) { return !mistake_applies(*e, model::Conventions{}); };
  for (const auto* a : entries) {
    for (const auto* b : entries) {
      if (a == b || (only_new && !is_new(a) && !is_new(b))) continue;
      if (std::find(a->equivalent.begin(), a->equivalent.end(), b->id) != a->equivalent.end())
        continue;
      bool separated = false;
      for (const auto& p : probes) {
        auto fit = evaluate(p, synthesize(p, b->hypothesis), a->hypothesis, {});
        if (fit.failed > 0) {
          separated = true;
          break;
        }
      }
      EXPECT_TRUE(separated) << "no probe tells " << a->id << " from " << b->id;
    }
  }
}

TEST(Catalogue, TheProbesSeparateEveryPairThatIsNotEquivalent) { separates_every_pair({}, false); }

TEST(Catalogue, EachConventionsProbesSeparateItsOwnMistakes) {
  for (const auto& [name, c] : convention_sets()) {
    SCOPED_TRACE(name);
    separates_every_pair(c, true);
  }
}

TEST(Catalogue, EveryMistakeAppliesUnderSomeConvention) {
  for (const auto& e : mistake_catalogue()) {
    bool somewhere = mistake_applies(e, {});
    for (const auto& [name, c] : convention_sets()) somewhere |= mistake_applies(e, c);
    EXPECT_TRUE(somewhere) << e.id;
  }
  // And the conventions swap what is a mistake: Blinn-Phong is one only under Phong.
  const auto& blinn = convention_sets().front().second;
  EXPECT_TRUE(mistake_applies(*find_mistake("blinn_phong"), {}));
  EXPECT_FALSE(mistake_applies(*find_mistake("blinn_phong"), blinn));
  EXPECT_TRUE(mistake_applies(*find_mistake("phong_instead_of_blinn"), blinn));
  EXPECT_FALSE(mistake_applies(*find_mistake("phong_instead_of_blinn"), {}));
}

TEST(Evaluate, EachConventionsExactModelRoundedToFloatFits) {
  for (const auto& [name, c] : convention_sets()) {
    for (const auto& p : all_probes(16, c)) {
      auto fit = evaluate(p, synthesize(p, {}), {}, {});
      EXPECT_TRUE(fit.fits()) << name << " " << p.id << ": " << fit.failed << " failed, ratio "
                              << fit.max_ratio;
    }
  }
}

TEST(Catalogue, CoversEveryIdOfTheModel) {
  for (const char* id :
       {"diffuse_unclamped", "specular_unclamped", "reflect_wrong_sign", "view_vector_reversed",
        "blinn_phong", "light_dir_sign", "attenuation_missing", "attenuation_linear",
        "attenuation_on_ambient", "cutoff_cosine", "cutoff_degrees", "spot_exponent_missing",
        "spot_dir_sign", "normal_matrix_missing", "no_normalize_normal", "gouraud",
        "light_on_ignored", "ambient_missing"}) {
    const auto* e = find_mistake(id);
    ASSERT_NE(e, nullptr) << id;
    EXPECT_FALSE(e->explanation.empty());
    EXPECT_FALSE(e->hint.empty());
  }
  EXPECT_TRUE(find_mistake("specular_gated_by_ndotl")->accepted);
}

TEST(Score, AcceptedVariantPassesWithANote) {
  const auto spec = default_spec();
  const auto probes = all_probes();
  auto terms = score_terms(
      spec, observe(probes, {model::Variant::of(model::Deviation::kSpecularGatedByNdotl)}),
      eval_settings(spec));
  bool noted = false;
  for (const auto& t : terms) {
    EXPECT_NE(t.status, TermStatus::Fail) << t.id;
    for (const auto& n : t.notes) noted |= n.find("specular_gated_by_ndotl") != std::string::npos;
  }
  EXPECT_TRUE(noted);
}

}  // namespace
}  // namespace fiatlux::check
