#include "batch/output_template.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>

namespace facet::batch {

const std::vector<std::string>& templateNames() {
  static const std::vector<std::string> names = {
      "scene",  "method", "width",   "height",    "size",       "format",
      "view",   "views",  "angle",   "index",     "entry",      "n",
      "camera", "lights", "samples", "png_level", "png_filter", "jpeg_quality"};
  return names;
}

namespace {

std::string knownNames() {
  std::string text;
  for (const std::string& name : templateNames()) text += (text.empty() ? "" : ", ") + name;
  return text;
}

struct Placeholder {
  std::string name;
  int zeroPad = 0;  // 0: as is
};

Placeholder parsePlaceholder(std::string_view body) {
  Placeholder p;
  const std::size_t colon = body.find(':');
  p.name = std::string(body.substr(0, colon));
  if (std::find(templateNames().begin(), templateNames().end(), p.name) == templateNames().end())
    throw TemplateError("unknown placeholder {" + std::string(body) + "} (known: " + knownNames() +
                        ")");
  if (colon != std::string_view::npos) {
    const std::string_view spec = body.substr(colon + 1);
    const bool digits =
        spec.size() >= 2 && spec.size() <= 3 && spec[0] == '0' &&
        std::all_of(spec.begin(), spec.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits)
      throw TemplateError("bad format {" + std::string(body) +
                          "}: the only format is :0N, zero-padding to N digits (e.g. {view:03})");
    p.zeroPad = std::stoi(std::string(spec.substr(1)));
    if (p.zeroPad < 1 || p.zeroPad > 20)
      throw TemplateError("bad format {" + std::string(body) + "}: N must be in [1, 20]");
  }
  return p;
}

// Calls `literal(text)` and `placeholder(p)` in order.
template <class Literal, class Hole>
void scan(const std::string& pattern, Literal literal, Hole placeholder) {
  std::size_t i = 0;
  while (i < pattern.size()) {
    const char c = pattern[i];
    if (c == '{' && i + 1 < pattern.size() && pattern[i + 1] == '{') {
      literal("{");
      i += 2;
    } else if (c == '}' && i + 1 < pattern.size() && pattern[i + 1] == '}') {
      literal("}");
      i += 2;
    } else if (c == '{') {
      const std::size_t close = pattern.find('}', i + 1);
      if (close == std::string::npos)
        throw TemplateError("'{' at character " + std::to_string(i + 1) +
                            " has no closing '}' (write {{ for a literal brace)");
      placeholder(parsePlaceholder(std::string_view(pattern).substr(i + 1, close - i - 1)));
      i = close + 1;
    } else if (c == '}') {
      throw TemplateError("'}' at character " + std::to_string(i + 1) +
                          " closes nothing (write }} for a literal brace)");
    } else {
      literal(std::string_view(pattern).substr(i, 1));
      ++i;
    }
  }
}

}  // namespace

void checkTemplate(const std::string& pattern) {
  scan(
      pattern, [](std::string_view) {}, [](const Placeholder&) {});
}

std::string expandTemplate(const std::string& pattern, const TemplateValues& values) {
  std::string out;
  scan(
      pattern, [&](std::string_view text) { out += text; },
      [&](const Placeholder& p) {
        const auto it = values.find(p.name);
        if (it == values.end()) throw TemplateError("placeholder {" + p.name + "} has no value");
        if (const auto* number = std::get_if<std::int64_t>(&it->second)) {
          std::string digits = std::to_string(*number < 0 ? -*number : *number);
          if (static_cast<int>(digits.size()) < p.zeroPad)
            digits.insert(0, static_cast<std::size_t>(p.zeroPad) - digits.size(), '0');
          out += (*number < 0 ? "-" : "") + digits;
        } else {
          if (p.zeroPad > 0)
            throw TemplateError("{" + p.name + ":0" + std::to_string(p.zeroPad) +
                                "}: zero-padding applies to numbers; {" + p.name + "} is \"" +
                                std::get<std::string>(it->second) + "\" here");
          out += std::get<std::string>(it->second);
        }
      });
  return out;
}

}  // namespace facet::batch
