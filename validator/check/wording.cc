#include "check/internal/wording.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>

#include "check/internal/mistakes.h"

namespace fiatlux::check {
namespace {

using model::AttenuationLaw;
using spec::CutoffUnits;
using spec::LightKind;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// A number as GLSL writes a float: "1.0", "0.25", "32.0".
std::string glsl_float(double v) {
  std::string s = num(v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// The words for a quantity the spec does not bind at all: "the spot light's cutoff".
std::string quantity_words(const std::string& owner, const std::string& semantic) {
  std::string what = semantic;
  for (auto& c : what)
    if (c == '_') c = ' ';
  return owner + "'s " + what;
}

const char* owner_words(LightKind k) {
  switch (k) {
    case LightKind::Directional: return "the directional light";
    case LightKind::Point: return "the point light";
    case LightKind::Spot: return "the spot light";
  }
  return "the light";
}

// What the shaders read for member `semantic` of `u`: its uniform (an array's element i), a
// colour's scale and "times" with it, or a constant's value.
std::string member_code(const spec::StructUniform& u, const spec::Field& f) {
  if (f.is_constant()) {
    const auto& c = *f.constant;
    if (c.size() == 1) return glsl_float(c[0]);
    if (c[0] == c[1] && c[1] == c[2]) return "vec3(" + glsl_float(c[0]) + ")";
    return "vec3(" + glsl_float(c[0]) + ", " + glsl_float(c[1]) + ", " + glsl_float(c[2]) + ")";
  }
  std::string name = u.flat() || !u.array_size ? u.uniform_name(f) : u.name + "[i]." + f.name;
  if (!f.times.empty()) name = f.times + " * " + name;
  if (f.scale != 1.0) name = num(f.scale) + " * " + name;
  return name;
}

// The light the sentences mean by "the light" for a semantic: the point light, else the
// directional one, else the spot, whichever has it.
const spec::Light* light_with(const spec::Spec& spec, const std::string& semantic) {
  for (auto k : {LightKind::Point, LightKind::Directional, LightKind::Spot})
    if (const auto* l = spec.light(k); l && l->uniform.member(semantic)) return l;
  return nullptr;
}

std::string quantity_code(const spec::Spec& spec, const std::string& kind,
                          const std::string& semantic) {
  if (kind == "material") {
    if (const auto* f = spec.material.member(semantic)) return member_code(spec.material, *f);
    return quantity_words("the material", semantic);
  }
  if (kind == "transform" || kind == "attribute") {
    const spec::Field* f =
        kind == "transform" ? spec.transform(semantic) : spec.attribute(semantic);
    if (f) return f->name;
    if (semantic == "eye") return "the eye position";
    return "the " + semantic + (kind == "transform" ? " matrix" : " input");
  }
  if (kind == "global")
    return spec.global_ambient ? member_code(spec::StructUniform{}, *spec.global_ambient)
                               : "the scene's ambient light";
  const spec::Light* l = nullptr;
  if (kind == "light") {
    l = light_with(spec, semantic);
    if (!l) return quantity_words("the light", semantic);
  } else {
    const LightKind k = kind == "dir"     ? LightKind::Directional
                        : kind == "point" ? LightKind::Point
                                          : LightKind::Spot;
    l = spec.light(k);
    if (!l || !l->uniform.member(semantic)) return quantity_words(owner_words(k), semantic);
  }
  return member_code(l->uniform, *l->uniform.member(semantic));
}

bool has(const spec::Spec& s, LightKind k) { return s.light(k) != nullptr; }
// Whether the spec has a light of the kind that its law attenuates.
bool attenuates(const spec::Spec& s, LightKind k) {
  return has(s, k) && s.conventions_for(k).attenuation_law != AttenuationLaw::kNone;
}
// The light an attenuation sentence is about: the point light (the attenuation probes'), else the
// spot, whichever has a law with a falloff.
LightKind attenuated_kind(const spec::Spec& s) {
  return attenuates(s, LightKind::Point) || !attenuates(s, LightKind::Spot) ? LightKind::Point
                                                                            : LightKind::Spot;
}
AttenuationLaw law_of(const spec::Spec& s) {
  return s.conventions_for(attenuated_kind(s)).attenuation_law;
}

// The GLSL of the model's attenuation divisor, "(pointLight.attenuation * d * d)".
std::string atten_code(const spec::Spec& s, bool linear_mistake = false) {
  const std::string who = attenuated_kind(s) == LightKind::Point ? "point" : "spot";
  const auto q = [&](const char* sem) { return quantity_code(s, who, sem); };
  switch (law_of(s)) {
    case AttenuationLaw::kNone: return "1.0";
    case AttenuationLaw::kInverseCD2:
      return "(" + q("attenuation") + (linear_mistake ? " * d)" : " * d * d)");
    case AttenuationLaw::kInverseCD: return "(" + q("attenuation") + " * d)";
    case AttenuationLaw::kQuadratic:
      return "(" + q("constant") + " + " + q("linear") + " * d + " + q("quadratic") +
             (linear_mistake ? " * d)" : " * (d * d))");
  }
  return "";
}

// The light vector of the directional light, as the model computes it and as its sign mistake.
std::string l_model(const spec::Spec& s) {
  const std::string dir = quantity_code(s, "dir", "direction");
  return s.conventions.dir_light_dir_toward_scene ? "normalize(-" + dir + ")"
                                                  : "normalize(" + dir + ")";
}

std::string units_words(CutoffUnits u) {
  switch (u) {
    case CutoffUnits::kRadians: return "in radians";
    case CutoffUnits::kDegrees: return "in degrees";
    case CutoffUnits::kCosine: return "as cosines";
  }
  return "";
}

// An angle of the cone as the shaders can compare it with dot(s, -l): its cosine.
std::string cos_code(const spec::Spec& s, const std::string& angle) {
  switch (s.conventions.cutoff_units) {
    case CutoffUnits::kRadians: return "cos(" + angle + ")";
    case CutoffUnits::kDegrees: return "cos(radians(" + angle + "))";
    case CutoffUnits::kCosine: return angle;
  }
  return angle;
}

// The model's cone in GLSL: the hard test, or the smooth cone's clamped ramp.
std::string cone_code(const spec::Spec& s) {
  const std::string cut = quantity_code(s, "spot", "cutoff");
  if (s.conventions.smooth_cone) {
    const std::string outer = cos_code(s, quantity_code(s, "spot", "outer_cutoff"));
    return "intensity = clamp((theta - " + outer + ") / (" + cos_code(s, cut) + " - " + outer +
           "), 0.0, 1.0) with theta = dot(normalize(" + quantity_code(s, "spot", "direction") +
           "), -l)";
  }
  switch (s.conventions.cutoff_units) {
    case CutoffUnits::kRadians: return "acos(dot(s, -l)) <= " + cut;
    case CutoffUnits::kDegrees: return "acos(dot(s, -l)) <= radians(" + cut + ")";
    case CutoffUnits::kCosine: return "dot(s, -l) >= " + cut;
  }
  return "";
}

std::string ambient_code(const spec::Spec& s) {
  const std::string ka = quantity_code(s, "material", "ambient");
  if (s.conventions.global_ambient) return ka + " * " + quantity_code(s, "global", "ambient");
  return ka + " * " + quantity_code(s, "light", "ambient");
}

// Whether the spec's light of the kind attenuates its ambient term (its law has a falloff).
bool ambient_attenuated(const spec::Spec& s, LightKind k) {
  return attenuates(s, k) && s.conventions_for(k).ambient_attenuated;
}

// "add material.ambient * light.ambient for every light that is on", in the spec's handling.
std::string ambient_add(const spec::Spec& s) {
  std::string a = "add " + ambient_code(s);
  if (s.conventions.global_ambient) return a + " once for the scene";
  a += " for every light that is on";
  const bool point = ambient_attenuated(s, LightKind::Point);
  const bool spot = ambient_attenuated(s, LightKind::Spot);
  const bool att = point || spot;
  const bool cone = s.conventions.ambient_cut_by_cone && has(s, LightKind::Spot);
  // Said of one kind when the other attenuated light keeps its ambient whole.
  const bool only = (point && attenuates(s, LightKind::Spot) && !spot) ||
                    (spot && attenuates(s, LightKind::Point) && !point);
  if (att && only) a += std::string(", the ") + (point ? "point" : "spot") + " light's";
  if (att) a += ", attenuated like its diffuse and specular";
  if (cone) a += std::string(att ? " and" : ",") + " cut by the spot cone";
  return a;
}

std::string spec_cos_code(const spec::Spec& s) {
  return s.conventions.blinn_phong ? "dot(n, h)" : "dot(r, v)";
}

std::string count_code(const spec::Spec& s) {
  for (const auto& l : s.lights)
    if (l.uniform.count) return l.uniform.count->name;
  for (const auto& l : s.lights)
    if (l.uniform.array_size) return std::to_string(*l.uniform.array_size);
  return "the number of lights";
}

// How to light every element of an array of lights.
std::string loop_code(const spec::Spec& s) {
  for (const auto& l : s.lights)
    if (l.uniform.array_size)
      return "loop over the array: for (int i = 0; i < " + count_code(s) +
             "; ++i) add the light of " + l.uniform.name + "[i]";
  return "loop over every element of the array of lights";
}

// The normal transform the model asks for, in the spec's transforms.
std::string normal_code(const spec::Spec& s) {
  const std::string normal = quantity_code(s, "attribute", "normal");
  for (const char* m : {"normal_matrix", "view_normal_matrix"})
    if (const spec::Field* f = s.transform(m))
      return "n = " +
             std::string(f->type == spec::GlslType::Mat4 ? "mat3(" + f->name + ")" : f->name) +
             " * " + normal;
  return "n = mat3(transpose(inverse(" + quantity_code(s, "transform", "model") + "))) * " + normal;
}

// The phrases of the templates, by name.
using Phrase = std::function<std::string(const spec::Spec&)>;
const std::map<std::string, Phrase>& phrases() {
  static const std::map<std::string, Phrase> p = {
      {"law", [](const spec::Spec& s) { return law_formula(law_of(s)); }},
      {"law_linear",
       [](const spec::Spec& s) {
         return law_of(s) == AttenuationLaw::kQuadratic ? std::string("1/(k_c + k_l d + k_q d)")
                                                        : std::string("1/(c d)");
       }},
      {"atten_code", [](const spec::Spec& s) { return atten_code(s); }},
      // ", attenuated," where the spot light's law has a falloff (its own, else the spec's).
      {"spot_attenuated",
       [](const spec::Spec& s) {
         return std::string(attenuates(s, LightKind::Spot) ? ", attenuated," : "");
       }},
      {"atten_linear_code", [](const spec::Spec& s) { return atten_code(s, true); }},
      {"l_model", l_model},
      {"l_wrong",
       [](const spec::Spec& s) {
         return std::string(s.conventions.dir_light_dir_toward_scene ? "+dir" : "-dir");
       }},
      {"dir_meaning",
       [](const spec::Spec& s) {
         return quantity_code(s, "dir", "direction") + (s.conventions.dir_light_dir_toward_scene
                                                            ? " is the direction the light travels"
                                                            : " points toward the light");
       }},
      {"s_code",
       [](const spec::Spec& s) {
         return "normalize(" + quantity_code(s, "spot", "direction") + ")";
       }},
      {"cone_code", cone_code},
      {"units", [](const spec::Spec& s) { return units_words(s.conventions.cutoff_units); }},
      {"ambient_code", ambient_code},
      {"ambient_add", ambient_add},
      {"spec_cos", spec_cos_code},
      {"count", count_code},
      {"normal_code", normal_code},
      {"loop_code", loop_code},
  };
  return p;
}

std::string placeholder(const std::string& key, const spec::Spec& spec) {
  if (auto it = phrases().find(key); it != phrases().end()) return it->second(spec);
  const auto dot = key.find('.');
  if (dot == std::string::npos) return "{" + key + "}";
  return quantity_code(spec, key.substr(0, dot), key.substr(dot + 1));
}

// The law as the term descriptions write it, with the spec's constants said as constants.
std::string law_description(const spec::Spec& s) {
  const spec::Light* l = s.light(attenuated_kind(s));
  const auto constant = [&](const char* sem) -> std::optional<double> {
    const spec::Field* f = l ? l->uniform.member(sem) : nullptr;
    if (!f || !f->is_constant()) return std::nullopt;
    return (*f->constant)[0];
  };
  switch (law_of(s)) {
    case AttenuationLaw::kNone: return "no attenuation";
    case AttenuationLaw::kInverseCD2:
    case AttenuationLaw::kInverseCD: {
      std::string law = law_of(s) == AttenuationLaw::kInverseCD2 ? "1/(c·d²)" : "1/(c·d)";
      if (auto c = constant("attenuation")) law += " with c = " + num(*c) + " (a constant)";
      return law;
    }
    case AttenuationLaw::kQuadratic: {
      std::string law = "1/(k_c + k_l·d + k_q·d²)";
      auto kc = constant("constant"), kl = constant("linear"), kq = constant("quadratic");
      if (kc && kl && kq)
        law += " with k_c = " + num(*kc) + ", k_l = " + num(*kl) + ", k_q = " + num(*kq) +
               " (constants)";
      return law;
    }
  }
  return "";
}

std::string ambient_description(const spec::Spec& s) {
  if (s.conventions.global_ambient) return "k_a·L_a once, from the scene's one ambient light";
  std::vector<std::string> parts;
  const bool point = attenuates(s, LightKind::Point), spot = attenuates(s, LightKind::Spot);
  if (point && spot &&
      ambient_attenuated(s, LightKind::Point) != ambient_attenuated(s, LightKind::Spot))
    parts.push_back(std::string("the ") +
                    (ambient_attenuated(s, LightKind::Point) ? "point" : "spot") +
                    " light's attenuated like its diffuse and specular, the " +
                    (ambient_attenuated(s, LightKind::Point) ? "spot" : "point") + " light's not");
  else if (point || spot)
    parts.push_back(ambient_attenuated(s, point ? LightKind::Point : LightKind::Spot)
                        ? "attenuated like the diffuse and specular"
                        : "not attenuated");
  if (has(s, LightKind::Spot))
    parts.push_back(s.conventions.ambient_cut_by_cone ? "cut by the spot cone"
                                                      : "not cut by the spot cone");
  std::string d = "k_a·L_a from every light";
  for (size_t i = 0; i < parts.size(); ++i) d += (i == 0 ? ", " : " and ") + parts[i];
  return d;
}

std::string specular_description(const spec::Spec& s) {
  std::string d = s.conventions.blinn_phong ? "k_s·L_s·max(0, n·h)^α with h = normalize(l + v)"
                                            : "k_s·L_s·max(0, r·v)^α with r = reflect(-l, n)";
  const spec::Field* a = s.material.member("shininess");
  if (a && a->is_constant()) return d + ", for the constant shininess " + num((*a->constant)[0]);
  return d + ", for shininess 1 to 1000";
}

std::string spot_description(const spec::Spec& s) {
  const auto units = s.conventions.cutoff_units;
  std::string d;
  if (s.conventions.smooth_cone) {
    d = units == CutoffUnits::kCosine
            ? "a smooth cone: scaled by clamp((ŝ·(-l) - outer)/(inner - outer), 0, 1)"
            : "a smooth cone: scaled by clamp((ŝ·(-l) - cos outer)/(cos inner - cos outer), 0, 1)";
    d += ", 1 inside the inner cutoff and 0 beyond the outer one, the cutoffs given " +
         units_words(units);
  } else {
    d = units == CutoffUnits::kCosine ? "in the cone when ŝ·(-l) ≥ cutoff, the cutoff given "
                                      : "in the cone when acos(ŝ·(-l)) ≤ cutoff, the cutoff given ";
    d += units == CutoffUnits::kCosine ? "as a cosine" : units_words(units);
  }
  const spec::Light* spot = s.light(LightKind::Spot);
  const spec::Field* e = spot ? spot->uniform.member("exponent") : nullptr;
  if (e && e->is_constant()) d += ", then scaled by (ŝ·(-l))^" + num((*e->constant)[0]);
  else if (e) d += ", then scaled by (ŝ·(-l))^exponent";
  return d;
}

std::string attenuation_description(const spec::Spec& s) {
  if (has(s, LightKind::Point) && !attenuates(s, LightKind::Point))
    return "the point light has no attenuation (its law is \"none\"): nothing falls off";
  return law_description(s) + " on a point light's diffuse and specular" +
         (ambient_attenuated(s, LightKind::Point) && !s.conventions.global_ambient
              ? " and its ambient"
              : "") +
         ", d from 0.1 to 100";
}

}  // namespace

std::string term_description(const std::string& id, const spec::Spec& s) {
  if (id == "ambient") return ambient_description(s);
  if (id == "diffuse")
    return std::string("k_d·L_d·max(0, n·l) under a ") +
           (has(s, LightKind::Directional) || !has(s, LightKind::Point) ? "directional light"
                                                                        : "far point light") +
           ", n·l from -1 to 1";
  if (id == "specular") return specular_description(s);
  if (id == "attenuation") return attenuation_description(s);
  if (id == "spot") return spot_description(s);
  if (id == "on_flags")
    return s.conventions.global_ambient
               ? "a light whose 'on' is false adds nothing (the scene's one ambient stays)"
               : "a light whose 'on' is false adds nothing, ambient included";
  if (id == "normal_transform")
    return "normals mapped by the inverse transpose of the model matrix, then renormalised";
  if (id == "sum") return "every light on at once: the lights' terms add up";
  if (id == "interpolation")
    return "lighting evaluated per pixel on real triangles, the interpolated normal renormalised";
  if (id == "elements") {
    bool counted = false;
    for (const auto& l : s.lights) counted = counted || l.uniform.count.has_value();
    return counted ? "each element of an array of lights alone (the count uniform honoured), "
                     "then all of them at once"
                   : "each element of an array of lights alone, then all of them at once";
  }
  if (id == "position") {
    if (s.transform("model") && s.transform("view") && s.transform("projection"))
      return "gl_Position = projection·view·model·position: each sample lands on its own pixel";
    return "gl_Position from the spec's transforms: each sample lands on its own pixel";
  }
  return "";
}

std::string law_formula(AttenuationLaw law) {
  switch (law) {
    case AttenuationLaw::kInverseCD2: return "1/(c d^2)";
    case AttenuationLaw::kInverseCD: return "1/(c d)";
    case AttenuationLaw::kQuadratic: return "1/(k_c + k_l d + k_q d^2)";
    case AttenuationLaw::kNone: return "1 (no attenuation)";
  }
  return "";
}

int law_exponent(AttenuationLaw law) {
  switch (law) {
    case AttenuationLaw::kInverseCD2: return -2;
    case AttenuationLaw::kInverseCD: return -1;
    case AttenuationLaw::kQuadratic:
    case AttenuationLaw::kNone: return 0;
  }
  return 0;
}

std::string expand(const std::string& text, const spec::Spec& spec) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    const size_t open = text.find('{', i);
    const size_t close = open == std::string::npos ? open : text.find('}', open);
    // A brace of the GLSL itself ("if (light.on) { ... }") is kept: a key has no space.
    if (close == std::string::npos || text.find_first_of(" {", open + 1) < close) {
      const size_t upto = open == std::string::npos ? text.size() : open + 1;
      out += text.substr(i, upto - i);
      i = upto;
      continue;
    }
    out += text.substr(i, open - i) + placeholder(text.substr(open + 1, close - open - 1), spec);
    i = close + 1;
  }
  return out;
}

std::string mistake_explanation(const MistakeEntry& e, const spec::Spec& spec) {
  return expand(e.explanation, spec);
}

std::string mistake_hint(const MistakeEntry& e, const spec::Spec& spec) {
  return expand(e.hint, spec);
}

std::string falloff_sentence(double fitted_k, double model_k, const spec::Spec& spec) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", fitted_k + 0.0);
  // The fit is of the point light when the spec has one (fitted.cc), else of the spot.
  const auto law =
      spec.conventions_for(has(spec, LightKind::Point) ? LightKind::Point : LightKind::Spot)
          .attenuation_law;
  std::string s = "; your light falls off as d^" + std::string(buf);
  if (law == AttenuationLaw::kNone) return s + ", the model's does not fall off";
  if (law_exponent(law) != 0) return s + ", the model says d^" + std::to_string(law_exponent(law));
  std::snprintf(buf, sizeof buf, "%.2f", model_k + 0.0);
  return s + ", the model's " + law_formula(law) + " as d^" + buf + " over the same samples";
}

std::string cone_edge_sentence(double edge, double cutoff, double outer, const spec::Spec& spec) {
  const bool smooth = spec.conventions.smooth_cone;
  const double model_edge = smooth ? outer : cutoff;
  // A cone that ends where the model's does is no clue: said only when it ends elsewhere.
  if (std::abs(edge - model_edge) <= 0.02) return "";
  const auto units = spec.conventions.cutoff_units;
  std::string sent;  // the value the host sends, in the spec's units
  if (units == CutoffUnits::kDegrees)
    sent = " (sent as " + num(model_edge * 180.0 / M_PI) + " degrees)";
  if (units == CutoffUnits::kCosine)
    sent = " (sent as its cosine, " + num(std::cos(model_edge)) + ")";
  std::string why;
  if (!smooth && units == CutoffUnits::kRadians) {
    if (std::abs(edge - std::acos(cutoff)) < 0.05) why = " = acos(" + num(cutoff) + ")?";
    if (std::abs(edge - cutoff * M_PI / 180.0) < 0.02) why = " = the cutoff read as degrees?";
  }
  if (!smooth && units == CutoffUnits::kDegrees &&
      std::abs(edge - std::min(M_PI, cutoff * 180.0 / M_PI)) < 0.05)
    why = " = the degrees read as radians?";
  if (!smooth && units == CutoffUnits::kCosine && std::abs(edge - std::cos(cutoff)) < 0.05)
    why = " = the cosine read as an angle?";
  return "; your cone ends at about " + num(edge) + " rad, the probe's " +
         (smooth ? "outer cutoff" : "cutoff") + " is " + num(model_edge) + " rad" + sent + why;
}

std::vector<std::string> bound_names(const spec::Spec& spec) {
  std::vector<std::string> out;
  auto add_struct = [&](const spec::StructUniform& u) {
    if (!u.flat()) out.push_back(u.name);
    if (u.count) out.push_back(u.count->name);
    for (const auto& m : u.members) {
      if (m.is_constant()) continue;
      if (!m.times.empty()) out.push_back(m.times);
      if (!u.array_size) out.push_back(u.uniform_name(m));
      if (u.array_size) {
        out.push_back(u.name + "[i]." + m.name);
        for (int k = 0; k < *u.array_size; ++k) out.push_back(u.uniform_name(m, k));
      }
    }
  };
  add_struct(spec.material);
  for (const auto& l : spec.lights) add_struct(l.uniform);
  for (const auto& f : spec.transforms) out.push_back(f.name);
  for (const auto& f : spec.attributes) out.push_back(f.name);
  if (spec.global_ambient) out.push_back(spec.global_ambient->name);
  for (const auto& f : spec.set) out.push_back(f.name);
  return out;
}

}  // namespace fiatlux::check
