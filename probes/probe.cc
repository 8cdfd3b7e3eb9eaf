#include "probes/probe.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace fiatlux::probes {

glm::dmat4 Camera::view() const { return glm::lookAt(eye, target, up); }

glm::dmat4 Camera::projection() const {
  return glm::perspective(fov_y, static_cast<double>(width) / height, near_plane, far_plane);
}

glm::dvec3 Camera::ray(int pixel) const {
  const int x = pixel % width, y = pixel / width;
  const double ndc_x = (x + 0.5) / width * 2.0 - 1.0;
  const double ndc_y = (y + 0.5) / height * 2.0 - 1.0;
  const glm::dmat4 inv = glm::inverse(projection() * view());
  glm::dvec4 a = inv * glm::dvec4(ndc_x, ndc_y, -1.0, 1.0);
  glm::dvec4 b = inv * glm::dvec4(ndc_x, ndc_y, 1.0, 1.0);
  return glm::normalize(glm::dvec3(b) / b.w - glm::dvec3(a) / a.w);
}

const char* term_id(Term t) {
  switch (t) {
    case Term::Ambient: return "ambient";
    case Term::Diffuse: return "diffuse";
    case Term::Specular: return "specular";
    case Term::Attenuation: return "attenuation";
    case Term::Spot: return "spot";
    case Term::OnFlags: return "on_flags";
    case Term::NormalTransform: return "normal_transform";
    case Term::Sum: return "sum";
    case Term::Interpolation: return "interpolation";
    case Term::Elements: return "elements";
  }
  return "?";
}

Sample sample_on_ray(const Camera& camera, int pixel, double t, const glm::dvec3& n) {
  return Sample{pixel, camera.eye + t * camera.ray(pixel), glm::normalize(n)};
}

glm::dvec3 sphere_direction(int i, int n) {
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  const double z = 1.0 - 2.0 * (i + 0.5) / n;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = golden * i;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace fiatlux::probes
