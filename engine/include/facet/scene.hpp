// The scene: plain data that the loader fills, the renderer draws and the CPU reference checks.
// Every field has the default documented in docs/SCENE_FORMAT.md; the numbers follow the
// OpenGL fixed-function defaults unless noted. Validation of ranges happens in the loader
// (scene_loader.hpp); code that builds a Scene by hand should call validateScene().
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "facet/mesh.hpp"
#include "facet/texture.hpp"

namespace facet {

enum class ShadingMethod : std::uint32_t {
  Flat = 0,     // one value per triangle: geometric normal, centroid
  Gouraud = 1,  // per vertex, colour interpolated
  Phong = 2,    // per fragment, normal and position interpolated
};
const char* toString(ShadingMethod method);
// The method named "flat", "gouraud" or "phong" (as toString writes it); empty for anything else.
std::optional<ShadingMethod> parseShadingMethod(std::string_view name);

// The frame a light's position and spot direction are given in (the lecture's "moving light
// sources": with the object, with the camera, or fixed in the world).
enum class LightAttachment {
  World,   // fixed in the world; moves on screen when the camera moves
  Camera,  // given in eye space; moves with the camera
  Node,    // given in an object's local frame; moves with that object
};
const char* toString(LightAttachment attachment);

enum class CullMode { None, Back, Front };

// Where Gouraud clamps its colour to [0, 1] (SHADING_MODEL.md): per fragment, after the
// unclamped vertex colours are interpolated, as the lecture's shaders do (the default); or at
// each vertex before interpolation, as the old fixed-function pipeline did.
enum class GouraudClamp { Fragment, Vertex };
const char* toString(GouraudClamp clamp);

// How a point or spot light falls off with distance and angle (docs/GLTF.md).
enum class LightFalloff {
  Lecture,  // 1 / (a + b d + c d^2), and cos^e inside the cone of spotCutoffDegrees
  Gltf,     // KHR_lights_punctual: 1 / (a + b d + c d^2) times the range window
            // clamp(1 - (d / range)^4, 0, 1), and the smooth cone t^2 with
            // t = clamp((cos - cos(outer)) / max(cos(inner) - cos(outer), 0.001), 0, 1),
            // outer = spotCutoffDegrees, inner = spotInnerDegrees
};
const char* toString(CullMode mode);

struct Material {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};   // k_a
  glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};   // k_d; its alpha is the surface's alpha
  glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};  // k_s
  glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};  // k_e
  float shininess = 0.0f;                      // beta >= 0
  // glTF materials with textures or vertex colours: evaluated per fragment (texture.hpp). Null
  // for every material of a scene file, which keeps the equation above exactly.
  std::shared_ptr<const SurfaceMaterial> surface;

  bool translucent() const {
    return diffuse.a < 1.0f || (surface && surface->alphaMode == AlphaMode::Blend);
  }
  bool hasSpecular() const { return specular.r > 0.0f || specular.g > 0.0f || specular.b > 0.0f; }
};

struct Light {
  glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};   // I_a
  glm::vec4 diffuse{1.0f, 1.0f, 1.0f, 1.0f};   // I_d
  glm::vec4 specular{1.0f, 1.0f, 1.0f, 1.0f};  // I_s
  // Homogeneous: w = 1 a point light at xyz, w = 0 a directional light from direction xyz.
  glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};
  glm::vec3 attenuation{1.0f, 0.0f, 0.0f};     // a, b, c of 1 / (a + b d + c d^2)
  glm::vec3 spotDirection{0.0f, 0.0f, -1.0f};  // unit, in the attachment frame
  float spotCutoffDegrees = 180.0f;            // [0, 90] or exactly 180 (no cone)
  float spotExponent = 0.0f;                   // e >= 0
  LightAttachment attachment = LightAttachment::World;
  int node = -1;  // index into Scene::objects when attachment == Node
  LightFalloff falloff = LightFalloff::Lecture;
  float range = 0.0f;             // Gltf: where the window reaches 0; 0 = no window
  float spotInnerDegrees = 0.0f;  // Gltf spot: full intensity inside; in [0, spotCutoffDegrees]

  bool directional() const { return position.w == 0.0f; }
  bool spot() const { return !directional() && spotCutoffDegrees != 180.0f; }
};

// What an object's mesh was made from, kept so that analytic checks (the ray caster) and
// re-tessellation know the true surface.
enum class ShapeKind { Sphere, Plane, Cube, Torus, Teapot, Mesh };
const char* toString(ShapeKind kind);

struct Shape {
  ShapeKind kind = ShapeKind::Sphere;
  // Sphere
  int segments = 32;
  int rings = 16;
  float radius = 1.0f;
  // Plane and cube
  float size = 2.0f;
  int divisions = 1;
  // Torus
  float majorRadius = 1.0f;
  float minorRadius = 0.25f;
  int majorSegments = 48;
  int minorSegments = 24;
  // Teapot: quads per patch side
  int level = 8;
};

// Every parameter of a shape as one ordered value: shapes with equal keys build the same mesh
// (the loader and the viewer share one mesh between them).
using ShapeKey = std::tuple<int, int, int, float, float, int, float, float, int, int, int>;
inline ShapeKey shapeKey(const Shape& s) {
  return {static_cast<int>(s.kind),
          s.segments,
          s.rings,
          s.radius,
          s.size,
          s.divisions,
          s.majorRadius,
          s.minorRadius,
          s.majorSegments,
          s.minorSegments,
          s.level};
}

struct Object {
  std::string name;
  Shape shape;
  std::shared_ptr<const Mesh> mesh;  // built from `shape` by the loader (buildMesh)
  glm::mat4 model{1.0f};             // object -> world
  Material material;
  std::optional<Material> backMaterial;  // used by back faces under two-sided lighting
  std::optional<ShadingMethod> method;   // overrides Scene::method
  CullMode cull = CullMode::None;
  bool twoSided = false;

  // Drawn in the translucent pass (sorted, blended, no depth writes): either material that can
  // be seen has alpha < 1.
  bool translucent() const {
    return material.translucent() || (twoSided && backMaterial && backMaterial->translucent());
  }
};

struct Camera {
  enum class Projection { Perspective, Orthographic };
  glm::vec3 position{0.0f, 0.0f, 3.0f};
  glm::vec3 target{0.0f, 0.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  Projection projection = Projection::Perspective;
  float fovYDegrees = 45.0f;  // perspective
  float orthoHeight = 2.0f;   // orthographic: height of the view volume
  float nearPlane = 0.1f;
  float farPlane = 100.0f;

  glm::mat4 view() const;                             // world -> eye
  glm::mat4 projectionZeroToOne(float aspect) const;  // eye -> clip, depth in [0, 1], +Y up
};

constexpr int kMaxLights = 16;

struct Scene {
  Camera camera;
  std::vector<Light> lights;
  std::vector<Object> objects;
  glm::vec4 globalAmbient{0.0f, 0.0f, 0.0f, 1.0f};  // A_scene
  glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
  ShadingMethod method = ShadingMethod::Phong;
  GouraudClamp gouraudClamp = GouraudClamp::Fragment;
  // Samples per pixel the tools render this scene with unless told otherwise (1 or 4;
  // RenderSettings::samples).
  int samples = 1;

  // The method an object is drawn with, given an optional global override.
  ShadingMethod methodFor(const Object& object, std::optional<ShadingMethod> override) const {
    if (override) return *override;
    return object.method.value_or(method);
  }
};

// Builds the mesh of a shape (sphere, plane, cube, torus, teapot). Throws InputError for a
// ShapeKind::Mesh, which has no procedural recipe.
std::shared_ptr<const Mesh> buildMesh(const Shape& shape);

// Checks every rule of SHADING_MODEL.md that a scene built by hand could break; throws
// InputError naming `source` and the field. The loader calls it too.
void validateScene(const Scene& scene, const std::string& source);

// The light's position and spot direction carried to eye space (the frame the shaders and the
// reference light in). Directional lights keep w = 0.
struct EyeSpaceLight {
  glm::dvec4 position;
  glm::dvec3 spotDirection;
};
EyeSpaceLight toEyeSpace(const Scene& scene, const Light& light);

}  // namespace facet
