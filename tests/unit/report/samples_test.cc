// The per-sample records behind the pictures (validator/check/samples.cc): plot series from
// synthetic observations, the render probe, and a render compared pixel by pixel. No GL.
#include <gtest/gtest.h>

#include "check/check.h"
#include "check/samples.h"
#include "model/reference.h"
#include "report/score.h"
#include "spec/spec.h"

namespace fiatlux::check {
namespace {

spec::Spec default_spec() {
  auto s = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  EXPECT_TRUE(s.ok());
  return *s;
}

// What a float32 shader computing `variant` outputs: the model rounded to float.
harness::ProbeResult synthesize(const probes::Probe& p, const model::Variant& variant = {}) {
  harness::ProbeResult r;
  for (const auto& s : p.samples) {
    const auto c = model::shade(p.scene, {s.p, s.n}, variant).total;
    r.color.emplace_back(static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z),
                         1.0f);
    r.landed.push_back(true);
  }
  return r;
}

std::vector<probes::Probe> probes_of(int grid) {
  probes::CatalogueOptions o;
  o.lights = probes::Available::kinds(true, true, true);
  o.grid = grid;
  return probes::catalogue(o);
}

TEST(PlotSeries, OnePerProbeWithTheSweepQuantityInRange) {
  const auto spec = default_spec();
  const auto probes = probes_of(8);
  std::vector<Observation> obs;
  for (const auto& p : probes) {
    Observation o;
    o.probe = &p;
    o.result = synthesize(p);
    obs.push_back(std::move(o));
  }
  const auto series = plot_series(spec, obs, eval_settings(spec));
  ASSERT_EQ(series.size(), probes.size());
  for (const auto& s : series) {
    EXPECT_EQ(s.samples.size(), 64u) << s.probe;
    for (const auto& p : s.samples) {
      EXPECT_TRUE(!p.decidable || p.pass) << s.probe;  // the exact model passes
      if (s.x_quantity == "n_dot_l") {
        EXPECT_TRUE(p.x >= -1.0 && p.x <= 1.0);
      } else if (s.x_quantity == "angle_from_r" || s.x_quantity == "spot_angle") {
        EXPECT_TRUE(p.x >= 0.0 && p.x <= 180.0) << s.probe << " " << p.x;
      } else if (s.x_quantity == "distance") {
        EXPECT_TRUE(p.x > 0.05 && p.x < 110.0) << p.x;
      }
    }
  }
  auto quantity = [&](const std::string& term) {
    for (const auto& s : series)
      if (s.term == term) return s.x_quantity;
    return std::string();
  };
  EXPECT_EQ(quantity("diffuse"), "n_dot_l");
  EXPECT_EQ(quantity("specular"), "angle_from_r");
  EXPECT_EQ(quantity("attenuation"), "distance");
  EXPECT_EQ(quantity("spot"), "spot_angle");
  EXPECT_EQ(quantity("sum"), "expected");
  for (const auto& s : series)
    if (s.x_quantity == "spot_angle") {
      EXPECT_GT(s.x_mark, 0.0) << s.probe;  // the cutoff line
    }
}

TEST(PlotSeries, AMistakeFailsTheSamplesItChanges) {
  const auto spec = default_spec();
  const auto probes = probes_of(8);
  const auto& diffuse = probes.front();
  ASSERT_EQ(diffuse.term, probes::Term::Diffuse);
  Observation o;
  o.probe = &diffuse;
  o.result = synthesize(diffuse, model::Variant::of(model::Deviation::kDiffuseUnclamped));
  const auto series = plot_series(spec, {o}, eval_settings(spec));
  ASSERT_EQ(series.size(), 1u);
  for (const auto& p : series[0].samples) {
    if (!p.decidable) continue;
    if (p.x > 0.01) {
      EXPECT_TRUE(p.pass) << p.x;  // right where n·l > 0
    } else if (p.x < -0.01) {
      EXPECT_FALSE(p.pass) << p.x;  // wrong where light comes from behind
    }
  }
}

TEST(RenderProbe, ASphereOnAPlaneUnderTheSpecsLights) {
  const auto p = render_probe(probes::Available::kinds(true, false, true), 24, 18);
  EXPECT_EQ(p.camera.width, 24);
  EXPECT_EQ(p.camera.height, 18);
  EXPECT_EQ(p.scene.dir_lights.size(), 1u);
  EXPECT_TRUE(p.scene.point_lights.empty());
  EXPECT_EQ(p.scene.spot_lights.size(), 1u);
  EXPECT_GT(p.mesh.triangles(), 1000u);
  EXPECT_EQ(p.mesh.positions.size(), p.mesh.normals.size());
}

TEST(RenderImage, ComparesEveryCoveredPixelWithTheModel) {
  const auto spec = default_spec();
  const auto probe = render_probe(probes::Available::kinds(true, true, true), 4, 4);
  harness::MeshResult result;
  // Two pixels on triangle 0's centroid: one right, one wrong; one on a silhouette.
  for (int i = 0; i < 3; ++i) {
    harness::MeshPixel px;
    px.pixel = i;
    px.triangle = 0;
    px.bary = glm::dvec3(1.0 / 3.0);
    px.p = (probe.mesh.positions[0] + probe.mesh.positions[1] + probe.mesh.positions[2]) / 3.0;
    glm::dvec3 n(0.0);
    for (int k = 0; k < 3; ++k) n += probe.mesh.normals[static_cast<size_t>(k)] / 3.0;
    const auto c = model::shade(probe.scene, {px.p, glm::normalize(n)}).total;
    px.got = glm::vec4(glm::vec3(c) + (i == 1 ? 0.2f : 0.0f), 1.0f);
    px.interior = i != 2;
    result.pixels.push_back(px);
  }
  const auto img = render_image(probe, result, eval_settings(spec));
  ASSERT_EQ(img.state.size(), 16u);
  EXPECT_EQ(img.state[0], RenderImage::kDecided);
  EXPECT_EQ(img.failed[0], 0);
  EXPECT_LE(img.ratio[0], 1.0f);
  EXPECT_EQ(img.state[1], RenderImage::kDecided);
  EXPECT_EQ(img.failed[1], 1);
  EXPECT_GT(img.ratio[1], 1.0f);
  EXPECT_EQ(img.state[2], RenderImage::kUndecidable);
  EXPECT_EQ(img.state[3], RenderImage::kBackground);
}

TEST(ScoredTerms, TheSpecsPointsKnowEveryTermTheCheckScores) {
  const auto& ids = spec::scored_term_ids();
  for (const auto& [id, points] : report::default_term_points())
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
  for (const auto& t : score_terms(default_spec(), {}, {}))
    EXPECT_NE(std::find(ids.begin(), ids.end(), t.id), ids.end()) << t.id;
}

}  // namespace
}  // namespace fiatlux::check
