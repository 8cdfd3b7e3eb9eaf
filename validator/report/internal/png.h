// Small images for the reports: 8-bit RGB, encoded as PNG (libpng) and as data: URLs, so that an
// HTML page or a PrairieLearn result carries its pictures inline.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fiatlux::report {

struct Rgb8Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // rows top to bottom, 3 bytes a pixel
  void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b);
};

std::string encode_png(const Rgb8Image& image);  // the file's bytes; "" if libpng fails
std::string base64(std::string_view bytes);
std::string data_url(const std::string& mime, std::string_view bytes);  // "data:MIME;base64,..."
std::string png_data_url(const Rgb8Image& image);

}  // namespace fiatlux::report
