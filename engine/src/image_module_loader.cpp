// SPDX-License-Identifier: MIT
// The image module's place and loading. Where it is looked for, in order:
//   1. $FACET_IMAGE_MODULE, when set (and only there);
//   2. beside the program, then ../lib/facet from it (the build tree; an installed bin/);
//   3. beside the engine library itself, then facet/ and ../facet from it, when the engine is a
//      shared library (a program of its own linked to an installed or packaged libfacet_engine.so);
//   4. the build tree's module (FACET_IMAGE_MODULE_BUILD_PATH);
//   5. where this build installs it (FACET_IMAGE_MODULE_INSTALL_PATH) and where its Debian
//      package puts it (FACET_IMAGE_MODULE_PACKAGE_PATH), for a program linked to a static engine.
#include "image_module_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "facet/image.hpp"

namespace facet {
namespace {

constexpr const char* kModuleName = "libfacet_image_io.so";

std::vector<std::filesystem::path> moduleCandidates() {
  if (const char* chosen = std::getenv("FACET_IMAGE_MODULE"); chosen && *chosen) return {chosen};
  std::vector<std::filesystem::path> paths;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    paths.push_back(exe.parent_path() / kModuleName);
    paths.push_back(exe.parent_path().parent_path() / "lib" / "facet" / kModuleName);
  }
  // The engine as a shared library: its own file, found through one of its functions.
  Dl_info info{};
  if (::dladdr(reinterpret_cast<const void*>(&moduleCandidates), &info) != 0 &&
      info.dli_fname != nullptr) {
    const std::filesystem::path library = std::filesystem::absolute(info.dli_fname, error);
    if (!error && library != exe) {
      paths.push_back(library.parent_path() / kModuleName);
      paths.push_back(library.parent_path() / "facet" / kModuleName);
      paths.push_back(library.parent_path().parent_path() / "facet" / kModuleName);
    }
  }
#ifdef FACET_IMAGE_MODULE_BUILD_PATH
  paths.emplace_back(FACET_IMAGE_MODULE_BUILD_PATH);
#endif
  // A program of its own, linked to an installed engine: the module where Facet was installed.
#ifdef FACET_IMAGE_MODULE_INSTALL_PATH
  paths.emplace_back(FACET_IMAGE_MODULE_INSTALL_PATH);
#endif
#ifdef FACET_IMAGE_MODULE_PACKAGE_PATH
  paths.emplace_back(FACET_IMAGE_MODULE_PACKAGE_PATH);
#endif
  return paths;
}

struct Module {
  const image_module::Table* table = nullptr;
  std::string why;  // when table is null: what was tried and why each failed
};

Module loadModule() {
  std::string tried;
  for (const std::filesystem::path& path : moduleCandidates()) {
    if (!tried.empty()) tried += "; ";
    std::error_code error;
    if (!std::filesystem::exists(path, error)) {
      tried += path.string() + " (no such file)";
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      tried += path.string() + " (" + (why ? why : "dlopen failed") + ")";
      continue;
    }
    void* symbol = ::dlsym(handle, FACET_IMAGE_MODULE_ENTRY);
    FacetImageModuleEntry entry = nullptr;
    static_assert(sizeof entry == sizeof symbol);
    std::memcpy(&entry, &symbol, sizeof entry);
    const image_module::Table* table = entry ? entry() : nullptr;
    if (table == nullptr || table->version != image_module::kVersion) {
      tried += path.string() + " (not a Facet image module of version " +
               std::to_string(image_module::kVersion) + ")";
      ::dlclose(handle);
      continue;
    }
    return {table, ""};  // never closed: it stays for the life of the process
  }
  return {nullptr, tried};
}

class ModuleLoader {
 public:
  ~ModuleLoader() {
    std::lock_guard lock(mutex_);
    if (thread_.joinable()) thread_.join();
  }

  void startInBackground() {
    std::lock_guard lock(mutex_);
    if (started_) return;
    started_ = true;
    thread_ = std::thread([this] { module(); });
  }

  // Blocks until the module is loaded (here or by the background thread).
  const Module& module() {
    std::call_once(once_, [this] { module_ = loadModule(); });
    return module_;
  }

 private:
  std::mutex mutex_;
  bool started_ = false;
  std::thread thread_;
  std::once_flag once_;
  Module module_;
};

ModuleLoader& loader() {
  static ModuleLoader instance;
  return instance;
}

}  // namespace

const image_module::Table& imageModule() {
  const Module& m = loader().module();
  if (m.table == nullptr)
    throw std::runtime_error(std::string("cannot load Facet's image module ") + kModuleName +
                             ", which reads and writes every image file; it belongs beside the "
                             "program, in ../lib/facet from it or in Facet's installed lib/facet "
                             "(FACET_IMAGE_MODULE names another); tried: " +
                             m.why);
  return *m.table;
}

void preloadImageIo() {
  loader().startInBackground();
}

}  // namespace facet
