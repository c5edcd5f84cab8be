#pragma once
// Names and text from a scene are data wherever they land. One function per place:
// XML and HTML text or attributes (the SVG figures here, the gallery's pages in app/), a
// path inside a link (`href`, `src`), a JavaScript string, and a terminal. A scene may come
// from a stranger; none of these lets its text become markup, script, a different link, or
// a terminal control sequence.

#include <cstdio>
#include <string>

namespace render {

namespace detail {
inline std::string hexByte(unsigned char c, const char* format) {
  char buf[8];
  std::snprintf(buf, sizeof buf, format, c);
  return buf;
}
// C0 controls other than tab and newline, and DEL: the bytes that are not text.
inline bool isControl(unsigned char c) { return (c < 0x20 && c != '\n' && c != '\t') || c == 0x7f; }
}  // namespace detail

/// Text as XML character data or a double-quoted attribute value. Control characters,
/// which XML 1.0 does not allow even escaped, are shown as `\xNN`.
inline std::string xmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (detail::isControl(static_cast<unsigned char>(c))) out += detail::hexByte(static_cast<unsigned char>(c), "\\x%02X");
        else out += c;
    }
  }
  return out;
}

/// A relative path as the path of a URL: every byte but the unreserved ones (RFC 3986:
/// letters, digits, - . _ ~) and the separator '/' percent-encoded, so '#', '?', '%', space
/// and quotes in a file name stay part of the file name. Escape the result with xmlEscape
/// too when it goes into an attribute (it then has nothing to escape).
inline std::string urlPathEscape(const std::string& path) {
  std::string out;
  out.reserve(path.size());
  for (char ch : path) {
    const auto c = static_cast<unsigned char>(ch);
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '_' || c == '~' || c == '/';
    out += plain ? std::string(1, ch) : detail::hexByte(c, "%%%02X");
  }
  return out;
}

/// Text as a double-quoted JavaScript (and JSON) string literal, quotes included. Everything
/// outside printable ASCII, and < > & (so "</script>" cannot end a script element), is a
/// \u escape; bytes of a multi-byte UTF-8 character are decoded to their code point.
inline std::string jsString(const std::string& text) {
  std::string out = "\"";
  const auto u = [&](unsigned cp) {
    char buf[16];
    if (cp < 0x10000) {
      std::snprintf(buf, sizeof buf, "\\u%04X", cp);
      out += buf;
    } else {  // a surrogate pair
      cp -= 0x10000;
      std::snprintf(buf, sizeof buf, "\\u%04X\\u%04X", 0xD800 + (cp >> 10), 0xDC00 + (cp & 0x3FF));
      out += buf;
    }
  };
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
      ++i;
    } else if (c >= 0x20 && c < 0x7f && c != '<' && c != '>' && c != '&') {
      out += static_cast<char>(c);
      ++i;
    } else if (c < 0x80) {
      u(c);
      ++i;
    } else {
      const std::size_t n = (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
      bool valid = n > 0 && i + n <= text.size();
      unsigned cp = n == 2 ? (c & 0x1F) : n == 3 ? (c & 0x0F) : (c & 0x07);
      for (std::size_t k = 1; valid && k < n; ++k) {
        const auto b = static_cast<unsigned char>(text[i + k]);
        valid = (b >> 6) == 0x2;
        cp = (cp << 6) | (b & 0x3F);
      }
      u(valid ? cp : 0xFFFD);  // a stray byte becomes the replacement character
      i += valid ? n : 1;
    }
  }
  return out + "\"";
}

/// Where the first control character of `text` is (C0 but newline and tab, DEL, or a C1
/// control U+0080 to U+009F), or npos: what terminalText shows escaped.
inline std::size_t firstControlCharacter(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (detail::isControl(c)) return i;
    if (c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 && static_cast<unsigned char>(text[i + 1]) <= 0x9F) return i;
  }
  return std::string::npos;
}

/// Text for a terminal: control characters (ESC among them) and the C1 controls U+0080 to
/// U+009F shown as `\xNN` and `\u{NN}`; newline and tab kept.
inline std::string terminalText(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (detail::isControl(c)) {
      out += detail::hexByte(c, "\\x%02X");
    } else if (c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 && static_cast<unsigned char>(text[i + 1]) <= 0x9F) {
      out += detail::hexByte(static_cast<unsigned char>(text[++i]), "\\u{%02X}");
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

}  // namespace render
