// SPDX-License-Identifier: MIT
// Sanitizer builds only: keeps every shared library loaded so far (the Vulkan driver, its LLVM,
// the layers the loader opened) mapped until the process exits. The Vulkan loader dlclose()s them
// at vkDestroyInstance; LeakSanitizer then can no longer scan their globals nor name their frames,
// and reports what they still hold as leaks of "<unknown module>". Pinned, their leaks are named
// by library and can be suppressed one by one (tests/lsan.supp). Other builds: does nothing.
#pragma once

namespace facet::vk {

void keepLoadedLibrariesForLeakChecks();

}  // namespace facet::vk
