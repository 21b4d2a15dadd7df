// SPDX-License-Identifier: MIT
#include "vk/keep_loaded.hpp"

#if defined(FACET_SANITIZER_BUILD)
#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>
#endif

namespace facet::vk {

void keepLoadedLibrariesForLeakChecks() {
#if defined(FACET_SANITIZER_BUILD)
  std::vector<std::string> names;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        if (info->dlpi_name != nullptr && info->dlpi_name[0] == '/')
          static_cast<std::vector<std::string>*>(data)->emplace_back(info->dlpi_name);
        return 0;
      },
      &names);
  // RTLD_NOLOAD: only what is already loaded; RTLD_NODELETE: never unmapped by a dlclose. The
  // handle is kept on purpose (one more reference, never closed).
  for (const std::string& name : names)
    dlopen(name.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

}  // namespace facet::vk
