// The vertex stage on its own: each captured vertex output is compared with what a vertex shader
// usually passes on (world, view or object position; the normal through the inverse transpose,
// through the model matrix alone, or untransformed), on the probe with a non-uniform model
// matrix, where those candidates differ.
#include <cmath>

#include "check/check.h"

namespace fiatlux::check {
namespace {

struct Candidate {
  const char* what;
  bool direction;  // compare directions (any positive scale), not values
};

const Candidate kCandidates[] = {
    {"the world-space position (model * position)", false},
    {"the view-space position (view * model * position)", false},
    {"the object-space position (no transform)", false},
    {"the world-space normal (inverse transpose of the model matrix)", true},
    {"the normal through the model matrix alone (not its inverse transpose)", true},
    {"the view-space normal", true},
    {"the object-space normal (no transform)", true},
};

glm::dvec3 candidate(int k, const probes::Probe& p, const probes::Sample& s) {
  const glm::dmat3 m3(p.model_matrix);
  const glm::dmat4 view = p.camera.view();
  const glm::dvec3 n_obj = glm::normalize(glm::transpose(m3) * s.n) * p.normal_scale;
  switch (k) {
    case 0: return s.p;
    case 1: return glm::dvec3(view * glm::dvec4(s.p, 1.0));
    case 2: return glm::dvec3(glm::inverse(p.model_matrix) * glm::dvec4(s.p, 1.0));
    case 3: return s.n;
    case 4: return m3 * n_obj;
    case 5: return glm::dmat3(view) * s.n;
    default: return n_obj;
  }
}

bool matches(int k, const probes::Probe& p, const std::vector<glm::vec4>& values) {
  int compared = 0;
  for (size_t i = 0; i < p.samples.size() && i < values.size(); ++i) {
    const glm::dvec3 want = candidate(k, p, p.samples[i]);
    const glm::dvec3 got(values[i]);
    if (!std::isfinite(got.x + got.y + got.z)) return false;
    if (kCandidates[k].direction) {
      if (glm::length(got) < 1e-20) return false;
      if (glm::dot(glm::normalize(got), glm::normalize(want)) < 1.0 - 1e-5) return false;
    } else if (glm::length(got - want) > 1e-4 * (1.0 + glm::length(want))) {
      return false;
    }
    ++compared;
  }
  return compared > 0;
}

}  // namespace

std::vector<VertexOutput> match_vertex_outputs(const std::vector<Observation>& obs,
                                               const std::vector<std::string>& names) {
  std::vector<VertexOutput> out;
  const Observation* probe = nullptr;
  for (const auto& o : obs)
    if (o.probe && o.probe->term == probes::Term::NormalTransform) {
      probe = &o;
      break;
    }
  if (!probe) return out;
  for (size_t k = 0; k < names.size() && k < probe->result.outputs.size(); ++k) {
    VertexOutput v;
    v.name = names[k];
    for (int c = 0; c < static_cast<int>(std::size(kCandidates)); ++c) {
      if (matches(c, *probe->probe, probe->result.outputs[k])) {
        v.matches = kCandidates[c].what;
        v.normal_matrix_missing = c == 4;
        break;
      }
    }
    out.push_back(v);
  }
  return out;
}

}  // namespace fiatlux::check
