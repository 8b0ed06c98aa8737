#pragma once
// Text made safe inside HTML or SVG markup (element text and double-quoted
// attributes). StrictXml (the trajectory SVG) also writes ' as &apos; and
// turns the control characters XML 1.0 forbids into spaces.

#include <string>
#include <string_view>

namespace shoal::observer {

enum class MarkupEscape { Html, StrictXml };

inline std::string escape_markup(std::string_view text, MarkupEscape mode = MarkupEscape::Html) {
  const bool strict = mode == MarkupEscape::StrictXml;
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'':
        out += strict ? "&apos;" : "'";
        break;
      default:
        if (strict && static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') {
          out += ' ';
        } else {
          out += c;
        }
    }
  }
  return out;
}

}  // namespace shoal::observer
