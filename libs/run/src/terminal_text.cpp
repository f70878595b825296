// SPDX-License-Identifier: BSD-3-Clause
// terminal_text.cpp — see terminal_text.hpp.
#include "terminal_text.hpp"

#include <cerrno>
#include <cstdio>
#include <iostream>
#include <streambuf>
#include <unistd.h>

namespace nrtrack::cli {

namespace {

// Length of the valid UTF-8 sequence at s[i] (1-4), or 0 when it is not one (overlong forms,
// surrogates and code points above U+10FFFF included).
size_t utf8_length(std::string_view s, size_t i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  size_t n = 0;
  unsigned cp = 0;
  if (c >= 0xC2 && c <= 0xDF) n = 2, cp = c & 0x1F;
  else if (c >= 0xE0 && c <= 0xEF) n = 3, cp = c & 0x0F;
  else if (c >= 0xF0 && c <= 0xF4) n = 4, cp = c & 0x07;
  else return 0;
  if (i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b(i + k) & 0x3F);
  }
  if ((n == 3 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF)))
    return 0;
  return n;
}

}  // namespace

std::string terminal_safe(std::string_view text, size_t max_bytes, bool keep_newlines) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    if (out.size() >= max_bytes) {
      out += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const size_t n = utf8_length(text, i);
    char buf[8];
    if (n == 0 || (c < 0x20 && c != '\t' && !(keep_newlines && c == '\n'))) {
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
      ++i;
      continue;
    }
    // DEL and the C1 controls (U+0080-U+009F) act as escapes on some terminals too.
    const bool c1 = n == 2 && c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0;
    if (c == 0x7F || c1) {
      std::snprintf(buf, sizeof buf, "\\u%04X", c1 ? static_cast<unsigned char>(text[i + 1]) : c);
      out += buf;
      i += n;
      continue;
    }
    out.append(text.substr(i, n));
    i += n;
  }
  return out;
}

std::optional<std::string> first_control_character(std::string_view text) {
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const bool c1 = c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) < 0xA0 &&
                    static_cast<unsigned char>(text[i + 1]) >= 0x80;
    if ((c < 0x20 && c != '\t') || c == 0x7F || c1) return terminal_safe(text.substr(i, c1 ? 2 : 1));
  }
  return std::nullopt;
}

namespace {

// How many bytes at the end of `s` start a UTF-8 sequence that the next write may complete.
size_t incomplete_tail(std::string_view s) {
  for (size_t back = 1; back <= 3 && back <= s.size(); ++back) {
    const unsigned char c = static_cast<unsigned char>(s[s.size() - back]);
    if ((c & 0xC0) == 0x80) continue;  // a continuation byte: look further back
    const size_t need = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c < 0xE0 ? 2 : 1;
    return need > back ? back : 0;
  }
  return 0;
}

bool write_all(int fd, const std::string& bytes) {
  for (size_t done = 0; done < bytes.size();) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    done += static_cast<size_t>(w);
  }
  return true;
}

// The guarded stream: stdio hands it its buffer; a UTF-8 sequence cut by the buffer's end waits
// for the rest, so it is judged whole.
struct Guard {
  std::string pending;
};

ssize_t guarded_write(void* cookie, const char* data, size_t size) {
  auto& g = *static_cast<Guard*>(cookie);
  g.pending.append(data, size);
  const size_t keep = incomplete_tail(g.pending);
  const std::string safe =
      terminal_safe(std::string_view(g.pending).substr(0, g.pending.size() - keep), std::string::npos, true);
  g.pending.erase(0, g.pending.size() - keep);
  return write_all(STDOUT_FILENO, safe) ? static_cast<ssize_t>(size) : -1;
}

int guarded_close(void* cookie) {
  auto& g = *static_cast<Guard*>(cookie);
  const bool ok = write_all(STDOUT_FILENO, terminal_safe(g.pending, std::string::npos, true));
  g.pending.clear();
  return ok ? 0 : EOF;
}

// std::cout through the same FILE (libstdc++'s own sync buffer keeps the stdout of program start).
class StdioBuf : public std::streambuf {
 protected:
  int overflow(int c) override { return c == EOF ? 0 : std::fputc(c, stdout); }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    return static_cast<std::streamsize>(std::fwrite(s, 1, static_cast<size_t>(n), stdout));
  }
  int sync() override { return std::fflush(stdout); }
};

}  // namespace

void guard_stdout() {
  // Never destroyed: stdio flushes stdout, and the standard library std::cout, after every
  // static destructor has run.
  static Guard* const guard = new Guard;
  static StdioBuf* const buf = new StdioBuf;
  cookie_io_functions_t io{};
  io.write = guarded_write;
  io.close = guarded_close;
  FILE* f = ::fopencookie(guard, "w", io);
  if (!f) return;  // out of memory at start: stdout stays as it was
  std::setvbuf(f, nullptr, ::isatty(STDOUT_FILENO) ? _IOLBF : _IOFBF, BUFSIZ);
  stdout = f;
  std::cout.rdbuf(buf);
}

bool flush_stdout() { return std::fflush(stdout) == 0 && !std::ferror(stdout); }

std::string valid_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const size_t n = utf8_length(text, i);
    if (n == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

}  // namespace nrtrack::cli
