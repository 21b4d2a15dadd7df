// SPDX-License-Identifier: MIT
// What every part of the glTF conversion shares: the model tinygltf parsed, the file's name for
// messages, the options and limits, the result being built and the work counters. The parts
// (accessors, node_tree, materials, primitives, lights_cameras) each hold one; gltf_loader.cpp
// makes it and runs the parts in order.
#pragma once

#include <cstddef>
#include <string>

#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "gltf/load_work.hpp"
#include "gltf/tinygltf_config.hpp"

namespace facet::gltf {

namespace tg = tinygltf;

// A glTF field as a JSON path: at("nodes", 3) is "nodes[3]", at("nodes[3]", "mesh")
// "nodes[3].mesh".
inline std::string at(const std::string& prefix, const std::string& key) {
  return prefix + "." + key;
}
inline std::string at(const std::string& prefix, std::size_t index) {
  return prefix + "[" + std::to_string(index) + "]";
}

struct ConvertContext {
  const tg::Model& model;
  const std::string& source;
  const GltfOptions& options;
  GltfModel& out;
  LoadWork& work;
};

// The base of each part: the context's members by their short names, and the two ways out:
// fail() throws InputError naming a glTF field, warn() adds a note to the result.
class ConvertPart {
 protected:
  explicit ConvertPart(const ConvertContext& context)
      : model_(context.model),
        source_(context.source),
        options_(context.options),
        out_(context.out),
        work_(context.work) {}

  [[noreturn]] void fail(const std::string& field, const std::string& value,
                         const std::string& why) const {
    throw InputError(source_, field, value, why);
  }
  void warn(const std::string& text) const { out_.warnings.push_back(source_ + ": " + text); }

  const tg::Model& model_;
  const std::string& source_;
  const GltfOptions& options_;
  GltfModel& out_;
  LoadWork& work_;
};

}  // namespace facet::gltf
