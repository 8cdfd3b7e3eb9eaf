// The probe catalogue: one generator per file (probes/*.cc), listed in catalogue.cc. Each probe
// isolates one term by its light and material settings and sweeps that term's inputs across the
// range where mistakes show.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "probes/probe.h"

namespace fiatlux::probes {

// How a spec's interface gives a triple of colours (ambient, diffuse, specular) of the material
// or of one kind of light: members of one `group` share one uniform, each quantity `factor` times
// it (a "scale", a "times" uniform's value); a `fixed` one is a constant of the shaders.
struct ColourRule {
  int group[3] = {0, 1, 2};
  double factor[3] = {1.0, 1.0, 1.0};
  bool fixed[3] = {false, false, false};
  glm::dvec3 value[3] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
  bool free() const {
    return group[0] == 0 && group[1] == 1 && group[2] == 2 && !fixed[0] && !fixed[1] && !fixed[2];
  }
};
// The scalar constants of one kind of light (the attenuation coefficients, the exponent), and of
// the material (its shininess): a value the shaders hard-code.
struct LightConstants {
  std::optional<double> attenuation, constant, linear, quadratic, exponent;
};

// The light kinds a spec's scene has; a probe needing another kind is not generated.
struct Available {
  bool directional = false, point = false, spot = false;
  // Just the kinds, everything else at its default.
  static Available kinds(bool d, bool p, bool s) {
    Available a;
    a.directional = d;
    a.point = p;
    a.spot = s;
    return a;
  }
  // Lights of each kind in use: more than one for an array of lights (probes/elements.cc).
  int directional_count = 1, point_count = 1, spot_count = 1;
  // What the spec's interface can express, for fit_scene(): the model's conventions, whether each
  // kind has an `on` flag, whether the spot light has an exponent.
  model::Conventions conventions;
  bool directional_on = true, point_on = true, spot_on = true;
  bool spot_exponent = true;
  // Colours bound together or hard-coded, and the constants (fit_scene makes the scene agree).
  ColourRule material_colours;
  ColourRule light_colours[3];  // by model::LightKind: directional, point, spot
  std::optional<double> shininess;
  LightConstants light_constants[3];
  // The kinds share one struct (spec::Selector): a probe lights with one kind at a time.
  bool one_kind = false;
  // The shaders declare the shininess, or the spot exponent, an int: the probes use whole numbers.
  bool whole_shininess = false, whole_exponent = false;
  // The largest shininess, or spot exponent, the host can give (a compatibility context's
  // glMaterialf(GL_SHININESS) and glLightf(GL_SPOT_EXPONENT) take at most 128): the probes' larger
  // values are lowered to it.
  std::optional<double> max_shininess, max_exponent;
  // Probes that switch a light off need `on` flags on every kind they use.
  bool on_flags() const {
    return (!directional || directional_on) && (!point || point_on) && (!spot || spot_on);
  }
};

// Fits a probe's scene to what the spec can express (fit.cc): the spec's conventions; under the
// quadratic law k_c = 0.25, k_l = 0.5·c, k_q = c from the probe's c, so that all three matter and
// the law still falls off like 1/(c·d²) far away; a smooth cone's outer cutoff 40 % beyond the
// probe's cutoff (at most half-way to π/2), the cutoff being the inner one; no exponent where the
// spot has none; a light the spec cannot switch off made black instead; under a global ambient,
// the lights' ambient colours summed into the scene's one; the constants the shaders hard-code;
// colours the interface binds together (ColourRule) made to agree, keeping each term's products
// k·L where it can (fit_colours.cc). Every generator's scene goes through it.
void fit_scene(const Available& lights, model::Scene& scene);
// The last step of fit_scene: the interface's constants and bound colours (fit_colours.cc).
void fit_interface(const Available& lights, model::Scene& scene);
// Whether the interface binds colours together or hard-codes one (ColourRule not free).
bool interface_binds_colours(const Available& lights);
// A diffuse probe whose specular the interface cannot switch off (k_s and L_s both bound to
// other colours) keeps only the samples where r·v ≤ 0 for every light, which see no specular;
// fit_probe calls it after fit_scene.
void isolate_by_geometry(const Available& lights, Probe& probe);

// Turns a whole probe (camera, scene, samples, model matrix) by the rotation r about the origin:
// every term of the model is unchanged, the view matrix now rotates.
void turn_world(const glm::dmat3& r, Probe& probe);
void turn_world(const glm::dmat3& r, struct MeshProbe& probe);
// fit_scene, and for a spec that lights in view space, the probe turned by a fixed skew rotation,
// so that a shader mixing world- and view-space vectors shows it (with the probes' cameras on the
// z axis the view matrix would be a translation, which leaves directions alone).
// `index`: the probe's place in its catalogue (it picks the lengths of the light directions).
void fit_probe(const Available& lights, Probe& probe, std::size_t index);
void fit_probe(const Available& lights, struct MeshProbe& probe, std::size_t index);

struct CatalogueOptions {
  Available lights;
  int grid = 32;          // samples per side of each probe's grid
  bool extremes = false;  // add the extreme probes (probes/extremes.cc)
};

std::vector<Probe> catalogue(const CatalogueOptions& options);

// The generators (one file each). They return no probe when a light kind they need is missing.
std::vector<Probe> diffuse_probes(const CatalogueOptions& o);
std::vector<Probe> specular_probes(const CatalogueOptions& o);
std::vector<Probe> attenuation_probes(const CatalogueOptions& o);
std::vector<Probe> spot_probes(const CatalogueOptions& o);
std::vector<Probe> scene_probes(const CatalogueOptions& o);    // ambient, on flags, transform, sum
std::vector<Probe> extreme_probes(const CatalogueOptions& o);  // only with options.extremes
std::vector<Probe> element_probes(const CatalogueOptions& o);  // arrays of lights

// A spot light at the camera, its axis along the view: each pixel's angle to the axis is its
// ray's, so the grid sweeps angles up to about twice the cutoff (spot.cc, extremes.cc).
Probe spot_at_eye_probe(const CatalogueOptions& o, const std::string& id, double cutoff,
                        double exponent);

// The diffuse and specular probes' light: the directional light `d`, or, for a spec with none, a
// point light far along −dir standing in for it; false when the spec has neither.
bool light_from(const Available& a, const model::DirLight& d, model::Scene& scene);

// Shared settings: distinct coloured k_a, k_d, k_s so that term mix-ups show.
model::Material probe_material(double shininess);
Camera probe_camera(int grid, double fov_y = 0.9);

}  // namespace fiatlux::probes
