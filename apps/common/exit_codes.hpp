// SPDX-License-Identifier: MIT
// The exit status of every Facet tool, and the one error ladder of their main()s: what each
// status means is the same in facet, facet_batch, facet_view, facet_study and facet_bench (the
// table is in README.md, "Exit status"; each tool's --help points there).
#pragma once

#include <cstdio>
#include <exception>
#include <new>
#include <stdexcept>

#include "facet/errors.hpp"

namespace facet::cli {

enum ExitCode : int {
  kExitOk = 0,              // done
  kExitFailure = 1,         // a Vulkan or device failure (no driver or device, a failed call, a
                            // lost device, a validation message), or another failure while
                            // running (an image that could not be written)
  kExitBadInput = 2,        // bad flag, scene, model, job file or script; nothing was done
  kExitPartialFailure = 3,  // some of the work failed (each part reported), the rest is done
  kExitNoDisplay = 4,       // no display, or the window system refused a window
  kExitOutOfMemory = 5,     // the process ran out of host memory
  // 128 + N: stopped by signal N (facet_batch, after writing what was in flight)
};

// The window system gave no display or window (facet_view); exit kExitNoDisplay.
class WindowSystemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs `body` (which returns an exit status) and turns what it throws into a message on stderr,
// prefixed by the tool's name, and the status that means it.
template <typename Body>
int runMain(const char* tool, Body&& body) noexcept {
  try {
    try {
      return body();
    } catch (const InputError& e) {
      std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
      return kExitBadInput;
    } catch (const WindowSystemError& e) {
      std::fprintf(stderr, "%s: window error: %s\n", tool, e.what());
      return kExitNoDisplay;
    } catch (const DeviceError& e) {
      std::fprintf(stderr, "%s: device error: %s\n", tool, e.what());
      return kExitFailure;
    } catch (const VulkanError& e) {
      std::fprintf(stderr, "%s: Vulkan error: %s\n", tool, e.what());
      return kExitFailure;
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "%s: error: out of memory (the host's memory is exhausted)\n", tool);
      return kExitOutOfMemory;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: error: %s\n", tool, e.what());
      return kExitFailure;
    }
  } catch (...) {  // the printing itself failed, or something not derived from std::exception
    std::fputs("error: unexpected failure\n", stderr);
    return kExitFailure;
  }
}

}  // namespace facet::cli
