// Synthetic observations for the check's unit tests: the probes of the default spec, the
// conventions a spec may choose, and what a float32 shader computing a hypothesis would output.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "check/check.h"
#include "check/evaluate.h"
#include "model/reference.h"

namespace fiatlux::check::synthetic {

inline spec::Spec default_spec() {
  auto s = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  EXPECT_TRUE(s.ok());
  return *s;
}

inline std::vector<probes::Probe> all_probes(int grid = 16, const model::Conventions& c = {}) {
  probes::CatalogueOptions o;
  o.lights = probes::Available::kinds(true, true, true);
  o.lights.conventions = c;
  o.grid = grid;
  return probes::catalogue(o);
}

// The conventions a spec may choose (docs/CONVENTIONS.md), one set each besides the slides'.
inline std::vector<std::pair<std::string, model::Conventions>> convention_sets() {
  using model::Conventions;
  std::vector<std::pair<std::string, Conventions>> out;
  Conventions c;
  c.specular = model::SpecularModel::kBlinnPhong;
  out.emplace_back("blinn_phong", c);
  c = {};
  c.set_attenuation(model::AttenuationLaw::kQuadratic);
  c.set_ambient_attenuated(true);
  out.emplace_back("quadratic+ambient_attenuated", c);
  c = {};
  c.set_attenuation(model::AttenuationLaw::kInverseCD);
  out.emplace_back("inverse_c_d", c);
  c = {};
  c.cutoff_units = model::CutoffUnits::kDegrees;
  out.emplace_back("degrees", c);
  c = {};
  c.cutoff_units = model::CutoffUnits::kCosine;
  out.emplace_back("cosine", c);
  c = {};
  c.smooth_cone = true;
  c.cutoff_units = model::CutoffUnits::kCosine;
  c.ambient_in_cone = true;
  c.global_ambient = true;
  out.emplace_back("smooth+global_ambient", c);
  // Laws per light: the point light's quadratic with its ambient attenuated, the spot's none
  // under a smooth cone in cosines.
  c = {};
  c.point = {model::AttenuationLaw::kQuadratic, true};
  c.spot = {model::AttenuationLaw::kNone, false};
  c.smooth_cone = true;
  c.cutoff_units = model::CutoffUnits::kCosine;
  out.emplace_back("point_quadratic+spot_none", c);
  c = {};
  c.set_attenuation(model::AttenuationLaw::kNone);
  out.emplace_back("none", c);
  return out;
}

// What a float32 shader computing `h` would output: the model rounded to float.
inline harness::ProbeResult synthesize(const probes::Probe& p, const Hypothesis& h) {
  harness::ProbeResult r;
  for (const auto& s : p.samples) {
    const auto n = shaded_normal(p, s, h.input);
    const auto c = model::shade(p.scene, {s.p, n}, h.variant).total;
    r.color.emplace_back(static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z),
                         1.0f);
    r.landed.push_back(true);
  }
  return r;
}

// Each probe observed as `h` would draw it.
inline std::vector<Observation> observe(const std::vector<probes::Probe>& probes,
                                        const Hypothesis& h) {
  std::vector<Observation> obs;
  for (const auto& p : probes) {
    Observation o;
    o.probe = &p;
    o.result = synthesize(p, h);
    obs.push_back(std::move(o));
  }
  return obs;
}

}  // namespace fiatlux::check::synthetic
