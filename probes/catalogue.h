// The probe catalogue: one generator per file (probes/*.cc), listed in catalogue.cc. Each probe
// isolates one term by its light and material settings and sweeps that term's inputs across the
// range where mistakes show.
#pragma once

#include <string>
#include <vector>

#include "probes/probe.h"

namespace fiatlux::probes {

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
// the lights' ambient colours summed into the scene's one. Every generator's scene goes through it.
void fit_scene(const Available& lights, model::Scene& scene);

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
  int grid = 32;  // samples per side of each probe's grid
  bool extremes = false;  // add the extreme probes (probes/extremes.cc)
};

std::vector<Probe> catalogue(const CatalogueOptions& options);

// The generators (one file each). They return no probe when a light kind they need is missing.
std::vector<Probe> diffuse_probes(const CatalogueOptions& o);
std::vector<Probe> specular_probes(const CatalogueOptions& o);
std::vector<Probe> attenuation_probes(const CatalogueOptions& o);
std::vector<Probe> spot_probes(const CatalogueOptions& o);
std::vector<Probe> scene_probes(const CatalogueOptions& o);  // ambient, on flags, transform, sum
std::vector<Probe> extreme_probes(const CatalogueOptions& o);  // only with options.extremes
std::vector<Probe> element_probes(const CatalogueOptions& o);  // arrays of lights

// A spot light at the camera, its axis along the view: each pixel's angle to the axis is its
// ray's, so the grid sweeps angles up to about twice the cutoff (spot.cc, extremes.cc).
Probe spot_at_eye_probe(const CatalogueOptions& o, const std::string& id, double cutoff,
                        double exponent);

// Shared settings: distinct coloured k_a, k_d, k_s so that term mix-ups show.
model::Material probe_material(double shininess);
Camera probe_camera(int grid, double fov_y = 0.9);

}  // namespace fiatlux::probes
