// SPDX-License-Identifier: MIT
#include <algorithm>

#include "gltf/precheck_checker.hpp"

namespace facet::gltf::precheck {

void Checker::checkAsset(const Json& root) const {
  const Json* asset = find(root, "asset");
  if (!asset) throw InputError(source_, "asset", "(missing)", "a glTF needs its \"asset\"");
  if (!asset->is_object()) fail("asset", *asset, "expected a JSON object {...}");
  const Json* version = find(*asset, "version");
  if (!version) {
    throw InputError(source_, "asset.version", "(missing)", "a glTF needs its version (2.0)");
  }
  if (!version->is_string() || version->get_ref<const std::string&>().rfind("2.", 0) != 0) {
    fail("asset.version", *version, "only glTF 2.x is supported");
  }
  if (const Json* minimum = find(*asset, "minVersion")) {
    if (!minimum->is_string() || minimum->get_ref<const std::string&>() != "2.0")
      fail("asset.minVersion", *minimum,
           "this reader implements glTF 2.0 (a file that needs a later version is refused)");
  }
}

void Checker::checkRequiredExtensions(const Json& root) const {
  const Json* required = find(root, "extensionsRequired");
  if (!required) return;
  requireArray(*required, "extensionsRequired");
  for (std::size_t i = 0; i < required->size(); ++i) {
    const Json& name = (*required)[i];
    const std::string field = at("extensionsRequired", i);
    if (!name.is_string()) fail(field, name, "expected an extension name");
    const std::string& text = name.get_ref<const std::string&>();
    if (!isSupportedRequiredExtension(text)) fail(field, name, unsupportedExtensionReason(text));
  }
}

void Checker::checkMesh(const Json& mesh, const std::string& prefix) {
  const Json* primitives = find(mesh, "primitives");
  const std::string field = at(prefix, "primitives");
  if (!primitives) throw InputError(source_, field, "(missing)", "a mesh needs primitives");
  requireArray(*primitives, field);
  for (std::size_t p = 0; p < primitives->size(); ++p) {
    const Json& primitive = (*primitives)[p];
    const std::string pre = at(field, p);
    if (!primitive.is_object()) fail(pre, primitive, "expected a JSON object {...}");
    const Json* attributes = find(primitive, "attributes");
    if (!attributes || !attributes->is_object()) {
      throw InputError(source_, at(pre, "attributes"),
                       attributes ? quoted(*attributes) : "(missing)",
                       "a primitive needs its attributes {\"POSITION\": ...}");
    }
    for (const auto& [name, accessor] : attributes->items()) {
      const std::string attributeField = at(at(pre, "attributes"), name);
      index(accessor, attributeField, "accessors");
      readBy_.try_emplace(accessor.get<std::size_t>(), attributeField);
    }
    if (const Json* v = find(primitive, "indices")) {
      index(*v, at(pre, "indices"), "accessors");
      readBy_.try_emplace(v->get<std::size_t>(), at(pre, "indices"));
      readAsIndices_.insert(v->get<std::size_t>());
    }
    indexIfPresent(primitive, "material", pre, "materials");
    if (const Json* v = find(primitive, "mode")) {
      if (unsignedInteger(*v, at(pre, "mode")) > 6)
        fail(at(pre, "mode"), *v, "not a glTF primitive mode (0 to 6)");
    }
    if (const Json* targets = find(primitive, "targets")) {
      requireArray(*targets, at(pre, "targets"));
      for (std::size_t t = 0; t < targets->size(); ++t) {
        const std::string targetField = at(at(pre, "targets"), t);
        const Json& target = (*targets)[t];
        if (!target.is_object()) fail(targetField, target, "expected a JSON object {...}");
        for (const auto& [name, accessor] : target.items()) {
          index(accessor, at(targetField, name), "accessors");
          if (!attributes->contains(name)) noBase_.push_back(at(targetField, name));
        }
      }
    }
  }
}

// A textureInfo: its texture must exist.
void Checker::checkTextureInfo(const Json& object, const char* key,
                               const std::string& prefix) const {
  const Json* info = find(object, key);
  if (!info) return;
  const std::string field = at(prefix, key);
  if (!info->is_object()) fail(field, *info, "expected a JSON object {...}");
  const Json* texture = find(*info, "index");
  if (!texture) missing(at(field, "index"));
  index(*texture, at(field, "index"), "textures");
}

void Checker::checkMaterial(const Json& material, const std::string& prefix) const {
  if (const Json* pbr = find(material, "pbrMetallicRoughness")) {
    const std::string field = at(prefix, "pbrMetallicRoughness");
    checkTextureInfo(*pbr, "baseColorTexture", field);
    checkTextureInfo(*pbr, "metallicRoughnessTexture", field);
  }
  for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"})
    checkTextureInfo(material, key, prefix);
}

void Checker::checkTexture(const Json& texture, const std::string& prefix) const {
  indexIfPresent(texture, "source", prefix, "images");
  indexIfPresent(texture, "sampler", prefix, "samplers");
  if (const Json* extensions = find(texture, "extensions")) {
    for (const char* name : {"KHR_texture_basisu", "EXT_texture_webp"}) {
      if (const Json* extension = find(*extensions, name))
        indexIfPresent(*extension, "source", at(at(prefix, "extensions"), name), "images");
    }
  }
}

void Checker::checkCamera(const Json& camera, const std::string& prefix) const {
  const Json* type = find(camera, "type");
  if (!type) missing(at(prefix, "type"));
  if (!type->is_string()) return;  // the loader names a type it does not know
  const std::string& name = type->get_ref<const std::string&>();
  if (name != "perspective" && name != "orthographic") return;
  const Json* projection = find(camera, name.c_str());
  const std::string field = at(prefix, name);
  // UNSATISFIED_DEPENDENCY: the type names the member that must be there.
  if (!projection)
    throw InputError(source_, field, "(missing)", "required by type \"" + name + "\"");
  const auto required = name == "perspective"
                            ? std::vector<const char*>{"yfov", "znear"}
                            : std::vector<const char*>{"xmag", "ymag", "zfar", "znear"};
  for (const char* key : required)
    if (!find(*projection, key)) missing(at(field, key));
}

// Skins and animations are not drawn, but tinygltf refuses them without their required
// members, and a broken index is a broken file.
void Checker::checkSkin(const Json& skin, const std::string& prefix) const {
  const Json* joints = find(skin, "joints");
  if (!joints) missing(at(prefix, "joints"));
  requireArray(*joints, at(prefix, "joints"));
  for (std::size_t j = 0; j < joints->size(); ++j)
    index((*joints)[j], at(at(prefix, "joints"), j), "nodes");
  indexIfPresent(skin, "skeleton", prefix, "nodes");
  indexIfPresent(skin, "inverseBindMatrices", prefix, "accessors");
}

void Checker::checkAnimation(const Json& animation, const std::string& prefix) const {
  const Json* samplers = find(animation, "samplers");
  if (!samplers) missing(at(prefix, "samplers"));
  requireArray(*samplers, at(prefix, "samplers"));
  for (std::size_t s = 0; s < samplers->size(); ++s) {
    const std::string field = at(at(prefix, "samplers"), s);
    for (const char* key : {"input", "output"}) {
      const Json* v = find((*samplers)[s], key);
      if (!v) missing(at(field, key));
      index(*v, at(field, key), "accessors");
    }
  }
  const Json* channels = find(animation, "channels");
  if (!channels) missing(at(prefix, "channels"));
  requireArray(*channels, at(prefix, "channels"));
  for (std::size_t c = 0; c < channels->size(); ++c) {
    const std::string field = at(at(prefix, "channels"), c);
    const Json& channel = (*channels)[c];
    const Json* sampler = find(channel, "sampler");
    if (!sampler) missing(at(field, "sampler"));
    index(*sampler, at(field, "sampler"), at(prefix, "samplers"), samplers->size());
    const Json* target = find(channel, "target");
    if (!target) missing(at(field, "target"));
    indexIfPresent(*target, "node", at(field, "target"), "nodes");
    if (!find(*target, "path")) missing(at(at(field, "target"), "path"));
  }
}

void Checker::checkAccessor(Json& accessor, const std::string& prefix, std::size_t self) {
  const Json* view = find(accessor, "bufferView");
  if (view) index(*view, at(prefix, "bufferView"), "bufferViews");
  if (!view && readAsIndices_.count(self)) viewlessIndices_.push_back(self);
  if (const Json* v = find(accessor, "byteOffset")) {
    unsignedInteger(*v, at(prefix, "byteOffset"));
    // UNSATISFIED_DEPENDENCY: an offset into no buffer view (the elements would be zeros).
    if (!view) fail(at(prefix, "byteOffset"), *v, "given without a bufferView to offset into");
  }
  const Json* count = find(accessor, "count");
  if (!count) throw InputError(source_, at(prefix, "count"), "(missing)", "required");
  if (unsignedInteger(*count, at(prefix, "count")) == 0)
    fail(at(prefix, "count"), *count, "must be at least 1");
  const Json* type = find(accessor, "componentType");
  if (!type) throw InputError(source_, at(prefix, "componentType"), "(missing)", "required");
  const std::uint64_t component = unsignedInteger(*type, at(prefix, "componentType"));
  if (component < 5120 || component > 5126 || component == 5124) {
    fail(at(prefix, "componentType"), *type, "not a glTF component type");
  }
  checkAccessorType(accessor, prefix, self);
  if (const Json* sparse = find(accessor, "sparse")) checkSparse(*sparse, at(prefix, "sparse"));
}

// An accessor type glTF does not define is refused where a primitive reads the accessor;
// elsewhere (morph targets, skins, animations, nothing) it is noted and made SCALAR for
// tinygltf, which refuses any file with one.
void Checker::checkAccessorType(Json& accessor, const std::string& prefix, std::size_t self) {
  const Json* type = find(accessor, "type");
  const bool known =
      type && type->is_string() && isAccessorType(type->get_ref<const std::string&>());
  if (known) return;
  const std::string field = at(prefix, "type");
  if (const auto reader = readBy_.find(self); reader != readBy_.end()) {
    throw InputError(source_, field, type ? quoted(*type) : "(missing)",
                     "not a glTF accessor type (SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3, MAT4), "
                     "and " +
                         reader->second + " reads it");
  }
  untyped_.push_back(field + " = " + (type ? quoted(*type) : "(missing)"));
  accessor["type"] = "SCALAR";
  amended_ = true;
}

void Checker::checkSparse(const Json& sparse, const std::string& field) const {
  if (!sparse.is_object()) fail(field, sparse, "expected a JSON object {...}");
  for (const char* key : {"count", "indices", "values"})
    if (!find(sparse, key)) missing(at(field, key));
  for (const char* key : {"indices", "values"}) {
    const Json& part = *find(sparse, key);
    const std::string partField = at(field, key);
    if (!part.is_object()) fail(partField, part, "expected a JSON object {...}");
    const Json* view = find(part, "bufferView");
    if (!view) missing(at(partField, "bufferView"));
    index(*view, at(partField, "bufferView"), "bufferViews");
  }
  if (!find(*find(sparse, "indices"), "componentType"))
    missing(at(at(field, "indices"), "componentType"));
}

void Checker::checkBufferView(const Json& view, const std::string& prefix,
                              const std::vector<std::uint64_t>& bufferLengths) const {
  const Json* buffer = find(view, "buffer");
  if (!buffer) throw InputError(source_, at(prefix, "buffer"), "(missing)", "required");
  index(*buffer, at(prefix, "buffer"), "buffers");
  const std::uint64_t bufferLength = bufferLengths[buffer->get<std::size_t>()];
  std::uint64_t offset = 0;
  if (const Json* v = find(view, "byteOffset"))
    offset = unsignedInteger(*v, at(prefix, "byteOffset"));
  const Json* lengthValue = find(view, "byteLength");
  if (!lengthValue) throw InputError(source_, at(prefix, "byteLength"), "(missing)", "required");
  const std::uint64_t length = unsignedInteger(*lengthValue, at(prefix, "byteLength"));
  if (length == 0) fail(at(prefix, "byteLength"), *lengthValue, "must be at least 1");
  if (offset > bufferLength || length > bufferLength - offset) {
    throw InputError(source_, prefix,
                     "bytes " + std::to_string(offset) + " + " + std::to_string(length),
                     "past the end of buffer " + std::to_string(buffer->get<std::size_t>()) + " (" +
                         std::to_string(bufferLength) + " bytes)");
  }
  if (const Json* v = find(view, "byteStride")) {
    const std::uint64_t stride = unsignedInteger(*v, at(prefix, "byteStride"));
    if (stride < 4 || stride > 252 || stride % 4 != 0)
      fail(at(prefix, "byteStride"), *v, "must be a multiple of 4 in [4, 252]");
  }
}

// tinygltf 2.7 refuses a primitive whose indices have no buffer view ("accessor[0] invalid
// bufferView"), which glTF allows (zeros, but for the sparse elements): they are pointed at a
// one-byte buffer view of a one-byte buffer, added last, which the loader takes away again.
void Checker::viewForViewlessIndices(Json& root) {
  if (viewlessIndices_.empty()) return;
  // Both members first: adding one moves the root's others.
  for (const char* key : {"buffers", "bufferViews"})
    if (!root.contains(key)) root[key] = Json::array();
  Json& buffers = root["buffers"];
  Json& views = root["bufferViews"];
  buffers.push_back({{"byteLength", 1}, {"uri", "data:application/octet-stream;base64,AA=="}});
  views.push_back({{"buffer", buffers.size() - 1}, {"byteLength", 1}});
  Json& accessors = root["accessors"];
  for (std::size_t i : viewlessIndices_) accessors[i]["bufferView"] = views.size() - 1;
  amended_ = true;
}

}  // namespace facet::gltf::precheck
