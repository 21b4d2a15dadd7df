// SPDX-License-Identifier: MIT
// Finding and loading the image module (libfacet_image_io.so, engine/image_io_module/), once per
// process: on first use, or on a background thread started by preloadImageIo() (facet/image.hpp).
#pragma once

#include "image_io_module.hpp"

namespace facet {

// The loaded module's table. Blocks until it is loaded; throws std::runtime_error naming every
// place tried when no usable module is found.
const image_module::Table& imageModule();

}  // namespace facet
