// JSON as Facet reads its own files (scene files, batch job files): comments are allowed; a key
// given twice in one object and nesting deeper than 64 levels are errors; a syntax error or a
// number too large for a double names the line and quotes it. Every error is an InputError
// naming `source`, the field (or "line N") and the value.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace facet {

struct StrictJsonOptions {
  // The name of the document's top value in messages: "" for a whole file, "line 7:" for one
  // line of a JSON Lines file ("line 7:" + "size" reads "line 7: size").
  std::string rootPath;
  // With rootPath empty: the name of a top-level array ("jobs" -> "jobs[3].size").
  std::string topArrayName;
  // The line of `text`'s first line in its file (JSON Lines parse one line at a time).
  std::size_t firstLine = 1;
};

nlohmann::ordered_json parseStrictJson(const std::string& text, const std::string& source,
                                       const StrictJsonOptions& options = {});

}  // namespace facet
