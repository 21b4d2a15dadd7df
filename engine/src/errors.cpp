#include "facet/errors.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <utility>

namespace facet {
namespace {

// The length of the well-formed UTF-8 sequence at text[i] and its code point, or 0 when the
// bytes there are not one (overlong forms, surrogates and values past U+10FFFF included).
std::size_t utf8Sequence(std::string_view text, std::size_t i, std::uint32_t& code) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char b0 = byte(0);
  if (b0 < 0x80) {
    code = b0;
    return 1;
  }
  std::size_t length = 0;
  std::uint32_t minimum = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2;
    code = b0 & 0x1Fu;
    minimum = 0x80;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3;
    code = b0 & 0x0Fu;
    minimum = 0x800;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4;
    code = b0 & 0x07u;
    minimum = 0x10000;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(k) & 0x3Fu);
  }
  if (code < minimum || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return length;
}

// Code points a terminal acts on or that reorder the text around them.
bool mustEscape(std::uint32_t code) {
  return code < 0x20 || (code >= 0x7F && code <= 0x9F) || (code >= 0x202A && code <= 0x202E) ||
         (code >= 0x2066 && code <= 0x2069) || code == 0x200E || code == 0x200F;
}

}  // namespace

std::string printable(std::string_view text, std::size_t limit) {
  std::string out;
  out.reserve(std::min(text.size(), limit + 32));
  std::size_t characters = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    std::uint32_t code = 0;
    const std::size_t length = utf8Sequence(text, i, code);
    if (characters == limit) break;
    char escape[16];
    if (length == 0) {
      std::snprintf(escape, sizeof escape, "\\x%02x", static_cast<unsigned char>(text[i]));
      out += escape;
    } else if (mustEscape(code)) {
      std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(code));
      out += escape;
    } else {
      out.append(text.substr(i, length));
    }
    ++characters;
    i += length == 0 ? 1 : length;
  }
  if (i < text.size()) {
    std::size_t total = characters;
    while (i < text.size()) {
      std::uint32_t code = 0;
      const std::size_t length = utf8Sequence(text, i, code);
      i += length == 0 ? 1 : length;
      ++total;
    }
    out += "... (" + std::to_string(total) + " characters)";
  }
  return out;
}

InputError::InputError(std::string source, std::string field, std::string value,
                       const std::string& why)
    : std::runtime_error(
          printable(source, kPrintedNameLimit) + ": " + printable(field, kPrintedNameLimit) +
          " = " + printable(value, kPrintedNameLimit) + ": " + printable(why, kPrintedReasonLimit)),
      source_(std::move(source)),
      field_(std::move(field)),
      value_(std::move(value)),
      why_(why) {}

}  // namespace facet
