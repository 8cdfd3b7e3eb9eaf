#include "model/variant.h"

#include <iterator>

namespace fiatlux::model {
namespace {

struct DeviationInfo {
  Deviation deviation;
  const char* id;
  const char* summary;
  bool accepted;
};

// Indexed by Deviation; the static_assert below keeps it in step with the enum.
constexpr DeviationInfo kInfo[] = {
    {Deviation::kDiffuseUnclamped, "diffuse_unclamped",
     "n·l used without max(0, ·): light from behind darkens the surface", false},
    {Deviation::kSpecularUnclamped, "specular_unclamped",
     "max(0, r·v) missing: pow of a negative base is undefined (NaN)", false},
    {Deviation::kReflectWrongSign, "reflect_wrong_sign", "reflect(l, n) instead of reflect(−l, n)",
     false},
    {Deviation::kViewVectorReversed, "view_vector_reversed", "v = p − e instead of e − p", false},
    {Deviation::kBlinnPhong, "blinn_phong", "half vector n·h used where the model asks for r·v",
     false},
    {Deviation::kLightDirSign, "light_dir_sign", "directional l = +dir instead of −dir", false},
    {Deviation::kAttenuationMissing, "attenuation_missing", "no 1/(c·d²)", false},
    {Deviation::kAttenuationLinear, "attenuation_linear", "1/(c·d) instead of 1/(c·d²)", false},
    {Deviation::kAttenuationOnAmbient, "attenuation_on_ambient",
     "the ambient term is attenuated too", false},
    {Deviation::kCutoffCosine, "cutoff_cosine",
     "the cutoff angle compared directly with the cosine ŝ·(−l)", false},
    {Deviation::kCutoffDegrees, "cutoff_degrees",
     "the cutoff treated as degrees (or converted twice)", false},
    {Deviation::kSpotExponentMissing, "spot_exponent_missing", "no (ŝ·(−l))^spot_exp factor",
     false},
    {Deviation::kSpotDirSign, "spot_dir_sign", "ŝ·l instead of ŝ·(−l)", false},
    {Deviation::kLightOnIgnored, "light_on_ignored", "a light's `on` flag has no effect", false},
    {Deviation::kAmbientMissing, "ambient_missing", "a light's ambient term is left out", false},
    {Deviation::kSpecularGatedByNdotl, "specular_gated_by_ndotl",
     "specular only where n·l > 0 (the textbook form)", true},
    {Deviation::kPhongInsteadOfBlinn, "phong_instead_of_blinn",
     "r·v used where the model asks for the half vector n·h", false},
    {Deviation::kAmbientNotAttenuated, "ambient_not_attenuated",
     "the ambient term is not attenuated (the spec attenuates it)", false},
    {Deviation::kAttenuationSquared, "attenuation_squared", "1/(c·d²) instead of 1/(c·d)", false},
    {Deviation::kAttenuationTermsSwapped, "attenuation_terms_swapped",
     "the linear and quadratic coefficients swapped", false},
    {Deviation::kCutoffNotConverted, "cutoff_not_converted",
     "the cutoff in degrees compared with an angle in radians (radians() missing)", false},
    {Deviation::kCutoffCosineAsAngle, "cutoff_cosine_as_angle",
     "the cutoff's cosine compared with the angle instead of with ŝ·(−l)", false},
    {Deviation::kSpotEdgeHard, "spot_edge_hard",
     "a hard edge at the inner cutoff: the outer cutoff's smooth falloff is missing", false},
    {Deviation::kSpotIntensityUnclamped, "spot_intensity_unclamped",
     "the smooth cone's intensity is not clamped to [0, 1]", false},
    {Deviation::kDirNotNormalized, "dir_not_normalized",
     "the directional light's dir used without normalize()", false},
    {Deviation::kSpotDirNotNormalized, "spot_dir_not_normalized",
     "the spot light's axis used without normalize()", false},
    {Deviation::kAmbientUsesKd, "ambient_uses_kd", "ambient = k_d L_a (k_d where k_a was meant)",
     false},
    {Deviation::kSpecularUsesKd, "specular_uses_kd",
     "specular = k_d L_s max(0, r.v)^a (k_d where k_s was meant)", false},
    {Deviation::kSpecularUsesLightDiffuse, "specular_uses_light_diffuse",
     "specular = k_s L_d max(0, r.v)^a (the light's diffuse colour where its specular was meant)",
     false},
    {Deviation::kDiffuseTowardEye, "diffuse_toward_eye",
     "diffuse = k_d L_d max(0, n.v) (the direction to the eye where the light's was meant)", false},
    {Deviation::kSpecularTimesNdotl, "specular_times_ndotl", "specular multiplied by max(0, n.l)",
     false},
    {Deviation::kDiffuseMissing, "diffuse_missing", "no diffuse term", false},
    {Deviation::kSpecularMissing, "specular_missing", "no specular term", false},
    {Deviation::kConeInverted, "cone_inverted",
     "the spot cone inverted: lit outside the cutoff, dark inside", false},
    {Deviation::kConeFullAngle, "cone_full_angle",
     "the cutoff taken as the cone's full angle: acos(s.(-l)) <= cutoff / 2", false},
};
static_assert(std::size(kInfo) == kDeviationCount, "one DeviationInfo per Deviation");

constexpr bool info_in_order() {
  for (std::size_t i = 0; i < kDeviationCount; ++i) {
    if (static_cast<std::size_t>(kInfo[i].deviation) != i) return false;
  }
  return true;
}
static_assert(info_in_order(), "kInfo must be in Deviation order");

const DeviationInfo* info(Deviation d) {
  const auto i = static_cast<std::size_t>(d);
  return i < kDeviationCount ? &kInfo[i] : nullptr;
}

}  // namespace

const std::array<Deviation, kDeviationCount>& all_deviations() {
  static const std::array<Deviation, kDeviationCount> all = [] {
    std::array<Deviation, kDeviationCount> a{};
    for (std::size_t i = 0; i < kDeviationCount; ++i) a[i] = kInfo[i].deviation;
    return a;
  }();
  return all;
}

const char* deviation_id(Deviation d) {
  const DeviationInfo* i = info(d);
  return i ? i->id : "";
}

const char* deviation_summary(Deviation d) {
  const DeviationInfo* i = info(d);
  return i ? i->summary : "";
}

std::optional<Deviation> deviation_from_id(std::string_view id) {
  for (const DeviationInfo& i : kInfo) {
    if (id == i.id) return i.deviation;
  }
  return std::nullopt;
}

bool deviation_is_accepted(Deviation d) {
  const DeviationInfo* i = info(d);
  return i && i->accepted;
}

Variant Variant::of(std::initializer_list<Deviation> ds) {
  Variant v;
  for (Deviation d : ds) v.set(d);
  return v;
}

bool Variant::acceptable() const {
  for (Deviation d : deviations()) {
    if (!deviation_is_accepted(d)) return false;
  }
  return true;
}

std::vector<Deviation> Variant::deviations() const {
  std::vector<Deviation> out;
  for (Deviation d : all_deviations()) {
    if (has(d)) out.push_back(d);
  }
  return out;
}

std::string Variant::to_string() const {
  if (exact()) return "exact";
  std::string out;
  for (Deviation d : deviations()) {
    if (!out.empty()) out += '+';
    out += deviation_id(d);
  }
  return out;
}

std::optional<Variant> Variant::parse(std::string_view text) {
  if (text == "exact") return Variant();
  if (text.empty()) return std::nullopt;
  Variant v;
  while (true) {
    const std::size_t plus = text.find('+');
    const std::optional<Deviation> d = deviation_from_id(text.substr(0, plus));
    if (!d) return std::nullopt;
    v.set(*d);
    if (plus == std::string_view::npos) return v;
    text.remove_prefix(plus + 1);
  }
}

}  // namespace fiatlux::model
