// SPDX-License-Identifier: MIT
#include <algorithm>

#include "gltf/precheck_checker.hpp"

namespace facet::gltf::precheck {

namespace {

// One warning listing up to eight paths.
std::string listed(const std::vector<std::string>& paths) {
  std::string text;
  for (std::size_t i = 0; i < paths.size() && i < 8; ++i) text += (i ? ", " : "") + paths[i];
  if (paths.size() > 8) text += " and " + std::to_string(paths.size() - 8) + " more";
  return text;
}

}  // namespace

// True when `root` was amended for tinygltf (docs/GLTF.md, "Validation rules").
bool Checker::check(Json& root) {
  if (!root.is_object()) fail("(document)", root, "a glTF is one JSON object");
  checkAsset(root);
  checkRequiredExtensions(root);
  declaredExtensions(root);
  walk(root, Path{}, Kind::Root);
  for (const char* key :
       {"accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials",
        "meshes", "nodes", "samplers", "scenes", "skins", "textures"}) {
    counts_[key] = arrayOf(root, key).size();
  }
  lightCount_ = lights(root).size();

  // From the top of the reference chain down, so that a broken file is reported where its
  // first broken reference is: scene -> nodes -> meshes -> accessors -> views -> buffers.
  if (const Json* scene = find(root, "scene")) index(*scene, "scene", "scenes");
  const Json& scenes = arrayOf(root, "scenes");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string prefix = at("scenes", i);
    if (const Json* nodes = find(scenes[i], "nodes")) {
      requireArray(*nodes, at(prefix, "nodes"));
      for (std::size_t n = 0; n < nodes->size(); ++n)
        index((*nodes)[n], at(at(prefix, "nodes"), n), "nodes");
    }
  }
  const Json& nodes = arrayOf(root, "nodes");
  for (std::size_t i = 0; i < nodes.size(); ++i) checkNode(nodes[i], at("nodes", i));
  checkNodeTrees(nodes, scenes);
  const Json& meshes = arrayOf(root, "meshes");
  for (std::size_t i = 0; i < meshes.size(); ++i) checkMesh(meshes[i], at("meshes", i));
  const Json& materials = arrayOf(root, "materials");
  for (std::size_t i = 0; i < materials.size(); ++i)
    checkMaterial(materials[i], at("materials", i));
  const Json& textures = arrayOf(root, "textures");
  for (std::size_t i = 0; i < textures.size(); ++i) checkTexture(textures[i], at("textures", i));
  const Json& cameras = arrayOf(root, "cameras");
  for (std::size_t i = 0; i < cameras.size(); ++i) checkCamera(cameras[i], at("cameras", i));
  const Json& lightList = lights(root);
  for (std::size_t i = 0; i < lightList.size(); ++i) {
    const std::string prefix = at("extensions.KHR_lights_punctual.lights", i);
    const Json* type = find(lightList[i], "type");
    if (!type) missing(at(prefix, "type"));
    // UNDEFINED_PROPERTY: tinygltf's own refusal ("Spot light description not found.") named
    // no light.
    if (*type == "spot" && !find(lightList[i], "spot"))
      throw InputError(source_, at(prefix, "spot"), "(missing)", "required by type \"spot\"");
  }
  const Json& skins = arrayOf(root, "skins");
  for (std::size_t i = 0; i < skins.size(); ++i) checkSkin(skins[i], at("skins", i));
  const Json& animations = arrayOf(root, "animations");
  for (std::size_t i = 0; i < animations.size(); ++i)
    checkAnimation(animations[i], at("animations", i));
  Json& accessors = mutableArray(root, "accessors");
  for (std::size_t i = 0; i < accessors.size(); ++i)
    checkAccessor(accessors[i], at("accessors", i), i);
  const Json& images = arrayOf(root, "images");
  for (std::size_t i = 0; i < images.size(); ++i) checkImage(images[i], at("images", i));
  Json& buffers = mutableArray(root, "buffers");
  const Json& views = arrayOf(root, "bufferViews");
  std::vector<char> used(buffers.size(), 0);
  for (const Json& view : views) {
    const Json* buffer = find(view, "buffer");
    if (buffer && buffer->is_number_unsigned() && buffer->get<std::uint64_t>() < used.size())
      used[buffer->get<std::size_t>()] = 1;
  }
  std::vector<std::uint64_t> bufferLengths;
  for (std::size_t i = 0; i < buffers.size(); ++i)
    bufferLengths.push_back(checkBuffer(buffers[i], at("buffers", i), i, used[i] != 0));
  for (std::size_t i = 0; i < views.size(); ++i)
    checkBufferView(views[i], at("bufferViews", i), bufferLengths);
  viewForViewlessIndices(root);
  report();
  return amended_;
}

void Checker::declaredExtensions(const Json& root) {
  const Json* used = find(root, "extensionsUsed");
  if (!used) return;
  requireArray(*used, "extensionsUsed");
  for (const Json& name : *used)
    if (name.is_string()) declared_.insert(name.get<std::string>());
}

// Every value outside "extras" and outside extensions Facet does not know, once: integers
// written as 1.0 are made integers, empty arrays and objects that need members are noted
// (EMPTY_ENTITY), and so are extension objects where their specification puts none.
void Checker::walk(Json& value, const Path& path, Kind kind) {
  if (!value.is_object()) return;
  if (value.empty() && kind == Kind::IndexMap) empty_.push_back(path.text());
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string& key = it.key();
    Json& member = it.value();
    const Path child{&path, key, 0};
    if (key == "extras") continue;
    if (key == "extensions") {
      walkExtensions(member, child, kind);
    } else if (member.is_number()) {
      if (kind == Kind::IndexMap || isIntegerMember(key)) integer(member, child);
    } else if (member.is_array()) {
      if (member.empty()) empty_.push_back(child.text());
      const Kind elements = elementKind(kind, key);
      const bool integers = isIntegerArray(key);
      for (std::size_t i = 0; i < member.size(); ++i) {
        const Path element{&child, {}, i};
        if (integers && member[i].is_number())
          integer(member[i], element);
        else
          walk(member[i], element, elements);
      }
    } else if (member.is_object()) {
      walk(member, child, memberKind(kind, key));
    }
  }
}

void Checker::walkExtensions(Json& extensions, const Path& path, Kind owner) {
  if (!extensions.is_object()) return;
  if (extensions.empty()) empty_.push_back(path.text());
  for (auto it = extensions.begin(); it != extensions.end(); ++it) {
    const std::string& name = it.key();
    const Path child{&path, name, 0};
    if (!declared_.count(name)) undeclared_.push_back(child.text());
    const auto places = extensionPlaces(name);
    if (!places) continue;  // an extension Facet does not know: its members are its own
    const bool placed = std::find(places->begin(), places->end(), owner) != places->end();
    if (!placed) misplaced_.push_back(child.text());
    walk(it.value(), child, placed ? extensionKind(name, owner) : Kind::Other);
  }
}

void Checker::integer(Json& value, const Path& path) {
  if (value.is_number_integer()) return;
  const double x = value.get<double>();
  // Past 2^53 a double is no exact integer: the field's own check refuses it.
  if (!std::isfinite(x) || std::abs(x) > 9007199254740992.0) return;
  if (x != std::floor(x)) fail(path.text(), value, "expected an integer");
  if (x < 0.0)
    value = static_cast<std::int64_t>(x);
  else
    value = static_cast<std::uint64_t>(x);
  amended_ = true;
}

void Checker::report() {
  if (!empty_.empty())
    warnings_.push_back(source_ + ": empty (glTF requires members; ignored): " + listed(empty_));
  if (!misplaced_.empty())
    warnings_.push_back(source_ +
                        ": extensions where their specification defines none (ignored there): " +
                        listed(misplaced_));
  if (!undeclared_.empty())
    warnings_.push_back(source_ +
                        ": extensions not declared in extensionsUsed: " + listed(undeclared_));
  if (!untyped_.empty())
    warnings_.push_back(
        source_ +
        ": accessors without a glTF type that no primitive reads (ignored): " + listed(untyped_));
  if (!noBase_.empty())
    warnings_.push_back(source_ +
                        ": morph target attributes without a base attribute in their primitive "
                        "(morph targets are ignored): " +
                        listed(noBase_));
  if (!unusedBuffers_.empty())
    warnings_.push_back(source_ + ": buffers without a uri that no buffer view uses (ignored): " +
                        listed(unusedBuffers_));
  if (!matrixAndTrs_.empty())
    warnings_.push_back(source_ +
                        ": nodes with both a matrix and translation, rotation or scale (glTF "
                        "allows one or the other; the matrix is used): " +
                        listed(matrixAndTrs_));
  if (!nonTrsMatrix_.empty())
    warnings_.push_back(source_ +
                        ": node matrices that are not a translation, rotation and scale (glTF "
                        "requires one; drawn as the matrix gives it): " +
                        listed(nonTrsMatrix_));
  if (!nonUnitRotation_.empty())
    warnings_.push_back(source_ +
                        ": node rotations that are not unit quaternions (glTF requires one; "
                        "normalised): " +
                        listed(nonUnitRotation_));
  for (const std::string& text : notes_) warnings_.push_back(source_ + ": " + text);
}

}  // namespace facet::gltf::precheck
