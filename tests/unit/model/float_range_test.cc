// Float32's range in the tolerance: a term a denormal flush may zero is decided with a bound that
// covers the flush; a partial product that may overflow makes the sample out_of_range; ordinary
// scenes are untouched.
#include <gtest/gtest.h>

#include "model/reference.h"
#include "model/tolerance.h"

namespace fiatlux::model {
namespace {

using glm::dvec3;

// One directional light straight down onto n = +z (n·l = 1), only the diffuse term.
Scene diffuse_scene(const dvec3& kd, const dvec3& ld) {
  Scene s;
  s.material = Material{dvec3(0), kd, dvec3(0), 16.0};
  s.eye = dvec3(0, 0, 5);
  s.dir_lights.push_back(DirLight{.dir = dvec3(0, 0, -1), .diffuse = ld});
  return s;
}

// One point light at distance d above the origin, only the diffuse term.
Scene point_scene(double kd, double ld, double c, double d) {
  Scene s;
  s.material = Material{dvec3(0), dvec3(kd), dvec3(0), 16.0};
  s.eye = dvec3(0, 0, 5);
  PointLight pl;
  pl.pos = dvec3(0, 0, d);
  pl.ambient = dvec3(0);
  pl.diffuse = dvec3(ld);
  pl.specular = dvec3(0);
  pl.attenuation = c;
  s.point_lights.push_back(pl);
  return s;
}

const Surface kOrigin{dvec3(0), dvec3(0, 0, 1)};

TEST(FloatRange, ADenormalMaterialIsDecidedWithABoundCoveringTheFlush) {
  // 1e-39 is denormal in float32: llvmpipe reads the uniform as 0, so a correct shader writes 0
  // where the model says 0.1.
  const Scene s = diffuse_scene(dvec3(1e-39, 5e-39, 0.5), dvec3(1e38, 1e38, 1.0));
  const Shading sh = shade(s, kOrigin);
  ASSERT_NEAR(sh.total.x, 0.1, 1e-9);
  const Tolerance t = tolerance(s, kOrigin, sh);
  EXPECT_FALSE(t.undecidable) << t.reasons();
  EXPECT_GE(t.bound.x, 0.1);
  EXPECT_GE(t.bound.y, 0.5);
  EXPECT_LT(t.bound.z, 1e-5);  // 0.5 · 1.0 has no denormal factor: the usual bound
  EXPECT_TRUE(compare(sh.total, dvec3(0.0, 0.0, sh.total.z), t.bound, false).pass);
  // Still a bound: a value far from both 0 and the model fails.
  EXPECT_FALSE(compare(sh.total, dvec3(1.0, 0.0, sh.total.z), t.bound, false).pass);
}

TEST(FloatRange, ADenormalAttenuationFactorIsCovered) {
  // 1/(c·d²) = 1e-38/... below FLT_MIN at c = 1e36, d = 10; the lit colour is about 2.7.
  const Scene s = point_scene(0.9, 3e38, 1e36, 10.0);
  const Shading sh = shade(s, kOrigin);
  ASSERT_NEAR(sh.total.x, 2.7, 1e-6);
  const Tolerance t = tolerance(s, kOrigin, sh);
  EXPECT_FALSE(t.undecidable) << t.reasons();
  EXPECT_GE(t.bound.x, sh.total.x);  // the shader computing 1/(c·d·d) on its own writes 0
  EXPECT_TRUE(compare(sh.total, dvec3(0.0), t.bound, false).pass);
}

TEST(FloatRange, APartialProductPastFltMaxIsOutOfRange) {
  // material 4 × light 1e38 = 4e38 overflows float32 although the term, 4e33, does not.
  const Scene over = point_scene(4.0, 1e38, 1e5, 1.0);
  const Tolerance t = tolerance(over, kOrigin);
  EXPECT_TRUE(t.out_of_range);
  EXPECT_TRUE(t.undecidable);
  const Scene fine = point_scene(1.0, 1e38, 1e5, 1.0);  // 1e38 fits
  EXPECT_FALSE(tolerance(fine, kOrigin).undecidable) << tolerance(fine, kOrigin).reasons();
}

TEST(FloatRange, OrdinaryScenesKeepTheirTightBound) {
  const Scene s = point_scene(0.8, 0.9, 0.5, 2.0);
  const Shading sh = shade(s, kOrigin);
  const Tolerance t = tolerance(s, kOrigin, sh);
  EXPECT_FALSE(t.undecidable);
  EXPECT_LT(t.bound.x, 1e-4 * sh.total.x + 1e-6);  // no flush term: far below the term itself
}

}  // namespace
}  // namespace fiatlux::model
