// Output path templates: "out/{scene}_{method}_{view:03}.png". A placeholder is a name in braces,
// optionally with ":0N" (an integer zero-padded to N digits); "{{" and "}}" are literal braces.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace facet::batch {

using TemplateValue = std::variant<std::int64_t, std::string>;
using TemplateValues = std::map<std::string, TemplateValue, std::less<>>;

// Why a template cannot be expanded (the caller adds the file, job and field).
class TemplateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The names every job defines (docs/BATCH.md lists what each means).
const std::vector<std::string>& templateNames();

// Throws TemplateError for an unknown name, a bad format or an unmatched brace.
std::string expandTemplate(const std::string& pattern, const TemplateValues& values);

// Checks the syntax and the names without values (so a bad template is reported once, early).
void checkTemplate(const std::string& pattern);

}  // namespace facet::batch
