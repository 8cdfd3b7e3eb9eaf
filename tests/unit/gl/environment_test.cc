// The driver environment as a pure function: each variable only where the user chose nothing.
#include "gl/environment.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace fiatlux::gl {
namespace {

std::map<std::string, std::string>& fake_env() {
  static std::map<std::string, std::string> env;
  return env;
}
const char* lookup(const char* name) {
  auto it = fake_env().find(name);
  return it == fake_env().end() ? nullptr : it->second.c_str();
}

std::map<std::string, std::string> settings(const DriverPolicy& p) {
  std::map<std::string, std::string> out;
  for (const auto& v : driver_environment(p, lookup)) out[v.name] = v.value;
  return out;
}

DriverPolicy check_policy(bool inline_raster) {
  DriverPolicy p;
  p.jit_nopt = true;
  p.inline_raster = inline_raster;
  return p;
}

TEST(DriverEnvironment, AnEmptyEnvironmentGetsEverything) {
  fake_env().clear();
  const auto s = settings(check_policy(true));
  EXPECT_EQ(s.at("MESA_SHADER_CACHE_DISABLE"), "true");
  EXPECT_EQ(s.at("GALLIVM_PERF"), "nopt");
  EXPECT_EQ(s.at("LP_NUM_THREADS"), "0");
  EXPECT_EQ(s.size(), 3u);
}

TEST(DriverEnvironment, TheDefaultPolicyIsTheShaderCacheAlone) {
  fake_env().clear();
  const auto s = settings(DriverPolicy{});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s.count("MESA_SHADER_CACHE_DISABLE"), 1u);
}

TEST(DriverEnvironment, WhatTheUserChoseIsKept) {
  fake_env() = {{"MESA_GLSL_CACHE_DIR", "/tmp/c"}, {"LP_NUM_THREADS", "4"}};
  const auto s = settings(check_policy(true));
  EXPECT_EQ(s.count("MESA_SHADER_CACHE_DISABLE"), 0u) << "an old cache variable is a choice too";
  EXPECT_EQ(s.count("LP_NUM_THREADS"), 0u);
  EXPECT_EQ(s.at("GALLIVM_PERF"), "nopt");
  fake_env() = {{"GALLIVM_PERF", "no_filter_hacks"}};
  EXPECT_EQ(settings(check_policy(true)).count("GALLIVM_PERF"), 0u);
}

TEST(DriverEnvironment, JitOptKeepsTheDriversDefaultAndThoroughKeepsItsThreads) {
  fake_env() = {{"FIATLUX_JIT_OPT", "1"}};
  const auto s = settings(check_policy(false));
  EXPECT_EQ(s.count("GALLIVM_PERF"), 0u);
  EXPECT_EQ(s.count("LP_NUM_THREADS"), 0u);
  fake_env() = {{"FIATLUX_JIT_OPT", "0"}};
  EXPECT_EQ(settings(check_policy(false)).at("GALLIVM_PERF"), "nopt");
}

}  // namespace
}  // namespace fiatlux::gl
