#include "check/internal/mistakes.h"

#include <iterator>

namespace fiatlux::check {
namespace {

using model::Deviation;
using model::Variant;

MistakeEntry formula(const char* id, const char* term, Deviation d, const char* explanation,
                     const char* hint, Fitted fitted = Fitted::None,
                     std::vector<std::string> equivalent = {}) {
  return MistakeEntry{id,
                      term,
                      Hypothesis{Variant::of(d), InputDeviation::None},
                      explanation,
                      hint,
                      fitted,
                      model::deviation_is_accepted(d),
                      std::move(equivalent)};
}

MistakeEntry input(const char* id, const char* term, InputDeviation d, const char* explanation,
                   const char* hint) {
  return MistakeEntry{id, term, Hypothesis{Variant{}, d}, explanation, hint};
}

// The slides' model: the diffuse and specular terms and the directional light.
void add_the_terms(std::vector<MistakeEntry>& entries) {
  const MistakeEntry add[] = {
      formula("diffuse_unclamped", "diffuse", Deviation::kDiffuseUnclamped,
              "your diffuse term goes negative where the light is behind the surface: n.l is "
              "used without max(0, n.l)",
              "write max(0.0, dot(n, l)) in the diffuse term"),
      formula("specular_unclamped", "specular", Deviation::kSpecularUnclamped,
              "your specular term is NaN where r.v < 0: pow() of a negative base is undefined",
              "write pow(max(0.0, {spec_cos}), {material.shininess})"),
      formula("reflect_wrong_sign", "specular", Deviation::kReflectWrongSign,
              "your output matches reflect(l, n) where the model uses reflect(-l, n)",
              "reflect() takes the incident direction, pointing toward the surface: "
              "r = reflect(-l, n)",
              Fitted::None, {"view_vector_reversed"}),
      formula("view_vector_reversed", "specular", Deviation::kViewVectorReversed,
              "your output matches v = p - e where the model uses v = normalize(e - p)",
              "the view vector points from the surface p to the eye: v = normalize({transform.eye} "
              "- p)",
              Fitted::None, {"reflect_wrong_sign"}),
      formula("blinn_phong", "specular", Deviation::kBlinnPhong,
              "your specular matches Blinn-Phong, max(0, n.h)^shininess with h = normalize(l + v), "
              "where the model asks for Phong's max(0, r.v)^shininess",
              "compute r = reflect(-l, n) and use dot(r, v), not the half vector",
              Fitted::Shininess),
      formula(
          "light_dir_sign", "diffuse", Deviation::kLightDirSign,
          "your directional light comes from the opposite side: l = {l_wrong} where the model uses "
          "l = {l_model}",
          "{dir_meaning}: l = {l_model}"),
  };
  entries.insert(entries.end(), std::begin(add), std::end(add));
}

// The slides' model: the point and spot lights' falloff and cone, the switches, the ambient term.
void add_the_lights(std::vector<MistakeEntry>& entries) {
  const MistakeEntry add[] = {
      formula(
          "attenuation_missing", "attenuation", Deviation::kAttenuationMissing,
          "your point light does not fall off with distance: the model's {law} is missing",
          "divide diffuse + specular by {atten_code}, d = length({point.position} - p) from the "
          "surface point p",
          Fitted::AttenuationExponent),
      formula("attenuation_linear", "attenuation", Deviation::kAttenuationLinear,
              "your light falls off as {law_linear}, the model's as {law}",
              "divide by {atten_code}, not {atten_linear_code}", Fitted::AttenuationExponent),
      formula("attenuation_on_ambient", "attenuation", Deviation::kAttenuationOnAmbient,
              "your ambient term is attenuated too; the model adds k_a L_a unattenuated",
              "add {ambient_code} outside the division by {atten_code}",
              Fitted::AttenuationExponent),
      formula("cutoff_cosine", "spot", Deviation::kCutoffCosine,
              "your cone test compares the cosine dot(s, -l) with the cutoff angle itself",
              "compare angles, acos(dot(s, -l)) <= {spot.cutoff}, or cosines, dot(s, -l) >= "
              "cos({spot.cutoff})",
              Fitted::ConeEdge),
      formula("cutoff_degrees", "spot", Deviation::kCutoffDegrees,
              "your cone treats the cutoff as degrees (it is already in radians)",
              "use {spot.cutoff} as given; do not call radians() on it", Fitted::ConeEdge),
      formula("spot_exponent_missing", "spot", Deviation::kSpotExponentMissing,
              "your spot light has no (s.(-l))^exponent falloff inside the cone",
              "multiply diffuse + specular by pow(dot(s, -l), {spot.exponent}) with s = {s_code}",
              Fitted::ConeEdge),
      formula("spot_dir_sign", "spot", Deviation::kSpotDirSign,
              "your spot uses s.l where the model uses s.(-l): the cone points back at the light",
              "-l points from the light to the surface: use dot({s_code}, -l)", Fitted::ConeEdge),
      formula("dir_not_normalized", "diffuse", Deviation::kDirNotNormalized,
              "your directional light's brightness follows the length of {dir.direction}: it is "
              "used without normalize()",
              "the host may set any length: l = {l_model}"),
      formula("spot_dir_not_normalized", "spot", Deviation::kSpotDirNotNormalized,
              "your spot cone and falloff follow the length of {spot.direction}: the axis is used "
              "without normalize()",
              "the host may set any length: use dot({s_code}, -l)", Fitted::ConeEdge),
      formula("light_on_ignored", "on_flags", Deviation::kLightOnIgnored,
              "a light whose 'on' is false still lights the surface",
              "wrap each light's contribution in if ({light.on}) { ... }"),
      formula("ambient_missing", "ambient", Deviation::kAmbientMissing,
              "your output has no ambient term k_a L_a", "{ambient_add}"),
      formula("specular_gated_by_ndotl", "specular", Deviation::kSpecularGatedByNdotl,
              "specular only where n.l > 0 (the textbook form)", ""),
  };
  entries.insert(entries.end(), std::begin(add), std::end(add));
}

// The mistakes of the other conventions (docs/CONVENTIONS.md); mistake_applies() offers
// each only under the spec that can have it.
void add_other_conventions(std::vector<MistakeEntry>& entries) {
  const MistakeEntry add[] = {
      formula("phong_instead_of_blinn", "specular", Deviation::kPhongInsteadOfBlinn,
              "your specular matches Phong's max(0, r.v)^shininess where the model asks for "
              "Blinn-Phong's max(0, n.h)^shininess",
              "use the half vector: h = normalize(l + v); pow(max(dot(n, h), 0.0), "
              "{material.shininess})"),
      formula("ambient_not_attenuated", "attenuation", Deviation::kAmbientNotAttenuated,
              "your ambient term does not fall off with distance; the spec attenuates it with "
              "the diffuse and specular terms",
              "multiply the light's ambient term by the attenuation too"),
      formula("attenuation_squared", "attenuation", Deviation::kAttenuationSquared,
              "your light falls off as 1/(c d^2), the model's as {law}",
              "divide by {atten_code}, not ({point.attenuation} * d * d)",
              Fitted::AttenuationExponent),
      formula("attenuation_terms_swapped", "attenuation", Deviation::kAttenuationTermsSwapped,
              "your attenuation multiplies d by the quadratic coefficient and d^2 by the linear "
              "one",
              "1.0 / {atten_code}", Fitted::AttenuationExponent),
      formula("cutoff_not_converted", "spot", Deviation::kCutoffNotConverted,
              "your cone compares an angle in radians with the cutoff in degrees",
              "convert the cutoff first: acos(dot(s, -l)) <= radians({spot.cutoff})",
              Fitted::ConeEdge),
      formula("cutoff_cosine_as_angle", "spot", Deviation::kCutoffCosineAsAngle,
              "your cone compares the angle acos(s.(-l)) with the cutoff, which is already a "
              "cosine",
              "compare cosines: dot(s, -l) >= {spot.cutoff}", Fitted::ConeEdge),
      formula("spot_edge_hard", "spot", Deviation::kSpotEdgeHard,
              "your spot light stops sharply at the inner cutoff: the smooth falloff to the outer "
              "cutoff is missing",
              "{cone_code}, then multiply by it", Fitted::ConeEdge),
      formula("spot_intensity_unclamped", "spot", Deviation::kSpotIntensityUnclamped,
              "your smooth cone's intensity is not clamped: it exceeds 1 inside the inner cone "
              "and subtracts light outside the outer one",
              "{cone_code}", Fitted::ConeEdge),
  };
  entries.insert(entries.end(), std::begin(add), std::end(add));
}

// What reaches the lighting: the normal, the interpolation, the arrays of lights.
void add_the_inputs(std::vector<MistakeEntry>& entries) {
  const MistakeEntry add[] = {
      input("normal_matrix_missing", "normal_transform", InputDeviation::NormalMatrixMissing,
            "your normals are transformed by the model matrix, not its inverse transpose: under "
            "non-uniform scale they are no longer perpendicular to the surface",
            "{normal_code}"),
      input("no_normalize_normal", "", InputDeviation::NoNormalizeNormal,
            "your normal is not renormalised after the transform (or interpolation)",
            "normalize the interpolated normal in the fragment shader: n = normalize(normal)"),
      MistakeEntry{"first_element_only",
                   "elements",
                   Hypothesis{Variant{}, InputDeviation::None, Scope::AllLights, 1},
                   "only element 0 of your light array lights the surface: the other elements "
                   "(and the count) are ignored",
                   "{loop_code}",
                   Fitted::None,
                   false,
                   {},
                   false,
                   true},
      MistakeEntry{"gouraud",
                   "interpolation",
                   Hypothesis{Variant{}, InputDeviation::PerVertex},
                   "your lighting is evaluated per vertex and interpolated across each triangle",
                   "compute the lighting in the fragment shader, per pixel",
                   Fitted::None,
                   false,
                   {},
                   true},
  };
  entries.insert(entries.end(), std::begin(add), std::end(add));
}

}  // namespace

// In the order the diagnosis tries them.
const std::vector<MistakeEntry>& mistake_catalogue() {
  static const std::vector<MistakeEntry> entries = [] {
    std::vector<MistakeEntry> all;
    add_the_terms(all);
    add_the_lights(all);
    add_other_conventions(all);
    add_the_inputs(all);
    return all;
  }();
  return entries;
}

const std::string& home_term(const std::string& id) {
  static const std::string none;
  const MistakeEntry* e = find_mistake(id);
  return e ? e->term : none;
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
