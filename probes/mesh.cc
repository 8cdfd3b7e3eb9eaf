// The mesh probes: a coarse sphere (few vertices, so per-vertex lighting and unnormalised
// interpolated normals differ visibly from per-pixel lighting) under a sharp highlight, and a
// plane lit by a nearby point light (the highlight and falloff fall between vertices).
#include "probes/mesh.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "probes/catalogue.h"

namespace fiatlux::probes {
namespace {

void add_triangle(Mesh& m, const glm::dvec3 (&p)[3], const glm::dvec3 (&n)[3]) {
  for (int k = 0; k < 3; ++k) {
    m.positions.push_back(p[k]);
    m.normals.push_back(glm::normalize(n[k]));
  }
}

}  // namespace

Mesh uv_sphere(int slices, int stacks, double radius) {
  Mesh m;
  auto at = [&](int i, int j) {
    const double theta = M_PI * j / stacks, phi = 2.0 * M_PI * i / slices;
    return glm::dvec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                      std::sin(theta) * std::sin(phi));
  };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const glm::dvec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      // Counter-clockwise seen from outside; degenerate pole triangles are skipped.
      if (j != 0) add_triangle(m, {a * radius, b * radius, d * radius}, {a, b, d});
      if (j != stacks - 1) add_triangle(m, {b * radius, c * radius, d * radius}, {b, c, d});
    }
  }
  return m;
}

Mesh plane(int cells, double size) {
  Mesh m;
  const glm::dvec3 n(0.0, 0.0, 1.0);
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      auto at = [&](int x, int y) {
        return glm::dvec3(size * (static_cast<double>(x) / cells - 0.5),
                          size * (static_cast<double>(y) / cells - 0.5), 0.0);
      };
      add_triangle(m, {at(i, j), at(i + 1, j), at(i + 1, j + 1)}, {n, n, n});
      add_triangle(m, {at(i, j), at(i + 1, j + 1), at(i, j + 1)}, {n, n, n});
    }
  }
  return m;
}

std::vector<MeshProbe> mesh_probes(const CatalogueOptions& o) {
  std::vector<MeshProbe> out;
  const int grid = std::max(16, o.grid * 2);
  if (o.lights.directional) {
    MeshProbe p;
    p.id = "interpolation.sphere";
    p.description = "a coarse sphere (12x8) under a sharp directional highlight";
    p.camera = probe_camera(grid, 0.6);
    p.scene.eye = p.camera.eye;
    p.scene.material = probe_material(40.0);
    model::DirLight d;
    d.dir = glm::normalize(glm::dvec3(-0.5, -0.6, -0.6));
    d.ambient = {0.1, 0.1, 0.1};
    d.diffuse = {0.8, 0.7, 0.9};
    d.specular = {1.0, 1.0, 1.0};
    p.scene.dir_lights = {d};
    p.model_matrix = glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0.0, 1.0, 0.0));
    p.mesh = uv_sphere(12, 8, 1.2);
    out.push_back(std::move(p));
  }
  if (o.lights.point) {
    MeshProbe p;
    p.id = "interpolation.plane";
    p.description = "a plane of 4x4 cells lit by a point light close to it";
    p.camera = probe_camera(grid, 0.8);
    p.scene.eye = p.camera.eye;
    p.scene.material = probe_material(24.0);
    model::PointLight l;
    l.pos = {0.3, 0.2, 0.6};
    l.ambient = {0.05, 0.05, 0.05};
    l.diffuse = {0.6, 0.6, 0.5};
    l.specular = {0.8, 0.8, 0.8};
    l.attenuation = 1.0;
    p.scene.point_lights = {l};
    p.model_matrix = glm::rotate(glm::dmat4(1.0), -0.4, glm::dvec3(1.0, 0.0, 0.0));
    p.mesh = plane(4, 3.0);
    out.push_back(std::move(p));
  }
  for (std::size_t k = 0; k < out.size(); ++k) fit_probe(o.lights, out[k], k);
  return out;
}

}  // namespace fiatlux::probes
