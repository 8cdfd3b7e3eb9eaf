// Notes for a GLSL ES fragment shader written at mediump: per term, whether the model computed
// at 16 bits (model/half.h) stays within the tolerance on the term's own probes. The check itself
// is exact for what it ran (the harness compiles GLSL ES at highp, as desktop browsers compute
// it); these notes say what a GPU that takes mediump at its word, as many phones do, would show.
#include <algorithm>
#include <cmath>
#include <map>

#include "check/internal/check_steps.h"
#include "common/glsl_version.h"
#include "common/strings.h"
#include "lint/precision.h"
#include "model/half.h"

namespace fiatlux::check {
namespace {

struct HalfFit {
  size_t samples = 0, outside = 0, overflow = 0;
  double worst_ratio = 0.0, worst_error = 0.0;
};

HalfFit half_fit(const probes::Probe& probe, const EvalSettings& settings) {
  HalfFit f;
  for (size_t i = 0; i < probe.samples.size(); ++i) {
    const Prediction exact = predict_sample(probe, i, Hypothesis{}, settings);
    const glm::dvec3 e = exact.total, b = exact.bound;
    if (exact.undecidable || !std::isfinite(e.x + e.y + e.z) || !std::isfinite(b.x + b.y + b.z))
      continue;
    ++f.samples;
    const glm::dvec3 got = model::shade_half(probe.scene, {probe.samples[i].p, probe.samples[i].n});
    if (!std::isfinite(got.x + got.y + got.z)) {
      ++f.overflow, ++f.outside;
      continue;
    }
    double ratio = 0.0, error = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double d = std::fabs(got[k] - e[k]);
      error = std::max(error, d);
      ratio = std::max(ratio, b[k] > 0.0 ? d / b[k] : (d > 0.0 ? INFINITY : 0.0));
    }
    if (ratio > 1.0) ++f.outside;
    if (ratio > f.worst_ratio) f.worst_ratio = ratio, f.worst_error = error;
  }
  return f;
}

std::string note_of(const HalfFit& f, bool required) {
  if (f.samples == 0) return "";
  if (f.outside == 0)
    return std::string(
               "at mediump (16-bit floats, as many phones compute GLSL ES mediump) this term stays "
               "within the tolerance") +
           (required ? ": the spec requires highp for it (lint highp-term-mediump), a warning only"
                     : "");
  std::string s =
      "at mediump (16-bit floats, as many phones compute GLSL ES mediump) the model "
      "itself misses this term's tolerance on " +
      std::to_string(f.outside) + " of " + std::to_string(f.samples) + " samples";
  if (f.overflow > 0) s += " (" + std::to_string(f.overflow) + " overflow half's range, 65504)";
  if (f.worst_ratio > 0.0 && std::isfinite(f.worst_ratio))
    s += ", by up to " + short_num(f.worst_error) + " (" + short_num(f.worst_ratio) +
         " times the tolerance)";
  if (required) return s + ": the spec requires highp for this term, which fails";
  return s + ": declare `precision highp float;` for the GPUs that honour mediump";
}

// A term the spec requires at highp that the 16-bit model shows to miss its tolerance: it fails,
// the cause named (mediump), whatever the output at highp showed.
void fail_for_mediump(const HalfFit& f, const Location& at, TermResult& term) {
  term.status = TermStatus::Fail;
  Diagnosis d;
  d.mistakes = {"mediump_precision"};
  d.explanation =
      "the spec requires highp for this term, and the fragment shader computes it at "
      "mediump (" +
      at.str() +
      "): with 16-bit floats the model itself misses the "
      "tolerance on " +
      std::to_string(f.outside) + " of " + std::to_string(f.samples) + " samples";
  d.hint = "declare `precision highp float;` in the fragment shader";
  d.residual = f.worst_ratio;
  term.diagnosis = std::move(d);
}

}  // namespace

void note_half_precision(const spec::Spec& spec, const SourceFile& fragment, const Plan& plan,
                         std::vector<TermResult>& terms) {
  const auto at = lint::mediump_float_default(fragment);
  if (!at) return;
  std::map<std::string, const probes::Probe*> by_id;
  for (const auto& p : plan.catalogue) by_id[p.id] = &p;
  for (auto& term : terms) {
    // The position term checks where a sample lands, not its colour.
    if (term.status == TermStatus::Skipped || term.id == "position") continue;
    HalfFit total;
    for (const auto& id : term.probes) {
      auto it = by_id.find(id);
      if (it == by_id.end()) continue;
      const HalfFit f = half_fit(*it->second, plan.settings);
      total.samples += f.samples, total.outside += f.outside, total.overflow += f.overflow;
      if (f.worst_ratio > total.worst_ratio)
        total.worst_ratio = f.worst_ratio, total.worst_error = f.worst_error;
    }
    const auto& highp = spec.highp_terms;
    const bool required = std::find(highp.begin(), highp.end(), term.id) != highp.end();
    if (auto n = note_of(total, required); !n.empty()) term.notes.push_back(n);
    if (required && total.outside > 0 && term.status == TermStatus::Pass)
      fail_for_mediump(total, *at, term);
  }
}

}  // namespace fiatlux::check
