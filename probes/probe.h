// The probe catalogue's data: a camera, a scene of uniform settings, and samples, each a
// world-space point and normal placed on the camera ray through one pixel's centre, so that
// sample i lands on pixel i and its fragment sees exactly that point and normal.
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <vector>

#include "model/scene.h"

namespace fiatlux::probes {

// A pinhole camera over a width×height grid of samples; every matrix is computed in double.
struct Camera {
  glm::dvec3 eye{0.0, 0.0, 5.0};
  glm::dvec3 target{0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_y = 0.9;  // radians
  int width = 32, height = 32;
  double near_plane = 0.01, far_plane = 1000.0;

  glm::dmat4 view() const;
  glm::dmat4 projection() const;
  // Unit direction of the ray from the eye through the centre of pixel (x, y); pixel index
  // i = y·width + x, row 0 at the bottom (GL's order).
  glm::dvec3 ray(int pixel) const;
  int pixels() const { return width * height; }
};

struct Sample {
  int pixel = 0;
  glm::dvec3 p{0.0};            // world position, on ray(pixel)
  glm::dvec3 n{0.0, 0.0, 1.0};  // world normal, unit length
};

// Which term a probe isolates (the check scores per term).
enum class Term {
  Ambient,
  Diffuse,
  Specular,
  Attenuation,
  Spot,
  OnFlags,
  NormalTransform,
  Sum,
  Interpolation,
  Elements  // each element of an array of lights, and their sum
};
const char* term_id(Term t);  // "ambient", "diffuse", ...

struct Probe {
  std::string id;  // "diffuse.n_dot_l", unique
  Term term = Term::Diffuse;
  std::string description;  // what it sweeps, for reports
  model::Scene scene;       // every light the probe needs; unused kinds stay empty (= off)
  glm::dmat4 model_matrix{1.0};
  // The object-space normal fed to the shader is transpose(mat3(M))·n scaled by this: not unit
  // length, so a shader that does not renormalise shows it.
  double normal_scale = 1.0;
  Camera camera;
  std::vector<Sample> samples;
};

// Places a sample on pixel `pixel` at distance t from the eye, with normal n (normalised here).
Sample sample_on_ray(const Camera& camera, int pixel, double t, const glm::dvec3& n);

// A normal for pixel i of n: a Fibonacci-sphere direction, so a grid covers every orientation.
glm::dvec3 sphere_direction(int i, int n);

}  // namespace fiatlux::probes
