// SPDX-License-Identifier: BSD-3-Clause
// svg_writer.cpp — SvgWriter.
#include "svg_writer.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace nrtrack::plot {

namespace {
// Length of the well-formed UTF-8 sequence at text[i] that XML allows (no surrogates, no
// U+FFFE/U+FFFF, nothing past U+10FFFF, no overlong forms), or 0.
size_t utf8_sequence(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  size_t n;
  uint32_t cp;
  if (b0 >= 0xC2 && b0 <= 0xDF) n = 2, cp = b0 & 0x1Fu;
  else if (b0 >= 0xE0 && b0 <= 0xEF) n = 3, cp = b0 & 0x0Fu;
  else if (b0 >= 0xF0 && b0 <= 0xF4) n = 4, cp = b0 & 0x07u;
  else return 0;
  if (i + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3Fu);
  }
  if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF))) return 0;
  if ((cp >= 0xD800 && cp <= 0xDFFF) || cp == 0xFFFE || cp == 0xFFFF) return 0;
  return n;
}
}  // namespace

std::string escape_xml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: {
        const unsigned char u = static_cast<unsigned char>(c);
        if (u < 0x80) {
          // Control characters are not allowed in XML 1.0 text; logs may hold anything.
          out += u < 0x20 && c != '\n' && c != '\t' ? ' ' : c;
        } else if (const size_t n = utf8_sequence(text, i)) {
          out.append(text.substr(i, n));
          i += n - 1;
        } else {
          out += "\uFFFD";  // a byte that is not (allowed) UTF-8: the replacement character
        }
      }
    }
  }
  return out;
}

double text_width(std::string_view text, double size) {
  size_t glyphs = 0;
  for (unsigned char c : text)
    if ((c & 0xC0) != 0x80) ++glyphs;
  return 0.6 * size * static_cast<double>(glyphs);
}

SvgWriter::SvgWriter(double width, double height) {
  out_.reserve(1 << 18);
  out_ += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
  number(width);
  out_ += "\" height=\"";
  number(height);
  out_ += "\" viewBox=\"0 0 ";
  number(width);
  out_ += ' ';
  number(height);
  out_ += "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
}

void SvgWriter::number(double v) {
  // Two decimals are below a pixel's hundredth: enough, and it keeps files small.
  char buf[32];
  if (!std::isfinite(v)) v = 0;
  int n = std::snprintf(buf, sizeof buf, "%.2f", v);
  // Trim trailing zeros ("12.50" -> "12.5", "3.00" -> "3").
  while (n > 0 && buf[n - 1] == '0') --n;
  if (n > 0 && buf[n - 1] == '.') --n;
  if (n == 2 && buf[0] == '-' && buf[1] == '0') {
    buf[0] = '0';
    n = 1;
  }
  out_.append(buf, static_cast<size_t>(n));
}

void SvgWriter::rect(double x, double y, double w, double h, const std::string& fill,
                     const std::string& stroke, double stroke_width) {
  out_ += "<rect";
  attribute("x", x);
  attribute("y", y);
  attribute("width", w);
  attribute("height", h);
  out_ += " fill=\"" + escape_xml(fill) + "\"";
  if (!stroke.empty()) {
    out_ += " stroke=\"" + escape_xml(stroke) + "\"";
    attribute("stroke-width", stroke_width);
  }
  out_ += "/>\n";
}

void SvgWriter::attribute(const char* name, double v) {
  out_ += ' ';
  out_ += name;
  out_ += "=\"";
  number(v);
  out_ += '"';
}

namespace {
std::string stroke_attributes(const Stroke& s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", s.width);
  std::string out = " fill=\"none\" stroke=\"" + escape_xml(s.color) + "\" stroke-width=\"" + buf + "\"";
  if (!s.dash.empty()) out += " stroke-dasharray=\"" + escape_xml(s.dash) + "\"";
  if (s.opacity < 1.0) {
    std::snprintf(buf, sizeof buf, "%.2f", s.opacity);
    out += std::string(" stroke-opacity=\"") + buf + "\"";
  }
  return out;
}
}  // namespace

void SvgWriter::line(double x1, double y1, double x2, double y2, const Stroke& stroke) {
  out_ += "<line";
  attribute("x1", x1);
  attribute("y1", y1);
  attribute("x2", x2);
  attribute("y2", y2);
  out_ += stroke_attributes(stroke);
  out_ += "/>\n";
}

void SvgWriter::polyline(const std::vector<Point>& points, const Stroke& stroke) {
  if (points.size() < 2) return;
  out_ += "<polyline stroke-linejoin=\"round\" stroke-linecap=\"round\"";
  out_ += stroke_attributes(stroke);
  out_ += " points=\"";
  for (size_t i = 0; i < points.size(); ++i) {
    if (i) out_ += ' ';
    number(points[i].x);
    out_ += ',';
    number(points[i].y);
  }
  out_ += "\"/>\n";
}

void SvgWriter::text(double x, double y, std::string_view content, const TextStyle& style) {
  out_ += "<text";
  attribute("x", x);
  attribute("y", y);
  attribute("font-size", style.size);
  out_ += " fill=\"" + escape_xml(style.color) + "\"";
  if (style.anchor == Anchor::middle) out_ += " text-anchor=\"middle\"";
  if (style.anchor == Anchor::end) out_ += " text-anchor=\"end\"";
  if (style.bold) out_ += " font-weight=\"bold\"";
  if (style.rotate != 0) {
    out_ += " transform=\"rotate(";
    number(style.rotate);
    out_ += ' ';
    number(x);
    out_ += ' ';
    number(y);
    out_ += ")\"";
  }
  out_ += '>';
  out_ += escape_xml(content);
  out_ += "</text>\n";
}

void SvgWriter::begin_clip(const std::string& id, double x, double y, double w, double h) {
  out_ += "<clipPath id=\"" + escape_xml(id) + "\"><rect";
  attribute("x", x);
  attribute("y", y);
  attribute("width", w);
  attribute("height", h);
  out_ += "/></clipPath>\n<g clip-path=\"url(#" + escape_xml(id) + ")\">\n";
}

void SvgWriter::end_clip() { out_ += "</g>\n"; }

void SvgWriter::comment(std::string_view text) {
  std::string safe(text);
  for (size_t p; (p = safe.find("--")) != std::string::npos;) safe.replace(p, 2, "- ");
  out_ += "<!-- " + safe + " -->\n";
}

std::string SvgWriter::finish() {
  out_ += "</svg>\n";
  return std::move(out_);
}

}  // namespace nrtrack::plot
