// SPDX-License-Identifier: MIT
// The validation rules' tables (docs/GLTF.md, "Validation rules") that the precheck reads the
// JSON by: which members and arrays hold integers, what kind of object each member or element
// is, where each known extension may appear, the accessor types, and the extensions a file may
// require.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facet::gltf::precheck {

// Members whose schema type is an integer (glTF 2.0's core and the extensions Facet reads): a
// number written 1.0 is read as 1 (JSON has one number type, and the validator accepts it),
// a fraction is refused naming the field.
bool isIntegerMember(std::string_view key);

// Arrays of indices.
bool isIntegerArray(std::string_view key);

// Where an object sits in the document, as far as the checks below need to know.
enum class Kind {
  Root,
  Node,
  Material,
  PbrMetallicRoughness,
  TextureInfo,
  Mesh,
  Primitive,
  Texture,
  Buffer,
  BufferView,
  IndexMap,           // attributes and morph targets: every member an accessor index
  MaterialExtension,  // a KHR_materials_* object on a material: its "...Texture" are textureInfos
  Other,
};

// The kind of an entry of a top-level array, of an object's member, of an element of an
// object's array member.
Kind entryKind(std::string_view topLevelArray);
Kind memberKind(Kind owner, std::string_view key);
Kind elementKind(Kind owner, std::string_view key);

// The objects an extension Facet knows of may extend (its specification's "extends"); an
// extension object elsewhere is the validator's UNEXPECTED_EXTENSION_OBJECT. Nothing for an
// extension Facet does not know.
std::optional<std::vector<Kind>> extensionPlaces(std::string_view name);
// The kind of the object of extension `name` itself, where it is in its place on `owner`.
Kind extensionKind(std::string_view name, Kind owner);

// The accessor types glTF defines.
bool isAccessorType(const std::string& type);

// Whether Facet implements extension `name`, so that a file may require it.
bool isSupportedRequiredExtension(const std::string& name);
// Why a required extension that Facet lacks matters, for the ones real files require most.
std::string unsupportedExtensionReason(const std::string& name);

}  // namespace facet::gltf::precheck
