// Shared by the GL tests: one backend per kind per process, programs built once per backend,
// helpers for pixel-centre points and bit-exact comparison.
//
// Every new program costs ~200 ms of llvmpipe JIT on its first draw, so tests share backends and
// programs. ctest runs each test in its own process; running unit_gl directly shares them all.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gl/backend.h"

namespace fiatlux::gl::testing_util {

struct SharedBackend {
  Expected<std::unique_ptr<RenderBackend>> backend;
  std::map<std::string, ProgramBuild> programs;  // by a name the test chooses
};

inline std::map<BackendKind, std::unique_ptr<SharedBackend>>& backend_cache() {
  static std::map<BackendKind, std::unique_ptr<SharedBackend>> cache;
  return cache;
}

// Releases every context before static destruction (GL libraries may be gone by then).
class ReleaseBackends : public ::testing::Environment {
 public:
  void TearDown() override { backend_cache().clear(); }
};
inline ::testing::Environment* const kReleaseBackends =
    ::testing::AddGlobalTestEnvironment(new ReleaseBackends);

inline SharedBackend& shared_backend(BackendKind kind) {
  auto& cache = backend_cache();
  auto it = cache.find(kind);
  if (it == cache.end()) {
    auto shared = std::make_unique<SharedBackend>(SharedBackend{RenderBackend::create(kind), {}});
    it = cache.emplace(kind, std::move(shared)).first;
  }
  return *it->second;
}

inline std::string kind_param_name(const ::testing::TestParamInfo<BackendKind>& info) {
  switch (info.param) {
    case BackendKind::Egl: return "Egl";
    case BackendKind::EglDevice: return "EglDevice";
    case BackendKind::OSMesa: return "OSMesa";
    case BackendKind::Auto: return "Auto";
    case BackendKind::Stub: return "Stub";
  }
  return "Unknown";
}

// A fixture parameterised by backend kind: skips (never fails) when the driver is missing.
class BackendTest : public ::testing::TestWithParam<BackendKind> {
 protected:
  void SetUp() override {
    shared_ = &shared_backend(GetParam());
    if (!shared_->backend) GTEST_SKIP() << shared_->backend.error().message;
    backend_ = shared_->backend->get();
  }
  // Builds `source` once per backend under `key`; the test fails if it does not link.
  const ProgramBuild& program(const std::string& key, const ProgramSource& source) {
    auto it = shared_->programs.find(key);
    if (it == shared_->programs.end()) {
      it = shared_->programs.emplace(key, backend_->build_program(source)).first;
    }
    const ProgramBuild& b = it->second;
    EXPECT_TRUE(b.ok) << key << "\nvertex: " << b.vertex_log << "\nfragment: " << b.fragment_log
                      << "\nlink: " << b.link_log;
    return b;
  }
  SharedBackend* shared_ = nullptr;
  RenderBackend* backend_ = nullptr;
};

// NDC of the centre of pixel i of n, computed in double as the reference does.
inline float pixel_centre_ndc(int i, int n) {
  return static_cast<float>((static_cast<double>(i) + 0.5) / n * 2.0 - 1.0);
}

inline uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

// Bit-identical, except that any NaN matches any NaN (drivers may change NaN payloads).
inline bool same_float(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || bits(a) == bits(b);
}

inline ::testing::AssertionResult same_floats(const std::vector<float>& a,
                                              const std::vector<float>& b) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << "sizes " << a.size() << " vs " << b.size();
  }
  for (size_t k = 0; k < a.size(); ++k) {
    if (!same_float(a[k], b[k])) {
      return ::testing::AssertionFailure()
             << "element " << k << ": " << a[k] << " (0x" << std::hex << bits(a[k]) << ") vs "
             << b[k] << " (0x" << bits(b[k]) << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

inline UniformValue floats(ValueType type, std::vector<float> f, int count = 1) {
  UniformValue v;
  v.type = type;
  v.f = std::move(f);
  v.count = count;
  return v;
}

inline UniformValue ints(ValueType type, std::vector<int> i, int count = 1) {
  UniformValue v;
  v.type = type;
  v.i = std::move(i);
  v.count = count;
  return v;
}

}  // namespace fiatlux::gl::testing_util
