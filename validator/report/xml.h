// Escaping for XML and HTML text and attribute values. Characters XML 1.0 forbids (control
// characters other than tab, newline and carriage return) become U+FFFD, so the output always
// parses; everything else, UTF-8 included, passes through.
#pragma once

#include <string>
#include <string_view>

namespace fiatlux::report {

std::string xml_escape(std::string_view s);  // & < > " ' as entities

}  // namespace fiatlux::report
