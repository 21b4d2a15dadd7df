// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cctype>
#include <string_view>

#include "gltf/precheck_checker.hpp"
#include "gltf/uri_rules.hpp"

namespace facet::gltf::precheck {

namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// A character of a URI as a message quotes it: '`', or its code where it is not printable.
std::string quotedCharacter(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u < 0x20 || u >= 0x7f) {
    static const char* digits = "0123456789ABCDEF";
    return std::string("byte 0x") + digits[u >> 4] + digits[u & 15];
  }
  return std::string("'") + c + "'";
}

bool isSchemeCharacter(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
}

// Why a URI is not one (RFC 3986), as far as it matters to Facet: a '%' must start an escape
// of two hexadecimal digits (tinygltf would read "%zz" as a NUL byte), and a ':' before the
// first '/', '?' or '#' must end a scheme (a letter, then letters, digits, '+', '-', '.'): a
// relative reference may not have one in its first segment (":", "1:x", "a b:c").
std::optional<std::string> uriSyntaxProblem(const std::string& uri) {
  const std::size_t colon = uri.find(':');
  if (colon != std::string::npos && colon < uri.find_first_of("/?#")) {
    const bool scheme =
        colon > 0 && std::isalpha(static_cast<unsigned char>(uri[0])) &&
        std::all_of(uri.begin() + 1, uri.begin() + static_cast<std::ptrdiff_t>(colon),
                    isSchemeCharacter);
    if (!scheme)
      return "not a valid URI: the ':' at character " + std::to_string(colon) +
             " would end a scheme, but \"" + uri.substr(0, colon) +
             "\" is not one (a letter, then letters, digits, '+', '-' or '.')";
  }
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') continue;
    if (i + 2 >= uri.size() || hexDigit(uri[i + 1]) < 0 || hexDigit(uri[i + 2]) < 0)
      return "not a valid URI: '%' at character " + std::to_string(i) +
             " must be followed by two hexadecimal digits";
    i += 2;
  }
  return std::nullopt;
}

bool isBase64Character(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/';
}

// Why the data of a base64 data URI (from `start`) is not base64 (RFC 4648; the padding may be
// left out): tinygltf stops at the first character outside the alphabet and keeps what came
// before, so a broken URI would be read short.
std::optional<std::string> base64Problem(const std::string& uri, std::size_t start) {
  std::size_t end = uri.size();
  while (end > start && end + 2 > uri.size() && uri[end - 1] == '=') --end;
  for (std::size_t i = start; i < end; ++i) {
    if (!isBase64Character(uri[i]))
      return "not a valid data URI: " + quotedCharacter(uri[i]) + " at character " +
             std::to_string(i) + " is not base64 (A-Z, a-z, 0-9, '+', '/', '=' at the end)";
  }
  if ((end - start) % 4 == 1)
    return "not a valid data URI: " + std::to_string(end - start) +
           " base64 characters cannot encode whole bytes";
  return std::nullopt;
}

std::string base64Encode(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto byte = [&](std::size_t k) {
      return k < bytes.size() ? static_cast<unsigned>(static_cast<unsigned char>(bytes[k])) : 0u;
    };
    const unsigned n = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

// The buffer data URIs without ";base64" that glTF allows (RFC 2397: the data percent-encoded).
const std::string_view kPlainBufferUris[] = {"data:application/gltf-buffer,",
                                             "data:application/octet-stream,"};

}  // namespace

void Checker::checkImage(const Json& image, const std::string& prefix) {
  const Json* view = find(image, "bufferView");
  const Json* uri = find(image, "uri");
  // glTF: one of the two (the validator's ONE_OF_MISMATCH); tinygltf's own refusal named no
  // field.
  if (!view && !uri) fail(prefix, image, "an image needs a uri or a bufferView");
  if (view) {
    index(*view, at(prefix, "bufferView"), "bufferViews");
    // UNSATISFIED_DEPENDENCY: mimeType is required with a bufferView; the bytes decide.
    if (!find(image, "mimeType"))
      notes_.push_back(at(prefix, "mimeType") +
                       " is missing (glTF requires it with a bufferView): the image's bytes "
                       "decide its type");
  }
  if (!uri || !uri->is_string()) return;
  // As a buffer's uri (checkBuffer): a data URI of base64, or a relative reference without a
  // scheme.
  const std::string& text = uri->get_ref<const std::string&>();
  const std::string field = at(prefix, "uri");
  if (text.rfind("data:", 0) == 0) {
    const std::size_t comma = text.find(',');
    const std::string_view header(text.data(), comma == std::string::npos ? 0 : comma);
    if (comma == std::string::npos || header.size() < 7 ||
        header.substr(header.size() - 7) != ";base64")
      fail(field, *uri,
           "not a data URI Facet reads: image data URIs must be data:<type>;base64,<data>");
    if (const auto problem = base64Problem(text, comma + 1)) fail(field, *uri, *problem);
    return;
  }
  // The path's own rules (absolute, "..", the allowed roots) are the file guard's, where the
  // image is read (textures.cpp): its message names the texture that reads it.
  if (const auto problem = uriSyntaxProblem(text)) fail(field, *uri, *problem);
  if (const auto problem = uriSchemeProblem(percentDecode(text))) fail(field, *uri, *problem);
}

std::uint64_t Checker::checkBuffer(Json& buffer, const std::string& prefix, std::size_t i,
                                   bool used) {
  const Json* lengthValue = find(buffer, "byteLength");
  if (!lengthValue) throw InputError(source_, at(prefix, "byteLength"), "(missing)", "required");
  const std::uint64_t length = unsignedInteger(*lengthValue, at(prefix, "byteLength"));
  if (length == 0) fail(at(prefix, "byteLength"), *lengthValue, "must be at least 1");
  if (length > limits_.maxFileBytes)
    fail(at(prefix, "byteLength"), *lengthValue,
         "over the limit of " + std::to_string(limits_.maxFileBytes) + " bytes a buffer");
  const Json* uri = find(buffer, "uri");
  if (!uri && !(binary_ && i == 0) && !used) {
    // Nothing reads it, and tinygltf refuses a buffer without a uri outside a .glb: it is
    // given one zero byte instead.
    unusedBuffers_.push_back(prefix);
    buffer["byteLength"] = 1;
    buffer["uri"] = "data:application/octet-stream;base64,AA==";
    amended_ = true;
    return 1;
  }
  totalBytes_ += length;
  if (totalBytes_ > limits_.maxTotalBufferBytes)
    fail(at(prefix, "byteLength"), *lengthValue,
         "the buffers together exceed the limit of " + std::to_string(limits_.maxTotalBufferBytes) +
             " bytes");
  if (!uri) {
    if (!binary_ || i != 0) {
      throw InputError(source_, at(prefix, "uri"), "(missing)",
                       "a buffer needs a uri (only the first buffer of a .glb is its BIN chunk)");
    }
    if (binLength_ == 0) {
      fail(at(prefix, "byteLength"), *lengthValue, "the .glb has no BIN chunk for this buffer");
    }
    if (length > binLength_) {
      fail(at(prefix, "byteLength"), *lengthValue,
           "longer than the .glb's BIN chunk (" + std::to_string(binLength_) + " bytes)");
    }
    return length;
  }
  if (!uri->is_string()) fail(at(prefix, "uri"), *uri, "expected a string");
  const std::string text = uri->get<std::string>();
  if (isEmbeddedBufferUri(text)) {
    if (const auto problem = base64Problem(text, text.find(',') + 1))
      fail(at(prefix, "uri"), *uri, *problem);
    return length;
  }
  for (std::string_view header : kPlainBufferUris) {
    if (text.rfind(header, 0) != 0) continue;
    const std::string bytes = plainDataUri(text, header.size(), at(prefix, "uri"), *uri);
    if (bytes.size() != length)
      fail(at(prefix, "uri"), *uri,
           "holds " + std::to_string(bytes.size()) + " bytes, but byteLength is " +
               std::to_string(length));
    // tinygltf decodes base64 data URIs only.
    buffer["uri"] = "data:application/gltf-buffer;base64," + base64Encode(bytes);
    amended_ = true;
    return length;
  }
  if (const auto problem = uriSyntaxProblem(text)) fail(at(prefix, "uri"), *uri, *problem);
  if (const auto problem = uriProblem(percentDecode(text), allowParent_))
    fail(at(prefix, "uri"), *uri, *problem);
  return length;
}

// RFC 2397's data without ";base64": the octets percent-encoded, every other character itself.
std::string Checker::plainDataUri(const std::string& text, std::size_t start,
                                  const std::string& field, const Json& value) const {
  std::string bytes;
  bytes.reserve(text.size() - start);
  for (std::size_t k = start; k < text.size(); ++k) {
    if (text[k] != '%') {
      bytes.push_back(text[k]);
      continue;
    }
    if (k + 2 >= text.size() || hexDigit(text[k + 1]) < 0 || hexDigit(text[k + 2]) < 0)
      fail(field, value,
           "not a valid data URI: '%' at character " + std::to_string(k) +
               " must be followed by two hexadecimal digits");
    bytes.push_back(static_cast<char>(hexDigit(text[k + 1]) * 16 + hexDigit(text[k + 2])));
    k += 2;
  }
  return bytes;
}

}  // namespace facet::gltf::precheck
