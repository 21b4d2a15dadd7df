// Which URIs inside a glTF Facet follows (docs/GLTF.md, "Files"): relative paths below the
// model's folder, and base64 data URIs for buffers. Nothing else is ever opened.
#pragma once

#include <optional>
#include <string>

namespace facet::gltf {

// %XX decoded (a malformed escape is kept as written, as tinygltf does).
std::string percentDecode(const std::string& uri);

// A buffer URI tinygltf decodes itself: data:application/octet-stream;base64,... or
// data:application/gltf-buffer;base64,...
bool isEmbeddedBufferUri(const std::string& uri);

// Why a decoded relative URI may not be followed, or nothing when it may: empty, absolute
// ("/x", "\\x", "C:..."), a scheme ("file:", "http:", "data:" of another kind), a backslash, a
// NUL or control character, or a ".." segment (unless `allowParent`: then the resolved path
// is checked against the allowed roots instead).
std::optional<std::string> uriProblem(const std::string& decoded, bool allowParent);

// The scheme part of uriProblem alone: a scheme (a letter, then letters, digits, '+', '-' or
// '.', then ':'), which Facet never follows, or a data URI of a kind a buffer cannot be.
std::optional<std::string> uriSchemeProblem(const std::string& decoded);

}  // namespace facet::gltf
