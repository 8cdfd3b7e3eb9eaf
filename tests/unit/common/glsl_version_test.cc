#include "common/glsl_version.h"

#include <gtest/gtest.h>

namespace fiatlux {
namespace {

TEST(GlslVersion, EachVersionLineMeansItsProfile) {
  EXPECT_EQ(profile_of(330, ""), GlslProfile::Core);
  EXPECT_EQ(profile_of(150, ""), GlslProfile::Core);
  EXPECT_EQ(profile_of(150, "compatibility"), GlslProfile::Compatibility);
  EXPECT_EQ(profile_of(120, ""), GlslProfile::Compatibility);
  EXPECT_EQ(profile_of(0, ""), GlslProfile::Compatibility);  // no #version: GLSL 1.10
  EXPECT_EQ(profile_of(100, ""), GlslProfile::ES);
  EXPECT_EQ(profile_of(300, "es"), GlslProfile::ES);
  EXPECT_EQ(profile_of(300, ""), GlslProfile::ES);  // there is no desktop GLSL 3.00
  EXPECT_TRUE(is_es_version(310));
  EXPECT_FALSE(is_es_version(330));
  EXPECT_TRUE(is_desktop_version(120));
  EXPECT_FALSE(is_desktop_version(300));
}

TEST(GlslVersion, TheLineToWrite) {
  EXPECT_EQ(version_line(100, GlslProfile::ES), "#version 100");
  EXPECT_EQ(version_line(300, GlslProfile::ES), "#version 300 es");
  EXPECT_EQ(version_line(120, GlslProfile::Compatibility), "#version 120");
  EXPECT_EQ(version_line(330, GlslProfile::Core), "#version 330 core");
  EXPECT_EQ(version_line(150, GlslProfile::Compatibility), "#version 150 compatibility");
}

TEST(GlslVersion, FindsTheVersionLineAndItsPlace) {
  const SourceFile f{"a.frag", "// header\n  #version 300 es\nprecision highp float;\n", {}};
  const VersionLine v = find_version(f);
  EXPECT_EQ(v.number, 300);
  EXPECT_EQ(v.profile, "es");
  EXPECT_EQ(v.where.line, 2);
  EXPECT_EQ(v.where.column, 3);
  EXPECT_EQ(v.glsl_profile(), GlslProfile::ES);
  EXPECT_EQ(find_version(SourceFile{"b.frag", "void main() {}\n", {}}).number, 0);
}

TEST(GlslVersion, DefinesGoAfterTheVersionLineAndKeepLineNumbers) {
  SourceFile f{"a.frag", "#version 330 core\nuniform float x[N];\nvoid main() {}\n", {}};
  EXPECT_EQ(text_with_defines(f), f.text);  // none: unchanged
  f.defines = {{"N", "4"}, {"MODE", "2"}};
  EXPECT_EQ(define_lines(f), "#define N 4\n#define MODE 2\n");
  // GLSL 3.30: after "#line 2" the next line is line 2.
  EXPECT_EQ(text_with_defines(f),
            "#version 330 core\n#define N 4\n#define MODE 2\n#line 2\nuniform float x[N];\n"
            "void main() {}\n");
  // GLSL 1.20 and ES 1.00 number the line after "#line n" n + 1.
  SourceFile legacy{"b.vert", "// c\n#version 120\nvoid main() {}\n", {{"N", "1"}}};
  EXPECT_EQ(text_with_defines(legacy),
            "// c\n#version 120\n#define N 1\n#line 2\nvoid main() {}\n");
  // No #version: at the top, the first line still line 1.
  SourceFile none{"c.vert", "void main() {}\n", {{"N", "1"}}};
  EXPECT_EQ(text_with_defines(none), "#define N 1\n#line 0\nvoid main() {}\n");
}

}  // namespace
}  // namespace fiatlux
