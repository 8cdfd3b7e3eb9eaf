// The mesh probes' capture pass drawn beside the caller (CaptureJob, its own thread and context)
// against the same pass drawn in line: the check's result must not depend on which drew it.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "gl/backend.h"
#include "harness/capture.h"
#include "probes/catalogue.h"
#include "probes/mesh.h"

namespace fiatlux::harness {
namespace {

std::vector<probes::MeshProbe> probes_for_test() {
  probes::CatalogueOptions o;
  o.lights = probes::Available::kinds(true, true, true);
  return probes::mesh_probes(o);
}

// Bit for bit: NaN patterns and signed zeros included.
bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

class Capture : public ::testing::TestWithParam<gl::BackendKind> {};

TEST_P(Capture, BesideEqualsInLineBitForBit) {
  auto backend = gl::RenderBackend::create(GetParam());
  if (!backend) GTEST_SKIP() << backend.error().message;
  const auto probes = probes_for_test();
  ASSERT_FALSE(probes.empty());

  CaptureJob job(GetParam(), probes);  // starts now, beside the in-line draws below
  auto program = build_capture_program(**backend);
  ASSERT_TRUE(program.ok()) << program.error().message;
  std::vector<gl::Readback> in_line;
  for (const auto& p : probes) {
    auto r = draw_capture(**backend, *program, p);
    ASSERT_TRUE(r.ok()) << p.id << ": " << r.error().message;
    in_line.push_back(std::move(*r));
  }

  auto beside = job.take();
  ASSERT_TRUE(beside.ok()) << beside.error().message;
  EXPECT_EQ(beside->renderer.backend, (*backend)->info().backend);
  EXPECT_EQ(beside->renderer.renderer, (*backend)->info().renderer);
  ASSERT_EQ(beside->seen.size(), probes.size());
  for (size_t i = 0; i < probes.size(); ++i) {
    const auto& a = beside->seen[i];
    const auto& b = in_line[i];
    ASSERT_EQ(a.attachments.size(), 2u) << probes[i].id;
    ASSERT_EQ(b.attachments.size(), 2u) << probes[i].id;
    size_t covered = 0;
    for (size_t k = 3; k < b.attachments[0].size(); k += 4) covered += b.attachments[0][k] == 1.0f;
    EXPECT_GT(covered, 0u) << probes[i].id << ": the mesh covers no pixel";
    for (size_t k = 0; k < 2; ++k)
      EXPECT_TRUE(same_bits(a.attachments[k], b.attachments[k]))
          << probes[i].id << " attachment " << k;
  }
  EXPECT_FALSE(job.take().ok()) << "a second take() hands over nothing";
}

INSTANTIATE_TEST_SUITE_P(Backends, Capture,
                         ::testing::Values(gl::BackendKind::Egl, gl::BackendKind::OSMesa),
                         [](const ::testing::TestParamInfo<gl::BackendKind>& p) {
                           return std::string(p.param == gl::BackendKind::Egl ? "Egl" : "OSMesa");
                         });

// The stub draws no triangles: the job reports the stub's error, as an in-line draw would.
TEST(CaptureJob, AnErrorOnTheThreadComesBackFromTake) {
  CaptureJob job(gl::BackendKind::Stub, probes_for_test());
  auto r = job.take();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Unavailable) << r.error().message;
}

// A check that stops early (lint errors) drops its job untaken: the destructor must return.
TEST(CaptureJob, DroppedUntakenReturns) {
  auto backend = gl::RenderBackend::create(gl::BackendKind::Egl);
  if (!backend) GTEST_SKIP() << backend.error().message;
  for (int i = 0; i < 3; ++i) {
    CaptureJob job(gl::BackendKind::Egl, probes_for_test());
  }
  // The caller's own context still works afterwards.
  auto program = build_capture_program(**backend);
  ASSERT_TRUE(program.ok()) << program.error().message;
  auto r = draw_capture(**backend, *program, probes_for_test().front());
  EXPECT_TRUE(r.ok()) << r.error().message;
}

}  // namespace
}  // namespace fiatlux::harness
