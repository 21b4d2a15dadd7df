#include "gltf/uri_rules.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace facet::gltf {

namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool startsWith(const std::string& text, std::string_view prefix) {
  return text.size() >= prefix.size() && text.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

std::string percentDecode(const std::string& uri) {
  // Exactly tinygltf's decoding (dlib::urldecode), so that the path checked here is the path it
  // asks to open: '+' is a space, and a non-hex digit after '%' counts as 0.
  std::string out;
  out.reserve(uri.size());
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      out.push_back(' ');
    } else if (uri[i] == '%' && i + 2 < uri.size()) {
      const int high = std::max(hexValue(uri[i + 1]), 0);
      const int low = std::max(hexValue(uri[i + 2]), 0);
      out.push_back(static_cast<char>(high * 16 + low));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

bool isEmbeddedBufferUri(const std::string& uri) {
  return startsWith(uri, "data:application/octet-stream;base64,") ||
         startsWith(uri, "data:application/gltf-buffer;base64,");
}

std::optional<std::string> uriProblem(const std::string& decoded, bool allowParent) {
  if (decoded.empty()) return "an empty URI names no file";
  for (char c : decoded) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) return "control characters are not allowed in a file URI";
    if (c == '\\') return "backslashes are not allowed (use '/' between folders)";
  }
  if (decoded[0] == '/') {
    return "absolute paths are not allowed: a URI is relative to the glTF file's folder";
  }
  if (auto problem = uriSchemeProblem(decoded)) return problem;
  if (!allowParent) {
    std::size_t start = 0;
    while (start <= decoded.size()) {
      std::size_t end = decoded.find('/', start);
      if (end == std::string::npos) end = decoded.size();
      if (decoded.compare(start, end - start, "..") == 0 && end - start == 2) {
        return "\"..\" is not allowed: files must lie inside the model's folder (or an allowed "
               "root)";
      }
      start = end + 1;
    }
  }
  return std::nullopt;
}

std::optional<std::string> uriSchemeProblem(const std::string& decoded) {
  // A scheme: a letter, then letters, digits, '+', '-' or '.', then ':' (this also catches
  // drive letters such as "C:").
  if (decoded.empty()) return std::nullopt;
  if (std::isalpha(static_cast<unsigned char>(decoded[0]))) {
    std::size_t i = 1;
    while (i < decoded.size() && (std::isalnum(static_cast<unsigned char>(decoded[i])) ||
                                  decoded[i] == '+' || decoded[i] == '-' || decoded[i] == '.')) {
      ++i;
    }
    if (i < decoded.size() && decoded[i] == ':') {
      if (startsWith(decoded, "data:")) {
        return "only base64 data URIs of type application/octet-stream or "
               "application/gltf-buffer are read";
      }
      return "URI schemes (" + decoded.substr(0, i + 1) +
             ") are not followed: only relative file paths and base64 data URIs are read";
    }
  }
  return std::nullopt;
}

}  // namespace facet::gltf
