// JSON as Facet reads its own files (scene files, batch job files), in time linear in the text:
// comments are allowed; a key given twice in one object and nesting deeper than 64 levels are
// errors; a syntax error or a
// number too large for a double names the line and quotes it. Every error is an InputError
// naming `source`, the field (or "line N") and the value. Also the pieces both readers build
// their messages from, and the bounded read of the file itself.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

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
  // When set, the number of values built is added here (the work is one step per value).
  std::size_t* valuesRead = nullptr;
};

nlohmann::ordered_json parseStrictJson(const std::string& text, const std::string& source,
                                       const StrictJsonOptions& options = {});

// Nesting past the limit of parseJsonDocument: depth() is the level of the container that
// passed it (the limit + 1).
class JsonTooDeep : public std::runtime_error {
 public:
  JsonTooDeep(std::size_t depth, std::size_t limit);
  std::size_t depth() const noexcept { return depth_; }
  std::size_t limit() const noexcept { return limit_; }

 private:
  std::size_t depth_;
  std::size_t limit_;
};

// A number too large for a double ("1e309") in parseJsonDocument: path() is the value's place
// ("nodes[0].translation[0]", empty for the document itself), token() the number as written,
// byte() its 0-based offset in the text.
class JsonNumberTooLarge : public std::runtime_error {
 public:
  JsonNumberTooLarge(std::string path, std::string token, std::size_t byte);
  const std::string& path() const noexcept { return path_; }
  const std::string& token() const noexcept { return token_; }
  std::size_t byte() const noexcept { return byte_; }

 private:
  std::string path_;
  std::string token_;
  std::size_t byte_;
};

// The reader of parseStrictJson for a format that words its own messages (glTF): the same one
// pass in time linear in the text, and a key given twice in one object is the same InputError
// (naming `source` and the key's path, "nodes[3].mesh"). But the text is standard JSON (no
// comments), nesting deeper than `maxDepth` levels throws JsonTooDeep, a number too large for
// a double throws JsonNumberTooLarge (naming its path), and a syntax error is thrown as
// nlohmann's parse_error, for the caller to word. When `valuesRead` is set, the number of values
// built is added there.
nlohmann::ordered_json parseJsonDocument(std::string_view text, const std::string& source,
                                         std::size_t maxDepth, std::size_t* valuesRead = nullptr);

// Field paths in messages: "jobs[3]" + "size" -> "jobs[3].size"; "line 7:" + "size" ->
// "line 7: size"; "" + "size" -> "size".
std::string jsonMember(const std::string& prefix, std::string_view key);
// "objects" + 2 -> "objects[2]".
std::string jsonElement(const std::string& prefix, std::size_t index);
// A value as JSON text for a message, cut to 60 characters ("..." at the end).
std::string quotedJson(const nlohmann::ordered_json& value);

// The whole of the input file `path` (`kind`, e.g. "scene file", names it in messages), read in
// binary. InputError (source and value: the path) when it does not exist, is a folder, cannot be
// read, or is larger than `maxBytes` ("too large for a <kind> (limit N bytes<hint>)"; the value
// is then its size where the file system reports one).
std::string readInputFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                          const std::string& kind, const std::string& hint = "");

// Why `path` is not a file to read as a `kind` ("scene file", "glTF file"), or nothing: a
// folder, a FIFO, a socket or a device (reading a FIFO would wait for a writer forever; a device
// may never end). Found with stat(), without opening it; a missing file is not a problem here
// (the reader names it).
std::optional<std::string> specialFileProblem(const std::filesystem::path& path,
                                              const std::string& kind);

}  // namespace facet
