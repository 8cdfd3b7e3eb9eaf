// The HTML page, its plots and renders, and the PNG and base64 encoders under them.
#include <gtest/gtest.h>

#include <png.h>

#include <cstring>

#include "fixtures.h"
#include "report/html_report.h"
#include "report/plots.h"
#include "report/internal/png.h"
#include "report/renders.h"

namespace fiatlux::report {
namespace {

TEST(Base64, KnownVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64(std::string("\xff\xfe\x00", 3)), "//4A");
}

TEST(Png, EncodesWhatLibpngReadsBack) {
  Rgb8Image img;
  img.width = 3;
  img.height = 2;
  img.rgb.assign(18, 0);
  img.set(2, 1, 10, 200, 30);
  const std::string bytes = encode_png(img);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(encode_png(img), bytes);  // deterministic
  png_image back;
  std::memset(&back, 0, sizeof back);
  back.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&back, bytes.data(), bytes.size()));
  back.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> px(PNG_IMAGE_SIZE(back));
  ASSERT_TRUE(png_image_finish_read(&back, nullptr, px.data(), 0, nullptr));
  EXPECT_EQ(back.width, 3u);
  EXPECT_EQ(back.height, 2u);
  EXPECT_EQ(px[15], 10);
  EXPECT_EQ(px[16], 200);
  EXPECT_EQ(px[17], 30);
  EXPECT_EQ(png_data_url(img).rfind("data:image/png;base64,iVBORw0KGgo", 0), 0u);
  EXPECT_EQ(encode_png(Rgb8Image{}), "");
}

check::RenderImage two_by_two() {
  check::RenderImage img;
  img.width = img.height = 2;
  img.state = {check::RenderImage::kDecided, check::RenderImage::kDecided,
               check::RenderImage::kUndecidable, check::RenderImage::kBackground};
  img.expected = {glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(0.5f), glm::vec3(0.0f)};
  img.got = {glm::vec3(1.0f), glm::vec3(NAN), glm::vec3(0.5f), glm::vec3(0.0f)};
  img.ratio = {0.001f, 50.0f, 0.0f, 0.0f};
  img.failed = {0, 1, 0, 0};
  return img;
}

TEST(Renders, ViewsFlipGlRowsAndMarkEveryKindOfPixel) {
  const auto img = two_by_two();
  const auto ref = render_view(img, RenderView::Reference);
  // GL pixel 0 (bottom left) is the PNG's row 1.
  EXPECT_EQ(ref.rgb[6], 255);
  EXPECT_EQ(ref.rgb[9], 0);
  const auto mine = render_view(img, RenderView::Student);
  EXPECT_EQ(mine.rgb[9], 255);  // NaN: magenta
  EXPECT_EQ(mine.rgb[10], 0);
  EXPECT_EQ(mine.rgb[11], 255);
  const auto err = render_view(img, RenderView::Error);
  const Rgb8 bg = background_colour(), grey = undecidable_colour(), bad = heat_colour(50.0);
  EXPECT_EQ(err.rgb[3], bg.r);    // pixel 3 (top right): background
  EXPECT_EQ(err.rgb[0], grey.r);  // pixel 2 (top left): not judged
  EXPECT_EQ(err.rgb[9], bad.r);
  const auto s = render_stats(img);
  EXPECT_EQ(s.pixels, 3);
  EXPECT_EQ(s.decided, 2);
  EXPECT_EQ(s.failed, 1);
}

TEST(Renders, TheDifferenceViewIsInDisplayUnitsWithFailedPixelsOutlined) {
  auto img = two_by_two();
  img.got[0] = glm::vec3(0.999f);  // within the eye's reach of the reference, yet "failed"
  img.failed = {1, 1, 0, 0};
  img.ratio[0] = 40.0f;
  const auto diff = render_view(img, RenderView::Difference);
  const Rgb8 edge = outline_colour();
  EXPECT_EQ(diff.rgb[6], edge.r);  // pixel 0 (bottom left): failed, at the region's edge
  EXPECT_EQ(diff.rgb[7], edge.g);
  EXPECT_LT(displayed_delta(img.expected[0], img.got[0]), 0.002);
  EXPECT_DOUBLE_EQ(displayed_delta(glm::vec3(0.2f), glm::vec3(NAN)), 1.0);
  // Identical colours are the ramp's dark end; the heatmap calls the same pixel red.
  const Rgb8 zero = difference_colour(0.0), full = difference_colour(1.0);
  EXPECT_LT(zero.r + zero.g, 100);
  EXPECT_GT(full.r + full.g, 400);
  EXPECT_GT(heat_colour(40.0).r, 200);
  const Rgb8 small = difference_colour(0.01), big = difference_colour(0.25);
  EXPECT_LT(small.g, big.g);  // ordered
}

TEST(Renders, TheHeatScaleBreaksAtTheBound) {
  const Rgb8 low = heat_colour(0.01), at = heat_colour(1.0), over = heat_colour(1.01),
             worst = heat_colour(1e6), nan = heat_colour(NAN);
  EXPECT_LT(low.r, at.r);
  EXPECT_GT(over.r, 240);  // yellow just past the bound
  EXPECT_GT(over.g, 200);
  EXPECT_LT(worst.g, 40);  // red far past it
  EXPECT_EQ(nan.r, worst.r);
  EXPECT_EQ(css_hex({31, 59, 115}), "#1f3b73");
}

check::PlotSeries series(const std::string& quantity, int failing) {
  check::PlotSeries s;
  s.probe = "diffuse.n_dot_l";
  s.term = "diffuse";
  s.x_quantity = quantity;
  for (int i = 0; i < 1000; ++i) {
    check::PlotSample p;
    p.x = quantity == "distance" ? 0.1 * std::pow(1000.0, i / 999.0) : -1.0 + i / 500.0;
    const double v = quantity == "distance" ? 0.01 + 1.0 / (p.x * p.x) : std::max(0.0, p.x);
    p.expected = glm::dvec3(v);
    p.ambient = glm::dvec3(quantity == "distance" ? 0.01 : 0.0);
    p.got = p.expected;
    if (i < failing) {
      p.got += 0.3;
      p.pass = false;
    }
    s.samples.push_back(p);
  }
  return s;
}

TEST(Plots, FailingSamplesAreRedAndPassingOnesThinned) {
  const std::string svg = plot_svg(series("n_dot_l", 5));
  EXPECT_EQ(svg.rfind("<svg class=\"plot\"", 0), 0u);
  EXPECT_NE(svg.find("n·l"), std::string::npos);
  const auto failed = svg.find("class=\"dots failed\" d=\"M");
  ASSERT_NE(failed, std::string::npos);
  const auto end = svg.find('"', failed + 24);
  const std::string path = svg.substr(failed + 23, end - failed - 23);
  EXPECT_EQ(std::count(path.begin(), path.end(), 'M'), 5);  // every failing sample
  const auto got = svg.find("class=\"dots got\" d=\"");
  const std::string passing = svg.substr(got, svg.find('"', got + 20) - got);
  EXPECT_LE(std::count(passing.begin(), passing.end(), 'M'), 400);  // thinned
  EXPECT_EQ(plot_svg(series("n_dot_l", 5)), svg);                   // deterministic
  EXPECT_EQ(plot_counts(series("n_dot_l", 5)).failed, 5);
}

TEST(Plots, FalloffIsLogLogWithoutTheAmbient) {
  const std::string svg = plot_svg(series("distance", 0));
  EXPECT_NE(svg.find("distance to the light (log)"), std::string::npos);
  EXPECT_NE(svg.find(">0.1</text>"), std::string::npos);  // decades on x
  EXPECT_NE(svg.find(">100</text>"), std::string::npos);
  EXPECT_NE(svg.find(">0.001</text>"), std::string::npos);  // 1/d² down to 1e-4: ambient removed
}

TEST(Plots, AConstantSeriesGetsReadableTicks) {
  auto s = series("expected", 0);
  for (auto& p : s.samples) p.expected = p.got = glm::dvec3(0.0404624);
  const std::string svg = plot_svg(s);
  EXPECT_EQ(svg.find("0.0404624</text>"), std::string::npos) << svg.substr(0, 2000);
  EXPECT_NE(svg.find("class=\"diagonal\""), std::string::npos);
}

TEST(Plots, AStandalonePlotCarriesItsNamespaceAndStyle) {
  PlotOptions o;
  o.standalone = true;
  const std::string svg = plot_svg(series("n_dot_l", 1), o);
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("<style>svg.plot"), std::string::npos);
}

TEST(Html, OneSelfContainedPageWithEverySection) {
  auto r = testing::failing_result();
  r.series = {series("n_dot_l", 5)};
  r.renders = {two_by_two()};
  auto c = testing::context();
  SourceFile frag{"dir/shader.frag", "#version 330 core\n\n\n\n\n\nuniform float gamma;\n"};
  c.fragment = &frag;
  const std::string page = html_report(r, c);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  for (const char* part :
       {"id=\"terms\"", "id=\"renders\"", "id=\"plots\"", "id=\"lint\"", "data-term=\"diffuse\"",
        "data-view=\"error\"", "class=\"legend-bar\"", "<code>diffuse_unclamped</code>",
        "id=\"term-diffuse\"", "data-probe=\"diffuse.n_dot_l\"", "data-verdict=\"fail\""})
    EXPECT_NE(page.find(part), std::string::npos) << part;
  // Nothing outside the page: no script, no link, no remote URL.
  for (const char* outside : {"<script", "<link", "http://", "https://", "src=\"//"})
    EXPECT_EQ(page.find(outside), std::string::npos) << outside;
  // The lint finding with its source line and a caret under column 14, escaped.
  EXPECT_NE(page.find("<span class=\"ln\">7 | </span>uniform float gamma;\n"
                      "<span class=\"ln\">  | </span>             <span class=\"caret\">^</span>"),
            std::string::npos);
  EXPECT_NE(page.find("not in the spec &lt;&amp; &quot;quoted&quot;&gt;"), std::string::npos);
  EXPECT_EQ(page.find("<& \"quoted\">"), std::string::npos);
}

TEST(Html, WithoutPicturesThePageSaysSo) {
  const std::string page = html_report(testing::compile_error_result(), testing::context());
  EXPECT_NE(page.find("The shaders do not compile"), std::string::npos);
  EXPECT_NE(page.find("Nothing was rendered"), std::string::npos);
  EXPECT_NE(page.find("data-rule=\"compile-error\""), std::string::npos);
}

}  // namespace
}  // namespace fiatlux::report
