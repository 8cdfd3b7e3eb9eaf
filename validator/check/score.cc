// Term by term: the exact model first, then each accepted variant the spec lists.
#include <algorithm>

#include "check/check.h"
#include "check/internal/conventions.h"
#include "check/internal/wording.h"

namespace fiatlux::check {

const char* term_status_name(TermStatus s) {
  switch (s) {
    case TermStatus::Pass: return "pass";
    case TermStatus::Fail: return "fail";
    case TermStatus::Skipped: return "skipped";
  }
  return "skipped";
}

namespace {

// How the spec gives a struct's colours (probes::ColourRule): members sharing a uniform grouped,
// each quantity its "scale" times its "times" uniform's value (spec::kIntensity) times the uniform.
probes::ColourRule colour_rule(const spec::StructUniform& u) {
  probes::ColourRule r;
  const char* names[3] = {"ambient", "diffuse", "specular"};
  for (int m = 0; m < 3; ++m) {
    const spec::Field* f = u.member(names[m]);
    if (!f) continue;
    if (f->is_constant()) {
      r.fixed[m] = true;
      r.value[m] = glm::dvec3((*f->constant)[0], (*f->constant)[1], (*f->constant)[2]);
      continue;
    }
    r.factor[m] = f->scale * (f->times.empty() ? 1.0 : spec::kIntensity);
    for (int k = 0; k < m; ++k) {
      const spec::Field* g = u.member(names[k]);
      if (g && !g->is_constant() && g->name == f->name) {
        r.group[m] = r.group[k];
        break;
      }
    }
  }
  return r;
}

std::optional<double> constant_of(const spec::StructUniform& u, const char* semantic) {
  const spec::Field* f = u.member(semantic);
  if (!f || !f->is_constant()) return std::nullopt;
  return (*f->constant)[0];
}

// The interface's bound colours and constants, for probes::fit_scene.
void interface_rules(const spec::Spec& spec, probes::Available& a) {
  a.material_colours = colour_rule(spec.material);
  a.shininess = constant_of(spec.material, "shininess");
  for (const auto& l : spec.lights) {
    const int k = static_cast<int>(l.kind);
    a.light_colours[k] = colour_rule(l.uniform);
    auto& c = a.light_constants[k];
    c.attenuation = constant_of(l.uniform, "attenuation");
    c.constant = constant_of(l.uniform, "constant");
    c.linear = constant_of(l.uniform, "linear");
    c.quadratic = constant_of(l.uniform, "quadratic");
    c.exponent = constant_of(l.uniform, "exponent");
  }
}

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Fail: return "fail";
    case Verdict::Error: return "error";
  }
  return "error";
}

probes::Available available_lights(const spec::Spec& spec) {
  probes::Available a;
  interface_rules(spec, a);
  a.directional = spec.light(spec::LightKind::Directional) != nullptr;
  a.point = spec.light(spec::LightKind::Point) != nullptr;
  a.spot = spec.light(spec::LightKind::Spot) != nullptr;
  auto count = [&](spec::LightKind k) {
    const auto* l = spec.light(k);
    return l ? l->uniform.active.value_or(l->uniform.array_size.value_or(1)) : 0;
  };
  a.directional_count = count(spec::LightKind::Directional);
  a.point_count = count(spec::LightKind::Point);
  a.spot_count = count(spec::LightKind::Spot);
  a.conventions = model_conventions(spec);
  auto has_on = [&](spec::LightKind k) {
    const auto* l = spec.light(k);
    return !l || l->uniform.member("on") != nullptr;
  };
  a.directional_on = has_on(spec::LightKind::Directional);
  a.point_on = has_on(spec::LightKind::Point);
  a.spot_on = has_on(spec::LightKind::Spot);
  const auto* spot = spec.light(spec::LightKind::Spot);
  a.spot_exponent = !spot || spot->uniform.member("exponent") != nullptr;
  a.one_kind = spec.one_kind_at_a_time();
  const auto* shininess = spec.material.member("shininess");
  a.whole_shininess =
      shininess && !shininess->is_constant() && shininess->type == spec::GlslType::Int;
  const auto* exponent = spot ? spot->uniform.member("exponent") : nullptr;
  a.whole_exponent = exponent && !exponent->is_constant() && exponent->type == spec::GlslType::Int;
  // A compatibility context takes a shininess and a spot exponent of at most 128 (the GL
  // specification's range for GL_SHININESS and GL_SPOT_EXPONENT).
  if (shininess && !shininess->is_constant() && spec.material.name == "gl_FrontMaterial")
    a.max_shininess = 128.0;
  if (exponent && !exponent->is_constant() && spot->uniform.name.rfind("gl_LightSource", 0) == 0)
    a.max_exponent = 128.0;
  return a;
}

model::Conventions model_conventions(const spec::Conventions& c) {
  model::Conventions m;
  // The law is read once by the loader; an unknown name is its error.
  m.set_attenuation(c.attenuation_law);
  m.set_ambient_attenuated(c.ambient_attenuated);
  m.specular = c.blinn_phong ? model::SpecularModel::kBlinnPhong : model::SpecularModel::kPhong;
  m.cutoff_units = c.cutoff_units;
  m.smooth_cone = c.smooth_cone;
  m.ambient_in_cone = c.ambient_cut_by_cone;
  m.global_ambient = c.global_ambient;
  m.view_space = c.lights_in_view_space;
  return m;
}

model::Conventions model_conventions(const spec::Spec& spec) {
  model::Conventions m = model_conventions(spec.conventions);
  auto law = [&](spec::LightKind k) {
    const spec::Conventions& c = spec.conventions_for(k);
    return model::LightLaw{c.attenuation_law, c.ambient_attenuated};
  };
  const bool point = spec.light(spec::LightKind::Point) != nullptr;
  const bool spot = spec.light(spec::LightKind::Spot) != nullptr;
  m.point = law(point || !spot ? spec::LightKind::Point : spec::LightKind::Spot);
  m.spot = law(spot || !point ? spec::LightKind::Spot : spec::LightKind::Point);
  return m;
}

EvalSettings eval_settings(const spec::Spec& spec) {
  EvalSettings s;
  s.tolerance.safety_factor = spec.tolerance.safety_factor;
  s.tolerance.absolute_floor = spec.tolerance.absolute_floor;
  s.tolerance.acos_floor = spec.tolerance.acos_floor_rad;
  s.clamp_allowed = spec.conventions.final_clamp_allowed;
  return s;
}

namespace {

const std::vector<probes::Term>& all_terms() {
  static const std::vector<probes::Term> t = {
      probes::Term::Ambient,         probes::Term::Diffuse, probes::Term::Specular,
      probes::Term::Attenuation,     probes::Term::Spot,    probes::Term::OnFlags,
      probes::Term::NormalTransform, probes::Term::Sum,     probes::Term::Interpolation,
      probes::Term::Elements};
  return t;
}

std::string skip_reason(probes::Term t, const spec::Spec& spec) {
  const std::string who = spec.scene.empty() ? "the spec" : "scene '" + spec.scene + "'";
  switch (t) {
    case probes::Term::Attenuation:
      if (spec.light(spec::LightKind::Point) &&
          spec.conventions_for(spec::LightKind::Point).attenuation_law ==
              model::AttenuationLaw::kNone)
        return who + "'s point light has no attenuation (\"attenuation\": \"none\")";
      return who + " has no point light";
    case probes::Term::Spot: return who + " has no spot light";
    case probes::Term::Elements: return who + " has no array of lights";
    case probes::Term::OnFlags:
      if (!available_lights(spec).on_flags()) return who + "'s lights have no `on` flags";
      return "no probe of the spec's lights exercises this term";
    case probes::Term::Interpolation:
      return "mesh probes run at standard and thorough quality, with a directional or point light";
    default:
      if (spec.one_kind_at_a_time())
        return "the spec's lights share one struct (a kind selector), so its probes light with "
               "one kind at a time: none of them exercises this term";
      return "no probe of the spec's lights exercises this term";
  }
}

Fit fit_all(const std::vector<const Observation*>& obs, const Hypothesis& h,
            const EvalSettings& settings) {
  Fit total;
  for (const auto* o : obs) {
    merge(total, evaluate(*o, h, settings));
    if (settings.enough(total.failed)) break;
  }
  return total;
}

}  // namespace

std::vector<TermResult> score_terms(const spec::Spec& spec, const std::vector<Observation>& obs,
                                    const EvalSettings& settings) {
  std::vector<TermResult> out;
  std::vector<model::Deviation> accepted;
  for (const auto& id : spec.accepted_variants)
    if (auto d = model::deviation_from_id(id); d && model::deviation_is_accepted(*d))
      accepted.push_back(*d);

  for (auto term : all_terms()) {
    TermResult r;
    r.id = probes::term_id(term);
    r.what = term_description(r.id, spec);
    std::vector<const Observation*> mine;
    for (const auto& o : obs)
      if (o.term() == term) {
        mine.push_back(&o);
        r.probes.push_back(o.id());
        r.misplaced += o.misplaced();
      }
    if (mine.empty()) {
      r.status = TermStatus::Skipped;
      r.skipped_reason = skip_reason(term, spec);
      out.push_back(std::move(r));
      continue;
    }
    r.fit = fit_all(mine, Hypothesis{}, settings);
    r.status = r.fit.fits() ? TermStatus::Pass : TermStatus::Fail;
    if (r.status == TermStatus::Fail) {
      // Only a variant that fits is kept, and one that fits every sample is evaluated in full
      // even when stopping at the first failure.
      EvalSettings quick = settings;
      quick.stop_at_first_failure = true;
      for (auto d : accepted) {
        Fit f = fit_all(mine, Hypothesis{model::Variant::of(d), InputDeviation::None}, quick);
        if (f.fits()) {
          r.status = TermStatus::Pass;
          r.fit = f;
          r.notes.push_back(std::string("matches the accepted variant '") + model::deviation_id(d) +
                            "' (" + model::deviation_summary(d) + ")");
          break;
        }
      }
    }
    if (r.status == TermStatus::Pass && r.fit.clamped > 0)
      r.notes.push_back(
          "matches the accepted variant 'final_clamp' (the colour clamped to [0, 1]): " +
          std::to_string(r.fit.clamped) + " samples above 1 read as 1");
    if (r.status == TermStatus::Fail && r.fit.worst)
      for (const auto* o : mine)
        if (o->id() == r.fit.worst->probe)
          r.worst_setting = sample_setting(o->probe ? o->probe->scene : o->mesh->scene,
                                           r.fit.worst->p, r.fit.worst->n);
    if (r.fit.decidable == 0 && r.status == TermStatus::Fail)
      r.notes.push_back(
          "no sample could be decided: none landed on its pixel, or every one was "
          "at a discontinuity");
    out.push_back(std::move(r));
  }

  // The vertex stage: every sample's point must land on its own pixel.
  TermResult pos;
  pos.id = "position";
  pos.what = term_description(pos.id, spec);
  for (const auto& o : obs) {
    pos.probes.push_back(o.id());
    pos.fit.samples += static_cast<int>(o.samples());
    pos.fit.decidable += static_cast<int>(o.samples());
    pos.misplaced += o.misplaced();
  }
  pos.fit.failed = pos.misplaced;
  pos.status = obs.empty()          ? TermStatus::Skipped
               : pos.misplaced == 0 ? TermStatus::Pass
                                    : TermStatus::Fail;
  if (pos.misplaced > 0)
    pos.notes.push_back(std::to_string(pos.misplaced) +
                        " samples did not land on their pixel: gl_Position is not "
                        "projection * view * model * position");
  out.push_back(std::move(pos));
  return out;
}

}  // namespace fiatlux::check
