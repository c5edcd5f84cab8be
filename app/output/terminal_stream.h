#pragma once
// Standard output and error as a terminal should see them: every byte the program prints
// passes render::terminalText's rule, so a scene's name or description cannot move the
// cursor, retitle the window or hide an error (ESC sequences, C1 controls) in any message,
// warning or text report. JSON output has no control characters to change.

#include <streambuf>
#include <string>

#include "render/escape.h"

namespace app {

class TerminalSafeBuffer : public std::streambuf {
 public:
  explicit TerminalSafeBuffer(std::streambuf* out) : out_(out) {}

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    return put(static_cast<unsigned char>(c)) ? c : traits_type::eof();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    for (std::streamsize i = 0; i < n; ++i)
      if (!put(static_cast<unsigned char>(s[i]))) return i;
    return n;
  }
  int sync() override {
    if (pendingC2_ && !raw(0xC2)) return -1;
    pendingC2_ = false;
    return out_->pubsync();
  }

 private:
  bool raw(unsigned char c) { return out_->sputc(static_cast<char>(c)) != traits_type::eof(); }
  bool text(const std::string& s) { return out_->sputn(s.data(), static_cast<std::streamsize>(s.size())) == static_cast<std::streamsize>(s.size()); }
  // 0xC2 starts both U+0080..U+009F (C1 controls) and ordinary characters: held one byte.
  bool put(unsigned char c) {
    if (pendingC2_) {
      pendingC2_ = false;
      if (c >= 0x80 && c <= 0x9F) return text(render::terminalText(std::string{'\xC2', static_cast<char>(c)}));
      if (!raw(0xC2)) return false;
    }
    if (c == 0xC2) {
      pendingC2_ = true;
      return true;
    }
    if (render::detail::isControl(c)) return text(render::terminalText(std::string(1, static_cast<char>(c))));
    return raw(c);
  }

  std::streambuf* out_;
  bool pendingC2_ = false;
};

}  // namespace app
