#pragma once
// Text as XML (and HTML) character data or an attribute value: the SVG figures here, the
// gallery's pages in app/.

#include <string>

namespace render {

inline std::string xmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace render
