// Mesh probes: triangle meshes (a sphere, a plane) under the probe camera. What each pixel's
// fragment sees is not chosen in advance but measured: the harness renders the same mesh with the
// toolkit's own capture shader (interpolated world position and normal, barycentrics, triangle
// id), and the check evaluates the reference per pixel on exactly those inputs. That is what shows
// per-vertex (Gouraud) lighting and interpolated normals left unnormalised.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "probes/probe.h"

namespace fiatlux::probes {

// Unrolled triangles (three vertices each, no sharing), object space: the capture shader feeds
// each corner a barycentric coordinate, which needs a vertex per corner.
struct Mesh {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;  // per vertex, unit length
  size_t triangles() const { return positions.size() / 3; }
};

Mesh uv_sphere(int slices, int stacks, double radius);
Mesh plane(int cells, double size);  // in the xy plane, normal +z

struct MeshProbe {
  std::string id;
  Term term = Term::Interpolation;
  std::string description;
  model::Scene scene;
  glm::dmat4 model_matrix{1.0};
  Camera camera;
  Mesh mesh;
};

std::vector<MeshProbe> mesh_probes(const struct CatalogueOptions& o);

}  // namespace fiatlux::probes
