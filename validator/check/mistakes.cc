#include "check/mistakes.h"

namespace fiatlux::check {
namespace {

using model::Deviation;
using model::Variant;

MistakeEntry formula(const char* id, Deviation d, const char* explanation, const char* hint,
                     std::vector<std::string> equivalent = {}) {
  return MistakeEntry{id, Hypothesis{Variant::of(d), InputDeviation::None}, explanation, hint,
                      model::deviation_is_accepted(d), std::move(equivalent), false};
}

MistakeEntry input(const char* id, InputDeviation d, const char* explanation, const char* hint) {
  return MistakeEntry{id, Hypothesis{Variant{}, d}, explanation, hint, false, {}, false};
}

}  // namespace

const std::vector<MistakeEntry>& mistake_catalogue() {
  static const std::vector<MistakeEntry> entries = {
      formula("diffuse_unclamped", Deviation::kDiffuseUnclamped,
              "your diffuse term goes negative where the light is behind the surface: n.l is "
              "used without max(0, n.l)",
              "write max(0.0, dot(n, l)) in the diffuse term"),
      formula("specular_unclamped", Deviation::kSpecularUnclamped,
              "your specular term is NaN where r.v < 0: pow() of a negative base is undefined",
              "write pow(max(0.0, dot(r, v)), shininess)"),
      formula("reflect_wrong_sign", Deviation::kReflectWrongSign,
              "your output matches reflect(l, n) where the model uses reflect(-l, n)",
              "reflect() takes the incident direction, pointing toward the surface: "
              "r = reflect(-l, n)",
              {"view_vector_reversed"}),
      formula("view_vector_reversed", Deviation::kViewVectorReversed,
              "your output matches v = p - e where the model uses v = normalize(e - p)",
              "the view vector points from the surface to the eye: v = normalize(eye - fragPos)",
              {"reflect_wrong_sign"}),
      formula("blinn_phong", Deviation::kBlinnPhong,
              "your specular matches Blinn-Phong, max(0, n.h)^shininess with h = normalize(l + v), "
              "where the model asks for Phong's max(0, r.v)^shininess",
              "compute r = reflect(-l, n) and use dot(r, v), not the half vector"),
      formula("light_dir_sign", Deviation::kLightDirSign,
              "your directional light comes from the opposite side: l = +dir where the model uses "
              "l = -normalize(dir)",
              "dirLight.dir is the direction the light travels: l = normalize(-dirLight.dir)"),
      formula("attenuation_missing", Deviation::kAttenuationMissing,
              "your point and spot lights do not fall off with distance: 1/(c d^2) is missing",
              "divide diffuse + specular by (attenuation * d * d), d = length(lightPos - fragPos)"),
      formula("attenuation_linear", Deviation::kAttenuationLinear,
              "your light falls off as 1/(c d), the model's as 1/(c d^2)",
              "divide by attenuation * d * d, not attenuation * d"),
      formula("attenuation_on_ambient", Deviation::kAttenuationOnAmbient,
              "your ambient term is attenuated too; the model adds k_a L_a unattenuated",
              "add material.ambient * light.ambient outside the division by (c d^2)"),
      formula("cutoff_cosine", Deviation::kCutoffCosine,
              "your cone test compares the cosine dot(s, -l) with the cutoff angle itself",
              "compare angles, acos(dot(s, -l)) <= cutoff, or cosines, dot(s, -l) >= cos(cutoff)"),
      formula("cutoff_degrees", Deviation::kCutoffDegrees,
              "your cone treats the cutoff as degrees (it is already in radians)",
              "use spotLight.cutoff as given; do not call radians() on it"),
      formula("spot_exponent_missing", Deviation::kSpotExponentMissing,
              "your spot light has no (s.(-l))^exponent falloff inside the cone",
              "multiply diffuse + specular by pow(dot(s, -l), spotLight.exponent)"),
      formula("spot_dir_sign", Deviation::kSpotDirSign,
              "your spot uses s.l where the model uses s.(-l): the cone points back at the light",
              "-l points from the light to the surface: use dot(normalize(spotLight.dir), -l)"),
      formula("dir_not_normalized", Deviation::kDirNotNormalized,
              "your directional light's brightness follows the length of dirLight.dir: it is "
              "used without normalize()",
              "the host may set any length: l = normalize(-dirLight.dir)"),
      formula("spot_dir_not_normalized", Deviation::kSpotDirNotNormalized,
              "your spot cone and falloff follow the length of spotLight.dir: the axis is used "
              "without normalize()",
              "the host may set any length: use dot(normalize(spotLight.dir), -l)"),
      formula("light_on_ignored", Deviation::kLightOnIgnored,
              "a light whose 'on' is false still lights the surface",
              "wrap each light's contribution in if (light.on) { ... }"),
      formula("ambient_missing", Deviation::kAmbientMissing,
              "your output has no ambient term k_a L_a",
              "add material.ambient * light.ambient for every light that is on"),
      formula("specular_gated_by_ndotl", Deviation::kSpecularGatedByNdotl,
              "specular only where n.l > 0 (the textbook form)", "", {}),
      // The mistakes of the other conventions (docs/CONVENTIONS.md); mistake_applies() offers
      // each only under the spec that can have it.
      formula("phong_instead_of_blinn", Deviation::kPhongInsteadOfBlinn,
              "your specular matches Phong's max(0, r.v)^shininess where the model asks for "
              "Blinn-Phong's max(0, n.h)^shininess",
              "use the half vector: h = normalize(l + v); pow(max(dot(n, h), 0.0), shininess)"),
      formula("ambient_not_attenuated", Deviation::kAmbientNotAttenuated,
              "your ambient term does not fall off with distance; the spec attenuates it with "
              "the diffuse and specular terms",
              "multiply the light's ambient term by the attenuation too"),
      formula("attenuation_squared", Deviation::kAttenuationSquared,
              "your light falls off as 1/(c d^2), the model's as 1/(c d)",
              "divide by attenuation * d, not attenuation * d * d"),
      formula("attenuation_terms_swapped", Deviation::kAttenuationTermsSwapped,
              "your attenuation multiplies d by the quadratic coefficient and d^2 by the linear "
              "one",
              "1.0 / (light.constant + light.linear * d + light.quadratic * (d * d))"),
      formula("cutoff_not_converted", Deviation::kCutoffNotConverted,
              "your cone compares an angle in radians with the cutoff in degrees",
              "convert the cutoff first: acos(dot(s, -l)) <= radians(spotLight.cutoff)"),
      formula("cutoff_cosine_as_angle", Deviation::kCutoffCosineAsAngle,
              "your cone compares the angle acos(s.(-l)) with the cutoff, which is already a "
              "cosine",
              "compare cosines: dot(s, -l) >= spotLight.cutoff"),
      formula("spot_edge_hard", Deviation::kSpotEdgeHard,
              "your spot light stops sharply at the inner cutoff: the smooth falloff to the outer "
              "cutoff is missing",
              "intensity = clamp((theta - outerCutOff) / (cutOff - outerCutOff), 0.0, 1.0) with "
              "theta = dot(l, normalize(-light.direction)), then multiply by it"),
      formula("spot_intensity_unclamped", Deviation::kSpotIntensityUnclamped,
              "your smooth cone's intensity is not clamped: it exceeds 1 inside the inner cone "
              "and subtracts light outside the outer one",
              "clamp((theta - outerCutOff) / (cutOff - outerCutOff), 0.0, 1.0)"),
      input("normal_matrix_missing", InputDeviation::NormalMatrixMissing,
            "your normals are transformed by the model matrix, not its inverse transpose: under "
            "non-uniform scale they are no longer perpendicular to the surface",
            "fragNormal = mat3(transpose(inverse(model))) * normal"),
      input("no_normalize_normal", InputDeviation::NoNormalizeNormal,
            "your normal is not renormalised after the transform (or interpolation)",
            "vec3 n = normalize(fragNormal); in the fragment shader"),
      MistakeEntry{"first_element_only",
                   Hypothesis{Variant{}, InputDeviation::None, Scope::AllLights, 1},
                   "only element 0 of your light array lights the surface: the other elements "
                   "(and the count) are ignored",
                   "loop over the array: for (int i = 0; i < numLights; ++i) "
                   "result += calcLight(lights[i], ...)",
                   false, {}, false, true},
      MistakeEntry{"gouraud", Hypothesis{Variant{}, InputDeviation::PerVertex},
                   "your lighting is evaluated per vertex and interpolated across each triangle",
                   "compute the lighting in the fragment shader, per pixel", false, {}, true},
  };
  return entries;
}

const std::string& home_term(const std::string& id) {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> homes = {
      {"diffuse", {"diffuse_unclamped", "light_dir_sign", "dir_not_normalized"}},
      {"specular",
       {"specular_unclamped", "reflect_wrong_sign", "view_vector_reversed", "blinn_phong",
        "phong_instead_of_blinn", "specular_gated_by_ndotl"}},
      {"attenuation",
       {"attenuation_missing", "attenuation_linear", "attenuation_on_ambient",
        "attenuation_squared", "attenuation_terms_swapped", "ambient_not_attenuated"}},
      {"spot",
       {"cutoff_cosine", "cutoff_degrees", "spot_exponent_missing", "spot_dir_sign",
        "spot_dir_not_normalized", "cutoff_not_converted", "cutoff_cosine_as_angle",
        "spot_edge_hard", "spot_intensity_unclamped"}},
      {"on_flags", {"light_on_ignored"}},
      {"ambient", {"ambient_missing"}},
      {"normal_transform", {"normal_matrix_missing"}},
      {"interpolation", {"gouraud"}},
      {"elements", {"first_element_only"}},
  };
  static const std::string none;
  for (const auto& [term, ids] : homes)
    for (const auto& i : ids)
      if (i == id) return term;
  return none;
}

bool mistake_applies(const MistakeEntry& e, const model::Conventions& conventions) {
  for (auto d : e.hypothesis.variant.deviations())
    if (!model::deviation_applies(d, conventions)) return false;
  return true;
}

const MistakeEntry* find_mistake(const std::string& id) {
  for (const auto& e : mistake_catalogue())
    if (e.id == id) return &e;
  return nullptr;
}

}  // namespace fiatlux::check
