#include "gltf/file_guard.hpp"

#include <fstream>
#include <system_error>

#include "facet/errors.hpp"
#include "gltf/uri_rules.hpp"

namespace facet::gltf {

namespace fs = std::filesystem;

namespace {

fs::path canonicalOrEmpty(const fs::path& path) {
  std::error_code error;
  fs::path resolved = fs::weakly_canonical(fs::absolute(path, error), error);
  return error ? fs::path() : resolved;
}

bool startsWithPath(const fs::path& path, const fs::path& root) {
  auto p = path.begin();
  for (auto r = root.begin(); r != root.end(); ++r, ++p) {
    if (r->empty()) continue;  // a trailing separator
    if (p == path.end() || *p != *r) return false;
  }
  return true;
}

}  // namespace

FileGuard::FileGuard(std::string source, const fs::path& baseDir, const GltfOptions& options)
    : source_(std::move(source)), limits_(options.limits) {
  if (!baseDir.empty()) {
    baseDir_ = canonicalOrEmpty(baseDir);
    baseDirText_ = baseDir_.string();
    while (baseDirText_.size() > 1 && baseDirText_.back() == '/') baseDirText_.pop_back();
    const fs::path root = canonicalOrEmpty(options.root.value_or(baseDir));
    if (!root.empty()) roots_.push_back(root);
    for (const fs::path& extra : options.allowedRoots) {
      const fs::path allowed = canonicalOrEmpty(extra);
      if (allowed.empty()) continue;
      roots_.push_back(allowed);
      allowedRoots_.push_back(allowed);
    }
  }
}

tinygltf::FsCallbacks FileGuard::callbacks() {
  tinygltf::FsCallbacks callbacks{};
  callbacks.FileExists = &FileGuard::fileExists;
  callbacks.ExpandFilePath = &FileGuard::expandFilePath;
  callbacks.ReadWholeFile = &FileGuard::readWholeFile;
  callbacks.WriteWholeFile = &FileGuard::writeWholeFile;
  callbacks.user_data = this;
  return callbacks;
}

void FileGuard::refuse(const std::string& path, const std::string& why) {
  if (refusal_.empty()) {
    refusedPath_ = path;
    refusal_ = why;
  }
}

bool FileGuard::insideAllowedRoot(const fs::path& resolved) const {
  for (const fs::path& root : roots_) {
    if (startsWithPath(resolved, root)) return true;
  }
  return false;
}

fs::path FileGuard::resolve(const std::string& relative, std::string& why) const {
  if (const auto problem = uriProblem(relative, allowsParentSegments())) {
    why = *problem;
    return {};
  }
  const fs::path resolved = canonicalOrEmpty(baseDir_ / relative);
  if (resolved.empty() || !insideAllowedRoot(resolved)) {
    why = "resolves outside the model's folder" +
          std::string(allowedRoots_.empty() ? "" : " and every allowed root") +
          " (symbolic links are followed before the check)";
    return {};
  }
  return resolved;
}

fs::path FileGuard::admit(const std::string& joined) {
  if (baseDirText_.empty()) {
    refuse(joined, "external files are not read for a glTF given in memory");
    return {};
  }
  const std::string prefix = baseDirText_ == "/" ? "/" : baseDirText_ + "/";
  // tinygltf also tries the current directory ("./uri"); only the model's folder counts.
  if (joined.compare(0, prefix.size(), prefix) != 0) return {};
  const std::string relative = joined.substr(prefix.size());
  std::string why;
  const fs::path resolved = resolve(relative, why);
  if (resolved.empty()) refuse(relative, why);
  return resolved;
}

bool FileGuard::readCapped(const fs::path& resolved, std::vector<unsigned char>& out,
                           std::string& why) {
  std::error_code error;
  const std::uintmax_t size = fs::file_size(resolved, error);
  if (error || !fs::is_regular_file(resolved, error)) {
    why = "not a readable file";
    return false;
  }
  if (size > limits_.maxFileBytes || bytesRead_ + size > limits_.maxTotalBufferBytes) {
    why = std::to_string(size) + " bytes is over the limit (" +
          std::to_string(limits_.maxFileBytes) + " bytes a file, " +
          std::to_string(limits_.maxTotalBufferBytes) + " in all)";
    return false;
  }
  std::ifstream in(resolved, std::ios::binary);
  if (!in) {
    why = "cannot be opened for reading";
    return false;
  }
  out.resize(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) {
    why = "read error (the file changed while it was read?)";
    return false;
  }
  bytesRead_ += size;
  return true;
}

bool FileGuard::readImageFile(const std::string& decodedUri, std::vector<unsigned char>& out,
                              std::string& why) {
  if (baseDirText_.empty()) {
    why = "external files are not read for a glTF given in memory";
    return false;
  }
  const fs::path resolved = resolve(decodedUri, why);
  return !resolved.empty() && readCapped(resolved, out, why);
}

bool FileGuard::fileExists(const std::string& path, void* self) {
  auto* guard = static_cast<FileGuard*>(self);
  const fs::path resolved = guard->admit(path);
  if (resolved.empty()) return false;
  std::error_code error;
  return fs::is_regular_file(resolved, error);
}

std::string FileGuard::expandFilePath(const std::string& path, void*) {
  return path;  // no "~" or environment expansion: the path is taken as written
}

bool FileGuard::readWholeFile(std::vector<unsigned char>* out, std::string* err,
                              const std::string& path, void* self) {
  auto* guard = static_cast<FileGuard*>(self);
  const fs::path resolved = guard->admit(path);
  if (resolved.empty()) {
    if (err) *err = guard->refusal_;
    return false;
  }
  std::string why;
  if (!guard->readCapped(resolved, *out, why)) {
    // Over a limit is a refusal (its message is the error); an unreadable file is tinygltf's.
    if (why.find("over the limit") != std::string::npos) guard->refuse(path, why);
    if (err) *err = why;
    return false;
  }
  return true;
}

bool FileGuard::writeWholeFile(std::string* err, const std::string&,
                               const std::vector<unsigned char>&, void*) {
  if (err) *err = "Facet never writes files while loading a glTF";
  return false;
}

std::vector<std::uint8_t> readFileCapped(const fs::path& path, std::uint64_t maxBytes,
                                         const std::string& source) {
  std::error_code error;
  const auto status = fs::status(path, error);
  if (error || !fs::exists(status)) throw InputError(source, "file", source, "no such file");
  if (fs::is_directory(status)) {
    throw InputError(source, "file", source, "is a directory, not a glTF file");
  }
  const std::uintmax_t size = fs::file_size(path, error);
  if (!error && size > maxBytes) {
    throw InputError(source, "file", std::to_string(size) + " bytes",
                     "too large for a glTF file (limit " + std::to_string(maxBytes) + " bytes)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(source, "file", source, "cannot be opened for reading");
  std::vector<std::uint8_t> bytes;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    bytes.insert(bytes.end(), chunk, chunk + in.gcount());
    if (bytes.size() > maxBytes) {
      throw InputError(source, "file", source, "too large for a glTF file");
    }
  }
  if (in.bad()) throw InputError(source, "file", source, "read error");
  return bytes;
}

}  // namespace facet::gltf
