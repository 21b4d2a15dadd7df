#include "gltf/precheck.hpp"

#include <algorithm>
#include <optional>
#include <string_view>

#include "facet/errors.hpp"
#include "facet/strict_json.hpp"
#include "gltf/precheck_checker.hpp"

namespace facet::gltf {

namespace {

using precheck::Json;

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;

std::uint32_t readU32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

}  // namespace

bool looksLikeGlb(const std::uint8_t* bytes, std::size_t size) {
  return size >= 4 && readU32(bytes) == kGlbMagic;
}

GlbLayout checkGlb(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  if (size < 20) {
    throw InputError(source, "GLB header", std::to_string(size) + " bytes",
                     "too short for a .glb (a header and a JSON chunk need 20 bytes)");
  }
  const std::uint32_t version = readU32(bytes + 4);
  if (version != 2) {
    throw InputError(source, "GLB header.version", std::to_string(version), "only GLB version 2");
  }
  GlbLayout layout;
  layout.length = readU32(bytes + 8);
  if (layout.length > size) {
    throw InputError(
        source, "GLB header.length", std::to_string(layout.length),
        "longer than the file (" + std::to_string(size) + " bytes): the file is truncated");
  }
  if (layout.length < 20) {
    throw InputError(source, "GLB header.length", std::to_string(layout.length),
                     "too short for a header and a JSON chunk");
  }
  const std::uint64_t jsonLength = readU32(bytes + 12);
  if (readU32(bytes + 16) != kChunkJson) {
    throw InputError(source, "GLB chunk 0", "type " + std::to_string(readU32(bytes + 16)),
                     "the first chunk must be JSON");
  }
  if (jsonLength == 0 || 20 + jsonLength > layout.length) {
    throw InputError(source, "GLB chunk 0.length", std::to_string(jsonLength),
                     "the JSON chunk must fit in the GLB's " + std::to_string(layout.length) +
                         " bytes and not be empty");
  }
  layout.jsonOffset = 20;
  layout.jsonLength = static_cast<std::size_t>(jsonLength);
  const std::uint64_t binHeader = 20 + jsonLength;
  if (binHeader < layout.length) {
    if (binHeader % 4 != 0) {
      throw InputError(source, "GLB chunk 0.length", std::to_string(jsonLength),
                       "chunks must start on a 4-byte boundary");
    }
    if (binHeader + 8 > layout.length) {
      throw InputError(source, "GLB chunk 1", std::to_string(layout.length - binHeader) + " bytes",
                       "too short for a chunk header (8 bytes)");
    }
    const std::uint64_t binLength = readU32(bytes + binHeader);
    const std::uint32_t binType = readU32(bytes + binHeader + 4);
    if (binType != kChunkBin) {
      throw InputError(source, "GLB chunk 1", "type " + std::to_string(binType),
                       "the second chunk must be BIN");
    }
    if (binLength == 0 || binLength % 4 != 0 || binHeader + 8 + binLength > layout.length) {
      throw InputError(source, "GLB chunk 1.length", std::to_string(binLength),
                       "the BIN chunk must be non-empty, a multiple of 4 bytes, and fit in the "
                       "GLB's " +
                           std::to_string(layout.length) + " bytes");
    }
    layout.binLength = static_cast<std::size_t>(binLength);
  }
  return layout;
}

std::optional<AmendedDocument> precheckDocument(const char* json, std::size_t length,
                                                const std::string& source, const GltfLimits& limits,
                                                bool binary, std::size_t binLength,
                                                bool allowParentSegments,
                                                std::vector<std::string>& warnings,
                                                std::size_t* jsonValues) {
  const std::string_view text(json, length);
  // glTF forbids a byte order mark (JSON text is UTF-8 without one); the parser skips it, and
  // the document is read as it would be without it.
  if (text.substr(0, 3) == "\xEF\xBB\xBF")
    warnings.push_back(source + ": the " + (binary ? "JSON chunk" : "JSON") +
                       " starts with a UTF-8 byte order mark, which glTF forbids: read without it");
  Json root;
  try {
    root = parseJsonDocument(text, source, limits.maxJsonDepth, jsonValues);
  } catch (const JsonNumberTooLarge& e) {
    const std::size_t line =
        1 + static_cast<std::size_t>(std::count(
                text.begin(),
                text.begin() + static_cast<std::ptrdiff_t>(std::min(e.byte(), length)), '\n'));
    throw InputError(source, e.path().empty() ? "(document)" : e.path(), e.token(),
                     "a number too large for a double (JSON line " + std::to_string(line) + ")");
  } catch (const JsonTooDeep& e) {
    throw InputError(source, "(document)", "(nested " + std::to_string(e.depth()) + " deep)",
                     "JSON nested deeper than " + std::to_string(e.limit()) + " levels");
  } catch (const Json::exception& e) {
    std::string why = e.what();
    if (const auto bracket = why.find("] ");
        why.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
      why = why.substr(bracket + 2);
    throw InputError(source, "(document)", binary ? "JSON chunk" : "JSON", "invalid JSON: " + why);
  }
  precheck::Checker checker(source, limits, binary, binLength, allowParentSegments, warnings);
  if (!checker.check(root)) return std::nullopt;
  return AmendedDocument{root.dump(), checker.viewlessIndices()};
}

std::vector<std::uint8_t> rebuildGlb(const std::uint8_t* bytes, const GlbLayout& layout,
                                     const std::string& json) {
  std::string chunk = json;
  chunk.resize((chunk.size() + 3) / 4 * 4, ' ');  // chunks start on 4-byte boundaries
  const std::size_t binStart = layout.jsonOffset + layout.jsonLength;
  const std::size_t binBytes = layout.binLength > 0 ? 8 + layout.binLength : 0;
  std::vector<std::uint8_t> out;
  out.reserve(20 + chunk.size() + binBytes);
  const auto u32 = [&](std::uint64_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
  };
  u32(kGlbMagic);
  u32(2);
  u32(20 + chunk.size() + binBytes);
  u32(chunk.size());
  u32(kChunkJson);
  out.insert(out.end(), chunk.begin(), chunk.end());
  out.insert(out.end(), bytes + binStart, bytes + binStart + binBytes);
  return out;
}

}  // namespace facet::gltf
