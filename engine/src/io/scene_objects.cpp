// SPDX-License-Identifier: MIT
#include <memory>
#include <tuple>

#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

#include "facet/limits.hpp"
#include "io/scene_reader.hpp"
#include "scene_rules/scene_checks.hpp"

namespace facet::io {

namespace {

const Words kObjectKeys = {"name",      "shape",     "material", "back_material", "method", "cull",
                           "two_sided", "translate", "rotate",   "scale",         "matrix"};

// The parameters each shape takes in the file; used both to read them and to tell a user who
// wrote "segments" on a cube which parameters a cube has.
struct ShapeSyntax {
  std::string_view name;
  ShapeKind kind;
  Words parameters;
};
const ShapeSyntax kShapes[] = {
    {"sphere", ShapeKind::Sphere, {"segments", "rings", "radius"}},
    {"plane", ShapeKind::Plane, {"size", "divisions"}},
    {"cube", ShapeKind::Cube, {"size"}},
    {"torus",
     ShapeKind::Torus,
     {"major_radius", "minor_radius", "major_segments", "minor_segments"}},
    {"teapot", ShapeKind::Teapot, {"level"}},
};
const Words kAllShapeParameters = {
    "segments",     "rings",        "radius",         "size",           "divisions",
    "major_radius", "minor_radius", "major_segments", "minor_segments", "level"};

}  // namespace

Shape SceneReader::shape(const Json& value, const std::string& prefix) const {
  Shape s;
  const ShapeSyntax* syntax = &kShapes[0];
  if (const Json* v = find(value, "shape")) {
    const std::string field = jsonMember(prefix, "shape");
    syntax = nullptr;
    if (v->is_string()) {
      for (const ShapeSyntax& candidate : kShapes) {
        if (v->get_ref<const std::string&>() == candidate.name) syntax = &candidate;
      }
    }
    if (!syntax) fail(field, *v, "expected one of: sphere, plane, cube, torus, teapot");
  }
  s.kind = syntax->kind;
  for (const auto& [key, v] : value.items()) {
    if (!contains(kAllShapeParameters, key)) continue;
    const std::string field = jsonMember(prefix, key);
    if (!contains(syntax->parameters, key)) {
      fail(field, v,
           "not a parameter of shape " + std::string(syntax->name) +
               " (its parameters: " + listWords(syntax->parameters) + ")");
    }
    if (key == "segments")
      s.segments = integer(v, field);
    else if (key == "rings")
      s.rings = integer(v, field);
    else if (key == "radius")
      s.radius = floatNumber(v, field);
    else if (key == "size")
      s.size = floatNumber(v, field);
    else if (key == "divisions")
      s.divisions = integer(v, field);
    else if (key == "major_radius")
      s.majorRadius = floatNumber(v, field);
    else if (key == "minor_radius")
      s.minorRadius = floatNumber(v, field);
    else if (key == "major_segments")
      s.majorSegments = integer(v, field);
    else if (key == "minor_segments")
      s.minorSegments = integer(v, field);
    else if (key == "level")
      s.level = integer(v, field);
  }
  detail::checkShape(s, source(), prefix);
  return s;
}

glm::mat4 SceneReader::transform(const Json& value, const std::string& prefix) const {
  const Json* matrix = find(value, "matrix");
  const Json* translate = find(value, "translate");
  const Json* rotate = find(value, "rotate");
  const Json* scale = find(value, "scale");
  if (matrix) {
    const std::string field = jsonMember(prefix, "matrix");
    if (translate || rotate || scale) {
      fail(field, *matrix, "give either matrix or translate/rotate/scale, not both");
    }
    const std::vector<float> m =
        numbers(*matrix, field, {16}, "16 numbers, column by column (column-major)");
    const glm::mat4 model = glm::make_mat4(m.data());
    detail::checkModelMatrix(model, source(), field);
    return model;
  }
  glm::dvec3 t(0.0), r(0.0), s(1.0);
  if (translate) t = glm::dvec3(vec3(*translate, jsonMember(prefix, "translate")));
  if (rotate) r = glm::dvec3(vec3(*rotate, jsonMember(prefix, "rotate")));
  if (scale) {
    const std::string field = jsonMember(prefix, "scale");
    if (scale->is_number()) {
      s = glm::dvec3(static_cast<double>(floatNumber(*scale, field)));
    } else {
      const std::vector<float> factors =
          numbers(*scale, field, {3}, "a number or 3 numbers [sx, sy, sz]");
      s = glm::dvec3(factors[0], factors[1], factors[2]);
    }
    if (!(s.x > 0.0 && s.y > 0.0 && s.z > 0.0)) {
      fail(field, *scale,
           "every factor must be > 0 (0 flattens the object; a negative factor mirrors it, "
           "which would turn its winding inside out)");
    }
  }
  // Scale, then rotate about X, then Y, then Z (all about the object's origin), then
  // translate: model = T * Rz * Ry * Rx * S.
  glm::dmat4 model = glm::translate(glm::dmat4(1.0), t);
  model = glm::rotate(model, glm::radians(r.z), glm::dvec3(0.0, 0.0, 1.0));
  model = glm::rotate(model, glm::radians(r.y), glm::dvec3(0.0, 1.0, 0.0));
  model = glm::rotate(model, glm::radians(r.x), glm::dvec3(1.0, 0.0, 0.0));
  model = glm::scale(model, s);
  const glm::mat4 result(model);
  detail::checkModelMatrix(result, source(), jsonMember(prefix, scale ? "scale" : "rotate"));
  return result;
}

Object SceneReader::object(const Json& value, const std::string& prefix, std::size_t index) {
  requireObject(value, prefix);
  for (const auto& [key, v] : value.items()) {
    if (!contains(kObjectKeys, key) && !contains(kAllShapeParameters, key)) {
      fail(jsonMember(prefix, key), v,
           "unknown field (allowed here: " + listWords(kObjectKeys) +
               ", and the shape's parameters)");
    }
  }
  Object o;
  if (const Json* v = find(value, "name")) {
    const std::string field = jsonMember(prefix, "name");
    o.name = string(*v, field);
    if (o.name.empty()) fail(field, *v, "an object name must not be empty (omit it instead)");
    if (!objectIndices_.emplace(o.name, index).second) {
      fail(field, *v,
           "another object (objects[" + std::to_string(objectIndices_[o.name]) +
               "]) already has this name");
    }
  }
  o.shape = shape(value, prefix);
  o.model = transform(value, prefix);
  if (const Json* v = find(value, "material")) {
    o.material = materialReference(*v, jsonMember(prefix, "material"));
  }
  if (const Json* v = find(value, "method")) o.method = method(*v, jsonMember(prefix, "method"));
  if (const Json* v = find(value, "cull")) {
    o.cull = keyword<CullMode>(
        *v, jsonMember(prefix, "cull"),
        {{"none", CullMode::None}, {"back", CullMode::Back}, {"front", CullMode::Front}});
  }
  if (const Json* v = find(value, "two_sided"))
    o.twoSided = boolean(*v, jsonMember(prefix, "two_sided"));
  if (const Json* v = find(value, "back_material")) {
    const std::string field = jsonMember(prefix, "back_material");
    if (!o.twoSided) fail(field, *v, "a back material is used only with \"two_sided\": true");
    o.backMaterial = materialReference(*v, field);
  }
  return o;  // its mesh is built by buildMeshes, once every object is read
}

// Objects with equal shapes share one mesh (the renderer uploads a mesh once per address).
// Every distinct shape's mesh is counted against the memory budget of one image before any
// is built. The shapes were checked, so building cannot fail on input.
void SceneReader::buildMeshes(std::vector<Object>& objects) {
  std::map<ShapeKey, std::shared_ptr<const Mesh>> meshes;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto [it, added] = meshes.emplace(shapeKey(objects[i].shape), nullptr);
    if (!added) continue;
    const std::uint64_t bytes = shapeMemoryBytes(objects[i].shape);
    if (meshBytes_ + bytes > kImageMemoryBudget) {
      throw InputError(source(), jsonMember(jsonElement("objects", i), "shape"),
                       toString(objects[i].shape.kind),
                       "its mesh needs about " + mebibytes(bytes) +
                           ", and the scene's meshes before it " + mebibytes(meshBytes_) +
                           "; one image may use at most " + mebibytes(kImageMemoryBudget) +
                           " (docs/LIMITS.md; share a shape, or tessellate less)");
    }
    meshBytes_ += bytes;
  }
  for (Object& object : objects) {
    std::shared_ptr<const Mesh>& mesh = meshes[shapeKey(object.shape)];
    if (!mesh) mesh = buildMesh(object.shape);
    object.mesh = mesh;
  }
}

}  // namespace facet::io
