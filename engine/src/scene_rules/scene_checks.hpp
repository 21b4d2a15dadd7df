// The rules of SHADING_MODEL.md, one checker per scene part, shared by validateScene() and the
// JSON loader. The loader checks a part as soon as it has read it, so that an error names the
// field the user wrote (a named material is reported as "materials.red.diffuse", not as the
// object that uses it); validateScene() runs all of them again over the finished scene.
// Every checker throws facet::InputError(source, prefix + "." + field, value, why).
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "facet/scene.hpp"

namespace facet::detail {

// Shortest round-trip text for numbers and vectors, as quoted in messages: "0.1", "[1, 0, 0]".
std::string numberText(double value);
// A float as the shortest text that reads back to it ("0.05", not "0.05000000074505806").
std::string numberText(float value);
std::string vectorText(const float* values, int count);
std::string vectorText(const glm::vec3& v);
std::string vectorText(const glm::vec4& v);

// Colours: every component finite and in [0, 1].
void checkColor(const glm::vec4& color, const std::string& source, const std::string& field);
void checkMaterial(const Material& material, const std::string& source, const std::string& prefix);
// The procedural shape's parameters (segments, radius, ...); nothing for ShapeKind::Mesh.
void checkShape(const Shape& shape, const std::string& source, const std::string& prefix);
// Finite, and the linear part invertible without mirroring (determinant > 0), so that normals
// (inverse transpose) stay finite and counter-clockwise stays front-facing.
void checkModelMatrix(const glm::mat4& model, const std::string& source, const std::string& field);
void checkCamera(const Camera& camera, const std::string& source, const std::string& prefix);
// The same, naming each field by `fieldOf(key)`: for a camera whose fields were written in
// different places (a job file's layers).
using FieldOf = std::function<std::string(std::string_view key)>;
void checkCamera(const Camera& camera, const std::string& source, const FieldOf& fieldOf);
// validateScene, except that a mesh for which `knownValid(mesh)` is true is not read again: its
// vertex data passed these rules before, and a mesh is immutable once made (the renderer's
// MeshValidator). Every other rule is checked, in validateScene's order and with its messages.
using MeshKnownValid = std::function<bool(const Mesh* mesh)>;
void validateScene(const Scene& scene, const std::string& source, const MeshKnownValid& knownValid);
// `objectCount` bounds the node index of a Node attachment.
void checkLight(const Light& light, std::size_t objectCount, const std::string& source,
                const std::string& prefix);

}  // namespace facet::detail
