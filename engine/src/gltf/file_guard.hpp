// Every file a glTF makes Facet read goes through FileGuard: tinygltf's file-system callbacks
// are pointed at it, and the loader reads image files through readImageFile, so that an external
// buffer or image is opened only when its URI obeys uri_rules and its real path (symbolic links
// resolved) lies inside an allowed root, and only up to the size limits. Nothing is ever written.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "facet/gltf.hpp"
#include "gltf/tinygltf_config.hpp"

namespace facet::gltf {

class FileGuard {
 public:
  // `baseDir`: where relative URIs resolve (empty: no external file may be read).
  FileGuard(std::string source, const std::filesystem::path& baseDir, const GltfOptions& options);

  // The folder tinygltf joins URIs to (the text it prefixes to each decoded URI).
  const std::string& baseDirText() const { return baseDirText_; }
  bool allowsParentSegments() const { return !allowedRoots_.empty(); }
  tinygltf::FsCallbacks callbacks();

  // An image file named by a percent-decoded relative URI, under the same rules and limits as the
  // buffers (its bytes count towards maxTotalBufferBytes). False, with the reason in `why`,
  // when it may not or cannot be read.
  bool readImageFile(const std::string& decodedUri, std::vector<unsigned char>& out,
                     std::string& why);

  // The first path refused and why (empty when nothing was refused).
  const std::string& refusedPath() const { return refusedPath_; }
  const std::string& refusal() const { return refusal_; }

 private:
  // The resolved path of a file tinygltf asks for, or empty (and the refusal recorded).
  std::filesystem::path admit(const std::string& joined);
  // The resolved path of a relative URI, or empty with the reason in `why`.
  std::filesystem::path resolve(const std::string& relative, std::string& why) const;
  // Reads a resolved file within the size limits; false with the reason in `why`.
  bool readCapped(const std::filesystem::path& resolved, std::vector<unsigned char>& out,
                  std::string& why);
  void refuse(const std::string& path, const std::string& why);
  bool insideAllowedRoot(const std::filesystem::path& resolved) const;

  static bool fileExists(const std::string& path, void* self);
  static std::string expandFilePath(const std::string& path, void* self);
  static bool readWholeFile(std::vector<unsigned char>* out, std::string* err,
                            const std::string& path, void* self);
  static bool writeWholeFile(std::string* err, const std::string& path,
                             const std::vector<unsigned char>& contents, void* self);

  std::string source_;
  std::filesystem::path baseDir_;
  std::string baseDirText_;
  std::vector<std::filesystem::path> roots_;         // canonical
  std::vector<std::filesystem::path> allowedRoots_;  // canonical, the extra ones
  GltfLimits limits_;
  std::uint64_t bytesRead_ = 0;
  std::string refusedPath_;
  std::string refusal_;
};

// The whole file, at most `maxBytes` of it; an InputError naming `source` otherwise.
std::vector<std::uint8_t> readFileCapped(const std::filesystem::path& path, std::uint64_t maxBytes,
                                         const std::string& source);

}  // namespace facet::gltf
