// The JSON scene loader (format: docs/SCENE_FORMAT.md). Strict by design: every field is
// optional, but every field present is type- and range-checked, unknown and duplicate keys are
// errors, and each message names the file, the field path and the value as written.
#include "facet/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include "facet/errors.hpp"
#include "facet/limits.hpp"
#include "facet/strict_json.hpp"
#include "gltf/uri_rules.hpp"
#include "scene/scene_checks.hpp"

namespace facet {
namespace {

// Ordered, so that object members are checked (and errors reported) in the order written.
using Json = nlohmann::ordered_json;

constexpr std::uintmax_t kMaxSceneFileBytes = 64u << 20;

std::string listWords(const std::vector<std::string_view>& words) {
  std::string text;
  for (std::string_view word : words) {
    if (!text.empty()) text += ", ";
    text += word;
  }
  return text;
}

// The parameters each shape takes in the file; used both to read them and to tell a user who
// wrote "segments" on a cube which parameters a cube has.
using Words = std::vector<std::string_view>;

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

const Words kSceneKeys = {"method", "background", "ambient", "camera",        "materials",
                          "lights", "objects",    "models",  "gouraud_clamp", "samples"};
const Words kModelKeys = {"name",          "file",     "scene",
                          "translate",     "rotate",   "scale",
                          "matrix",        "material", "override_materials",
                          "method",        "normals",  "crease_angle",
                          "light_falloff", "lights"};
const Words kCameraKeys = {"position", "target",       "up",   "projection",
                           "fov_y",    "ortho_height", "near", "far"};
const Words kMaterialKeys = {"ambient", "diffuse", "specular", "emission", "shininess", "alpha"};
const Words kLightKeys = {"type",           "position",    "direction",    "attach",
                          "ambient",        "diffuse",     "specular",     "attenuation",
                          "spot_direction", "spot_cutoff", "spot_exponent"};
const Words kObjectKeys = {"name",      "shape",     "material", "back_material", "method", "cull",
                           "two_sided", "translate", "rotate",   "scale",         "matrix"};

bool contains(const std::vector<std::string_view>& words, std::string_view word) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

class SceneReader {
 public:
  explicit SceneReader(const std::string& source, const std::filesystem::path* baseDir = nullptr,
                       const GltfOptions* gltf = nullptr)
      : source_(source), baseDir_(baseDir), gltf_(gltf) {}

  Scene read(const Json& root) {
    if (!root.is_object()) {
      fail("(document)", root, "a scene file is one JSON object: {\"objects\": [...], ...}");
    }
    checkKeys(root, "", kSceneKeys);
    Scene scene;
    if (const Json* v = find(root, "method")) scene.method = method(*v, "method");
    if (const Json* v = find(root, "background")) scene.background = color(*v, "background");
    if (const Json* v = find(root, "samples")) {
      const double n = number(*v, "samples");
      if (n != 1.0 && n != 4.0) fail("samples", *v, "must be 1 or 4");
      scene.samples = static_cast<int>(n);
    }
    if (const Json* v = find(root, "gouraud_clamp")) {
      scene.gouraudClamp = keyword<GouraudClamp>(
          *v, "gouraud_clamp",
          {{"fragment", GouraudClamp::Fragment}, {"vertex", GouraudClamp::Vertex}});
    }
    if (const Json* v = find(root, "ambient")) scene.globalAmbient = color(*v, "ambient");
    if (const Json* v = find(root, "camera")) scene.camera = camera(*v, "camera");
    if (const Json* v = find(root, "materials")) readMaterials(*v, "materials");
    // Objects before lights, so that a light can attach to an object written after it.
    if (const Json* v = find(root, "objects")) {
      requireArray(*v, "objects");
      for (std::size_t i = 0; i < v->size(); ++i) {
        scene.objects.push_back(object((*v)[i], jsonElement("objects", i), scene.objects.size()));
      }
      buildMeshes(scene.objects);
    }
    if (const Json* v = find(root, "models")) {
      requireArray(*v, "models");
      for (std::size_t i = 0; i < v->size(); ++i) model((*v)[i], jsonElement("models", i), scene);
    }
    if (const Json* v = find(root, "lights")) {
      requireArray(*v, "lights");
      if (v->size() > static_cast<std::size_t>(kMaxLights)) {
        fail("lights", *v,
             std::to_string(v->size()) + " lights; at most " + std::to_string(kMaxLights) +
                 " are supported");
      }
      for (std::size_t i = 0; i < v->size(); ++i) {
        scene.lights.push_back(light((*v)[i], jsonElement("lights", i), scene.objects));
      }
    }
    validateScene(scene, source_);
    return scene;
  }

 private:
  // ---- Generic JSON reading --------------------------------------------------------------

  [[noreturn]] void fail(const std::string& field, const Json& value,
                         const std::string& why) const {
    throw InputError(source_, field, quotedJson(value), why);
  }

  static const Json* find(const Json& object, std::string_view key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  void requireObject(const Json& value, const std::string& field) const {
    if (!value.is_object()) fail(field, value, "expected a JSON object {...}");
  }
  void requireArray(const Json& value, const std::string& field) const {
    if (!value.is_array()) fail(field, value, "expected a JSON array [...]");
  }

  void checkKeys(const Json& object, const std::string& prefix, const Words& allowed) const {
    for (const auto& [key, value] : object.items()) {
      if (!contains(allowed, key)) {
        fail(jsonMember(prefix, key), value,
             "unknown field (allowed here: " + listWords(allowed) + ")");
      }
    }
  }

  double number(const Json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, value, "expected a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(field, value, "must be a finite number");
    return x;
  }

  float floatNumber(const Json& value, const std::string& field) const {
    const double x = number(value, field);
    if (std::abs(x) > static_cast<double>(std::numeric_limits<float>::max())) {
      fail(field, value, "out of range for a 32-bit float");
    }
    return static_cast<float>(x);
  }

  int integer(const Json& value, const std::string& field) const {
    if (!value.is_number_integer()) fail(field, value, "expected an integer");
    if (value.is_number_unsigned()) {
      if (value.get<std::uint64_t>() >
          static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
        fail(field, value, "out of range");
      }
      return static_cast<int>(value.get<std::uint64_t>());
    }
    const std::int64_t x = value.get<std::int64_t>();
    if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()) {
      fail(field, value, "out of range");
    }
    return static_cast<int>(x);
  }

  bool boolean(const Json& value, const std::string& field) const {
    if (!value.is_boolean()) fail(field, value, "expected true or false");
    return value.get<bool>();
  }

  const std::string& string(const Json& value, const std::string& field) const {
    if (!value.is_string()) fail(field, value, "expected a string");
    return value.get_ref<const std::string&>();
  }

  // An array of `count` numbers (any of `counts`), read as floats.
  std::vector<float> numbers(const Json& value, const std::string& field,
                             std::initializer_list<std::size_t> counts, const char* shape) const {
    if (!value.is_array() ||
        std::find(counts.begin(), counts.end(), value.size()) == counts.end()) {
      fail(field, value, std::string("expected ") + shape);
    }
    std::vector<float> result;
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (!value[i].is_number()) fail(field, value, std::string("expected ") + shape);
      result.push_back(floatNumber(value[i], field));
    }
    return result;
  }

  glm::vec3 vec3(const Json& value, const std::string& field) const {
    const std::vector<float> v = numbers(value, field, {3}, "3 numbers [x, y, z]");
    return {v[0], v[1], v[2]};
  }

  // 3 numbers (alpha 1) or 4; the range [0, 1] is checked here so the message quotes the text.
  glm::vec4 color(const Json& value, const std::string& field) const {
    const std::vector<float> v =
        numbers(value, field, {3, 4}, "a colour: 3 numbers [r, g, b] or 4 [r, g, b, a]");
    for (float c : v) {
      if (c < 0.0f || c > 1.0f) {
        fail(field, value, "every component must be in [0, 1] (colours are not clamped)");
      }
    }
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
  }

  template <class Enum>
  Enum keyword(const Json& value, const std::string& field,
               std::initializer_list<std::pair<std::string_view, Enum>> choices) const {
    std::string names;
    for (const auto& [name, e] : choices) names += (names.empty() ? "" : ", ") + std::string(name);
    if (!value.is_string()) fail(field, value, "expected one of: " + names);
    for (const auto& [name, e] : choices) {
      if (value.get_ref<const std::string&>() == name) return e;
    }
    fail(field, value, "expected one of: " + names);
  }

  ShadingMethod method(const Json& value, const std::string& field) const {
    return keyword<ShadingMethod>(value, field,
                                  {{"flat", ShadingMethod::Flat},
                                   {"gouraud", ShadingMethod::Gouraud},
                                   {"phong", ShadingMethod::Phong}});
  }

  // ---- Scene parts ------------------------------------------------------------------------

  Camera camera(const Json& value, const std::string& prefix) const {
    requireObject(value, prefix);
    checkKeys(value, prefix, kCameraKeys);
    Camera c;
    if (const Json* v = find(value, "position"))
      c.position = vec3(*v, jsonMember(prefix, "position"));
    if (const Json* v = find(value, "target")) c.target = vec3(*v, jsonMember(prefix, "target"));
    if (const Json* v = find(value, "up")) c.up = vec3(*v, jsonMember(prefix, "up"));
    if (const Json* v = find(value, "projection")) {
      c.projection =
          keyword<Camera::Projection>(*v, jsonMember(prefix, "projection"),
                                      {{"perspective", Camera::Projection::Perspective},
                                       {"orthographic", Camera::Projection::Orthographic}});
    }
    if (const Json* v = find(value, "fov_y"))
      c.fovYDegrees = floatNumber(*v, jsonMember(prefix, "fov_y"));
    if (const Json* v = find(value, "ortho_height")) {
      c.orthoHeight = floatNumber(*v, jsonMember(prefix, "ortho_height"));
    }
    if (const Json* v = find(value, "near"))
      c.nearPlane = floatNumber(*v, jsonMember(prefix, "near"));
    if (const Json* v = find(value, "far")) c.farPlane = floatNumber(*v, jsonMember(prefix, "far"));
    detail::checkCamera(c, source_, prefix);
    return c;
  }

  Material material(const Json& value, const std::string& prefix) const {
    requireObject(value, prefix);
    checkKeys(value, prefix, kMaterialKeys);
    Material m;
    if (const Json* v = find(value, "ambient"))
      m.ambient = color(*v, jsonMember(prefix, "ambient"));
    if (const Json* v = find(value, "diffuse"))
      m.diffuse = color(*v, jsonMember(prefix, "diffuse"));
    if (const Json* v = find(value, "specular"))
      m.specular = color(*v, jsonMember(prefix, "specular"));
    if (const Json* v = find(value, "emission"))
      m.emission = color(*v, jsonMember(prefix, "emission"));
    if (const Json* v = find(value, "shininess")) {
      m.shininess = floatNumber(*v, jsonMember(prefix, "shininess"));
    }
    if (const Json* v = find(value, "alpha")) {
      const std::string field = jsonMember(prefix, "alpha");
      const Json* diffuse = find(value, "diffuse");
      if (diffuse && diffuse->is_array() && diffuse->size() == 4) {
        fail(field, *v, "diffuse already gives the alpha as its 4th number; give only one");
      }
      const float alpha = floatNumber(*v, field);
      if (alpha < 0.0f || alpha > 1.0f) fail(field, *v, "must be in [0, 1]");
      m.diffuse.a = alpha;
    }
    detail::checkMaterial(m, source_, prefix);
    return m;
  }

  void readMaterials(const Json& value, const std::string& prefix) {
    requireObject(value, prefix);
    for (const auto& [name, definition] : value.items()) {
      if (name.empty()) fail(prefix, value, "a material name must not be empty");
      materials_.emplace(name, material(definition, jsonMember(prefix, name)));
    }
  }

  // "name" of a material in "materials", or an inline material object.
  Material materialReference(const Json& value, const std::string& field) const {
    if (value.is_string()) {
      const auto it = materials_.find(value.get_ref<const std::string&>());
      if (it == materials_.end()) {
        std::string known;
        for (const auto& [name, m] : materials_) known += (known.empty() ? "" : ", ") + name;
        fail(field, value,
             "no such material in \"materials\"" +
                 (known.empty() ? std::string(" (none defined)") : " (defined: " + known + ")"));
      }
      return it->second;
    }
    if (!value.is_object()) {
      fail(field, value, "expected a material name or an inline material {...}");
    }
    return material(value, field);
  }

  Shape shape(const Json& value, const std::string& prefix) const {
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
    detail::checkShape(s, source_, prefix);
    return s;
  }

  glm::mat4 transform(const Json& value, const std::string& prefix) const {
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
      detail::checkModelMatrix(model, source_, field);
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
    detail::checkModelMatrix(result, source_, jsonMember(prefix, scale ? "scale" : "rotate"));
    return result;
  }

  Object object(const Json& value, const std::string& prefix, std::size_t index) {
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
  void buildMeshes(std::vector<Object>& objects) {
    std::map<ShapeKey, std::shared_ptr<const Mesh>> meshes;
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const auto [it, added] = meshes.emplace(shapeKey(objects[i].shape), nullptr);
      if (!added) continue;
      const std::uint64_t bytes = shapeMemoryBytes(objects[i].shape);
      if (meshBytes_ + bytes > kImageMemoryBudget) {
        throw InputError(source_, jsonMember(jsonElement("objects", i), "shape"),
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

  // Which of point / directional / spot a light is: "type", or inferred from the fields given.
  enum class LightType { Point, Directional, Spot };
  LightType lightType(const Json& value, const std::string& prefix) const {
    if (const Json* v = find(value, "type")) {
      return keyword<LightType>(*v, jsonMember(prefix, "type"),
                                {{"point", LightType::Point},
                                 {"directional", LightType::Directional},
                                 {"spot", LightType::Spot}});
    }
    if (find(value, "spot_cutoff") || find(value, "spot_direction") ||
        find(value, "spot_exponent")) {
      return LightType::Spot;
    }
    if (find(value, "direction")) return LightType::Directional;
    if (const Json* position = find(value, "position")) {
      const bool homogeneous = position->is_array() && position->size() == 4;
      if (homogeneous && (*position)[3].is_number() && (*position)[3].get<double>() == 0.0) {
        return LightType::Directional;
      }
      return LightType::Point;
    }
    return LightType::Directional;  // the default light: from +Z (OpenGL's light 0)
  }

  Light light(const Json& value, const std::string& prefix, const std::vector<Object>& objects) {
    requireObject(value, prefix);
    checkKeys(value, prefix, kLightKeys);
    const LightType type = lightType(value, prefix);
    const char* typeName = type == LightType::Point  ? "point"
                           : type == LightType::Spot ? "spot"
                                                     : "directional";
    auto forbid = [&](std::string_view key, const std::string& why) {
      if (const Json* v = find(value, key)) {
        fail(jsonMember(prefix, key), *v,
             "not a field of a " + std::string(typeName) + " light" + (why.empty() ? "" : ": ") +
                 why);
      }
    };

    Light l;
    if (const Json* v = find(value, "ambient"))
      l.ambient = color(*v, jsonMember(prefix, "ambient"));
    if (const Json* v = find(value, "diffuse"))
      l.diffuse = color(*v, jsonMember(prefix, "diffuse"));
    if (const Json* v = find(value, "specular"))
      l.specular = color(*v, jsonMember(prefix, "specular"));

    const Json* position = find(value, "position");
    glm::vec4 homogeneous(0.0f, 0.0f, 1.0f, type == LightType::Directional ? 0.0f : 1.0f);
    if (position) {
      const std::string field = jsonMember(prefix, "position");
      const std::vector<float> p =
          numbers(*position, field, {3, 4}, "3 numbers [x, y, z] or 4 [x, y, z, w]");
      homogeneous = glm::vec4(p[0], p[1], p[2], p.size() == 4 ? p[3] : 1.0f);
      if (homogeneous.w != 0.0f && homogeneous.w != 1.0f) {
        fail(field, *position, "w must be 1 (a point or spot light) or 0 (a directional light)");
      }
      if (type == LightType::Directional && homogeneous.w != 0.0f) {
        fail(field, *position,
             "a directional light has a direction, not a position: give \"direction\" (or "
             "[x, y, z, 0])");
      }
      if (type != LightType::Directional && homogeneous.w == 0.0f) {
        fail(field, *position,
             "w = 0 is a directional light; a " + std::string(typeName) + " light needs w = 1");
      }
    }
    if (const Json* v = find(value, "direction")) {
      const std::string field = jsonMember(prefix, "direction");
      if (type != LightType::Directional) {
        fail(field, *v,
             "not a field of a " + std::string(typeName) +
                 " light (a point or spot light has a \"position\"; the cone's axis is "
                 "\"spot_direction\")");
      }
      if (position) fail(field, *v, "give either direction or position [x, y, z, 0], not both");
      homogeneous = glm::vec4(vec3(*v, field), 0.0f);
    }
    l.position = homogeneous;

    if (type == LightType::Directional) {
      forbid("attenuation", "a directional light is not attenuated");
    } else if (const Json* v = find(value, "attenuation")) {
      l.attenuation = vec3(*v, jsonMember(prefix, "attenuation"));
    }

    if (type == LightType::Spot) {
      const Json* cutoff = find(value, "spot_cutoff");
      if (!cutoff) {
        throw InputError(source_, jsonMember(prefix, "spot_cutoff"), "(missing)",
                         "a spot light needs the half-angle of its cone, in [0, 90] degrees");
      }
      const std::string field = jsonMember(prefix, "spot_cutoff");
      l.spotCutoffDegrees = floatNumber(*cutoff, field);
      if (l.spotCutoffDegrees < 0.0f || l.spotCutoffDegrees > 90.0f) {
        fail(field, *cutoff,
             "a spot light's cutoff must be in [0, 90] degrees (for no cone use type point)");
      }
      if (const Json* v = find(value, "spot_direction")) {
        l.spotDirection = vec3(*v, jsonMember(prefix, "spot_direction"));
      }
      if (const Json* v = find(value, "spot_exponent")) {
        l.spotExponent = floatNumber(*v, jsonMember(prefix, "spot_exponent"));
      }
    } else {
      forbid("spot_cutoff", "only spot lights have a cone");
      forbid("spot_direction", "only spot lights have a cone");
      forbid("spot_exponent", "only spot lights have a cone");
    }

    if (const Json* v = find(value, "attach")) attach(*v, jsonMember(prefix, "attach"), objects, l);
    detail::checkLight(l, objects.size(), source_, prefix);
    return l;
  }

  void attach(const Json& value, const std::string& field, const std::vector<Object>& objects,
              Light& l) const {
    if (value.is_string()) {
      const std::string& word = value.get_ref<const std::string&>();
      if (word == "world") {
        l.attachment = LightAttachment::World;
        return;
      }
      if (word == "camera") {
        l.attachment = LightAttachment::Camera;
        return;
      }
    }
    if (value.is_object() && value.size() == 1 && value.contains("node")) {
      const Json& node = value.at("node");
      const std::string nodeField = field + ".node";
      l.attachment = LightAttachment::Node;
      if (node.is_string()) {
        const auto it = objectIndices_.find(node.get_ref<const std::string&>());
        if (it == objectIndices_.end()) {
          attachToModelNode(node, nodeField, l);
          return;
        }
        l.node = static_cast<int>(it->second);
        return;
      }
      if (node.is_number_integer()) {
        const int index = integer(node, nodeField);
        if (index < 0 || static_cast<std::size_t>(index) >= objects.size()) {
          fail(nodeField, node,
               "object index out of range (" + std::to_string(objects.size()) + " objects)");
        }
        l.node = index;
        return;
      }
      fail(nodeField, node, "expected an object's name or its index in \"objects\"");
    }
    fail(field, value, "expected \"world\", \"camera\" or {\"node\": \"object name\"}");
  }

  // ---- glTF models (docs/SCENE_FORMAT.md, "models") --------------------------------------

  // A light on "model/node": moves with the node's object, or, for a node that draws nothing
  // (or mirrors), is placed where the node is.
  void attachToModelNode(const Json& node, const std::string& field, Light& l) const {
    const std::string& name = node.get_ref<const std::string&>();
    const auto it = modelNodes_.find(name);
    if (it == modelNodes_.end()) {
      fail(field, node,
           "no object has this name, and no model node either (a model's node is "
           "\"model name/node name\")");
    }
    if (it->second.ambiguous) {
      fail(field, node, "more than one node of the model has this name");
    }
    if (it->second.object >= 0) {
      l.attachment = LightAttachment::Node;
      l.node = it->second.object;
      return;
    }
    const glm::dmat4& world = it->second.world;
    l.attachment = LightAttachment::World;
    l.position = glm::vec4(world * glm::dvec4(l.position));
    l.spotDirection = glm::vec3(glm::dmat3(world) * glm::dvec3(l.spotDirection));
  }

  std::filesystem::path modelPath(const Json& value, const std::string& field) const {
    const std::string& file = string(value, field);
    if (!baseDir_ || !gltf_) {
      fail(field, value, "models are loaded only from a scene file (loadSceneFile)");
    }
    if (!isGltfPath(file)) fail(field, value, "expected a .gltf or .glb file");
    if (const auto problem = gltf::uriProblem(file, !gltf_->allowedRoots.empty())) {
      fail(field, value, *problem);
    }
    const std::filesystem::path path = *baseDir_ / file;
    std::error_code error;
    const auto resolved = std::filesystem::weakly_canonical(path, error);
    bool inside = false;
    std::vector<std::filesystem::path> roots = gltf_->allowedRoots;
    roots.insert(roots.begin(), *baseDir_);
    for (const auto& root : roots) {
      const auto canonicalRoot = std::filesystem::weakly_canonical(root, error);
      const auto relative = resolved.lexically_relative(canonicalRoot);
      if (!relative.empty() && *relative.begin() != "..") inside = true;
    }
    if (!inside)
      fail(field, value, "resolves outside the scene file's folder and every allowed root");
    if (const auto problem = specialFileProblem(path, "glTF file")) fail(field, value, *problem);
    return path;
  }

  void model(const Json& value, const std::string& prefix, Scene& scene) {
    requireObject(value, prefix);
    checkKeys(value, prefix, kModelKeys);
    const Json* file = find(value, "file");
    if (!file) {
      throw InputError(source_, jsonMember(prefix, "file"), "(missing)",
                       "a model needs its glTF file, relative to the scene file");
    }
    const std::filesystem::path path = modelPath(*file, jsonMember(prefix, "file"));
    std::string name = path.stem().string();
    if (const Json* v = find(value, "name")) {
      name = string(*v, jsonMember(prefix, "name"));
      if (name.empty()) fail(jsonMember(prefix, "name"), *v, "a model name must not be empty");
    }
    if (!modelNames_.insert(name).second || objectIndices_.count(name)) {
      fail(jsonMember(prefix, find(value, "name") ? "name" : "file"),
           find(value, "name") ? *find(value, "name") : *file,
           "another model or object already has the name \"" + name + "\"");
    }

    GltfOptions options = *gltf_;
    options.headlightWhenUnlit = false;
    options.root = *baseDir_;
    if (const Json* v = find(value, "scene")) {
      const std::string field = jsonMember(prefix, "scene");
      options.scene =
          v->is_number_integer() ? std::to_string(integer(*v, field)) : string(*v, field);
    }
    if (const Json* v = find(value, "normals")) {
      options.missingNormals =
          keyword<GltfNormals>(*v, jsonMember(prefix, "normals"),
                               {{"flat", GltfNormals::Flat}, {"smooth", GltfNormals::Smooth}});
    }
    if (const Json* v = find(value, "crease_angle")) {
      const std::string field = jsonMember(prefix, "crease_angle");
      options.creaseAngleDegrees = floatNumber(*v, field);
      if (options.creaseAngleDegrees < 0.0f || options.creaseAngleDegrees > 180.0f)
        fail(field, *v, "must be in [0, 180] degrees");
    }
    if (const Json* v = find(value, "light_falloff")) {
      options.lightFalloff =
          keyword<LightFalloff>(*v, jsonMember(prefix, "light_falloff"),
                                {{"lecture", LightFalloff::Lecture}, {"gltf", LightFalloff::Gltf}});
    }
    bool withLights = true;
    if (const Json* v = find(value, "lights"))
      withLights = boolean(*v, jsonMember(prefix, "lights"));
    const glm::mat4 placement = transform(value, prefix);
    std::optional<Material> everything;
    if (const Json* v = find(value, "material"))
      everything = materialReference(*v, jsonMember(prefix, "material"));
    std::optional<ShadingMethod> objectMethod;
    if (const Json* v = find(value, "method"))
      objectMethod = method(*v, jsonMember(prefix, "method"));

    GltfModel loaded = loadGltf(path, options);
    const std::uint64_t modelBytes = sceneMeshMemoryBytes(loaded.scene);
    if (meshBytes_ + modelBytes > kImageMemoryBudget) {
      fail(jsonMember(prefix, "file"), *file,
           "its meshes need about " + mebibytes(modelBytes) + ", and the scene's meshes before " +
               "it " + mebibytes(meshBytes_) + "; one image may use at most " +
               mebibytes(kImageMemoryBudget) + " (docs/LIMITS.md)");
    }
    meshBytes_ += modelBytes;

    std::map<std::string, Material> overrides;
    if (const Json* v = find(value, "override_materials")) {
      const std::string field = jsonMember(prefix, "override_materials");
      requireObject(*v, field);
      for (const auto& [gltfName, reference] : v->items()) {
        const auto known =
            std::find(loaded.materialNames.begin(), loaded.materialNames.end(), gltfName);
        if (known == loaded.materialNames.end()) {
          std::string names;
          for (const std::string& n : loaded.materialNames)
            names += (names.empty() ? "" : ", ") + n;
          fail(jsonMember(field, gltfName), reference,
               "the model has no material of this name (its materials: " +
                   (names.empty() ? "none" : names) + ")");
        }
        overrides.emplace(gltfName, materialReference(reference, jsonMember(field, gltfName)));
      }
    }

    const std::size_t offset = scene.objects.size();
    const glm::dmat4 place(placement);
    for (std::size_t i = 0; i < loaded.scene.objects.size(); ++i) {
      Object object = std::move(loaded.scene.objects[i]);
      object.model = glm::mat4(place * glm::dmat4(object.model));
      detail::checkModelMatrix(object.model, source_, jsonMember(prefix, "matrix"));
      const int gltfMaterial = loaded.objectMaterials[i];
      if (gltfMaterial >= 0) {
        const auto it =
            overrides.find(loaded.materialNames[static_cast<std::size_t>(gltfMaterial)]);
        if (it != overrides.end()) object.material = it->second;
      }
      if (everything) object.material = *everything;
      if (objectMethod) object.method = objectMethod;
      object.name = name + "/" + object.name;
      scene.objects.push_back(std::move(object));
    }
    for (const GltfNode& node : loaded.nodes) {
      if (!node.inScene || node.name.empty()) continue;
      const std::string key = name + "/" + node.name;
      const glm::dmat4 world = place * node.world;
      const bool mirrored = glm::determinant(glm::dmat3(node.world)) < 0.0;
      ModelNode entry{node.object >= 0 && !mirrored ? static_cast<int>(offset) + node.object : -1,
                      world, false};
      const auto [it, inserted] = modelNodes_.emplace(key, entry);
      if (!inserted) it->second.ambiguous = true;
    }
    if (withLights) {
      for (Light light : loaded.scene.lights) {
        if (light.attachment == LightAttachment::Node) {
          light.node += static_cast<int>(offset);
        } else if (light.attachment == LightAttachment::World) {
          light.position = glm::vec4(place * glm::dvec4(light.position));
          light.spotDirection = glm::vec3(glm::dmat3(place) * glm::dvec3(light.spotDirection));
        }
        scene.lights.push_back(light);
      }
    }
  }

  struct ModelNode {
    int object;        // index in scene.objects, or -1: a node without a drawn mesh
    glm::dmat4 world;  // node -> world, placement included
    bool ambiguous;
  };

  const std::string& source_;
  const std::filesystem::path* baseDir_;
  const GltfOptions* gltf_;
  std::set<std::string> modelNames_;
  std::map<std::string, ModelNode> modelNodes_;
  std::map<std::string, Material> materials_;
  std::map<std::string, std::size_t> objectIndices_;
  std::uint64_t meshBytes_ = 0;  // of every mesh so far (facet/limits.hpp)
};

}  // namespace

Scene parseScene(const std::string& jsonText, const std::string& source) {
  return parseScene(jsonText, source, {}, GltfOptions{});
}

Scene parseScene(const std::string& jsonText, const std::string& source,
                 const std::filesystem::path& baseDir, const GltfOptions& gltf) {
  const Json root = parseStrictJson(jsonText, source);
  try {
    return baseDir.empty() ? SceneReader(source).read(root)
                           : SceneReader(source, &baseDir, &gltf).read(root);
  } catch (const Json::exception& e) {
    // The reader checks every type before it reads a value; this is a safety net.
    throw InputError(source, "(document)", "", e.what());
  }
}

Scene loadSceneFile(const std::filesystem::path& path) {
  return loadSceneFile(path, GltfOptions{});
}

Scene loadSceneFile(const std::filesystem::path& path, const GltfOptions& gltf) {
  const std::string name = path.string();
  const std::string text = readInputFile(path, kMaxSceneFileBytes, "scene file");
  std::filesystem::path baseDir = path.parent_path();
  if (baseDir.empty()) baseDir = ".";
  return parseScene(text, name, baseDir, gltf);
}

Scene defaultScene() {
  return parseScene(defaultSceneJson(), "<default scene>");
}

}  // namespace facet
