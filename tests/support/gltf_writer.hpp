// Writes glTF files for tests with tinygltf's own writer, from content stated in Facet's terms
// (Mesh, TRS, PBR factors, KHR_lights_punctual), so that a test knows exactly what a file says
// and can build the scene it should load as independently.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "facet/mesh.hpp"

namespace facet::test {

struct GltfPbr {
  std::string name;
  glm::vec4 baseColor{1.0f};
  float metallic = 0.0f;
  float roughness = 1.0f;
  glm::vec3 emissive{0.0f};
  std::string alphaMode = "OPAQUE";
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
};

struct GltfTrs {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
  glm::vec3 scale{1.0f};
  glm::mat4 matrix() const {
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
           glm::scale(glm::mat4(1.0f), scale);
  }
};

// Base64 (RFC 4648, with padding), for data URIs.
inline std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto byte = [&](std::size_t k) {
      return k < bytes.size() ? static_cast<unsigned char>(bytes[k]) : 0u;
    };
    const unsigned n = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

// A PNG of width x height texels of `channels` samples each (1 grey, 2 grey + alpha, 3 RGB,
// 4 RGBA), `bits` 8 or 16 a sample, row by row from the top, stored without compression
// (deflate's stored blocks), so that a test states every byte of the image it embeds. The
// header's width and height may be given apart from the data (`headerWidth`, `headerHeight`) to
// make a file whose header lies.
inline std::string pngBytes(int width, int height, int channels, int bits,
                            const std::vector<std::uint16_t>& samples, long long headerWidth = -1,
                            long long headerHeight = -1) {
  auto crc = [](const std::string& bytes) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
  };
  auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  auto chunk = [&](const std::string& type, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc(type + data));
  };
  const char colourType[] = {0, 0, 4, 2, 6};
  std::string header = be32(static_cast<std::uint32_t>(headerWidth >= 0 ? headerWidth : width)) +
                       be32(static_cast<std::uint32_t>(headerHeight >= 0 ? headerHeight : height));
  header += {static_cast<char>(bits), colourType[channels], 0, 0, 0};
  std::string raw;
  std::size_t next = 0;
  for (int y = 0; y < height; ++y) {
    raw += '\0';  // filter: none
    for (int x = 0; x < width * channels; ++x) {
      const std::uint16_t v = next < samples.size() ? samples[next] : 0;
      ++next;
      if (bits == 16) raw += static_cast<char>(v >> 8);
      raw += static_cast<char>(v & 0xff);
    }
  }
  std::string zlib = "\x78\x01";
  for (std::size_t at = 0; at == 0 || at < raw.size(); at += 65535) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
    zlib += static_cast<char>(at + n >= raw.size() ? 1 : 0);
    zlib += {static_cast<char>(n & 0xff), static_cast<char>(n >> 8), static_cast<char>(~n & 0xff),
             static_cast<char>((~n >> 8) & 0xff)};
    zlib += raw.substr(at, n);
  }
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  zlib += be32(b << 16 | a);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", header) + chunk("IDAT", zlib) +
         chunk("IEND", "");
}

class GltfWriter {
 public:
  GltfWriter() {
    model.asset.version = "2.0";
    model.asset.generator = "facet tests";
  }

  int addMaterial(const GltfPbr& m) {
    tinygltf::Material material;
    material.name = m.name;
    material.pbrMetallicRoughness.baseColorFactor = {m.baseColor.r, m.baseColor.g, m.baseColor.b,
                                                     m.baseColor.a};
    material.pbrMetallicRoughness.metallicFactor = m.metallic;
    material.pbrMetallicRoughness.roughnessFactor = m.roughness;
    material.emissiveFactor = {m.emissive.r, m.emissive.g, m.emissive.b};
    material.alphaMode = m.alphaMode;
    material.alphaCutoff = m.alphaCutoff;
    material.doubleSided = m.doubleSided;
    model.materials.push_back(material);
    return static_cast<int>(model.materials.size()) - 1;
  }

  // One mesh of one indexed triangle primitive; `withNormals` false leaves NORMAL out.
  int addMesh(const Mesh& mesh, int material, bool withNormals = true,
              std::optional<glm::vec4> colour0 = {}) {
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = material;
    primitive.attributes["POSITION"] = vec3Accessor(mesh.positions, true);
    if (withNormals) primitive.attributes["NORMAL"] = vec3Accessor(mesh.normals, false);
    if (colour0) {
      std::vector<float> colours;
      for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        colours.insert(colours.end(), {colour0->r, colour0->g, colour0->b, colour0->a});
      primitive.attributes["COLOR_0"] =
          accessor(colours.data(), colours.size() * 4, mesh.positions.size(), TINYGLTF_TYPE_VEC4,
                   TINYGLTF_COMPONENT_TYPE_FLOAT);
    }
    primitive.indices = accessor(mesh.indices.data(), mesh.indices.size() * 4, mesh.indices.size(),
                                 TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    tinygltf::Mesh m;
    m.primitives.push_back(primitive);
    model.meshes.push_back(m);
    return static_cast<int>(model.meshes.size()) - 1;
  }

  int addNode(const std::string& name, const GltfTrs& trs = {}, int mesh = -1, int parent = -1) {
    tinygltf::Node node;
    node.name = name;
    node.mesh = mesh;
    node.translation = {trs.translation.x, trs.translation.y, trs.translation.z};
    node.rotation = {trs.rotation.x, trs.rotation.y, trs.rotation.z, trs.rotation.w};
    node.scale = {trs.scale.x, trs.scale.y, trs.scale.z};
    model.nodes.push_back(node);
    const int index = static_cast<int>(model.nodes.size()) - 1;
    if (parent >= 0)
      model.nodes[static_cast<std::size_t>(parent)].children.push_back(index);
    else
      roots.push_back(index);
    return index;
  }

  // type "point", "spot" or "directional"; angles in radians; range 0 = none.
  void addLight(int node, const std::string& type, glm::vec3 colour, double intensity,
                double range = 0.0, double inner = 0.0, double outer = 0.7853981634) {
    tinygltf::Light light;
    light.type = type;
    light.color = {colour.r, colour.g, colour.b};
    light.intensity = intensity;
    light.range = range;
    light.spot.innerConeAngle = inner;
    light.spot.outerConeAngle = outer;
    model.lights.push_back(light);
    tinygltf::Value::Object reference;
    reference["light"] = tinygltf::Value(static_cast<int>(model.lights.size()) - 1);
    model.nodes[static_cast<std::size_t>(node)].extensions["KHR_lights_punctual"] =
        tinygltf::Value(reference);
  }

  void addPerspectiveCamera(int node, double yfovRadians, double znear, double zfar) {
    tinygltf::Camera camera;
    camera.type = "perspective";
    camera.name = "camera" + std::to_string(model.cameras.size());
    camera.perspective.yfov = yfovRadians;
    camera.perspective.znear = znear;
    camera.perspective.zfar = zfar;
    camera.perspective.aspectRatio = 1.0;
    model.cameras.push_back(camera);
    model.nodes[static_cast<std::size_t>(node)].camera = static_cast<int>(model.cameras.size()) - 1;
  }

  // Writes `path` (.gltf with the buffer embedded as base64, or .glb with it in the BIN chunk).
  void write(const std::filesystem::path& path) {
    tinygltf::Scene scene;
    scene.nodes = roots;
    model.scenes = {scene};
    model.defaultScene = 0;
    tinygltf::Buffer buffer;
    buffer.data = data;
    model.buffers = {buffer};
    const bool binary = path.extension() == ".glb";
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToFile(&model, path.string(), false, true, true, binary))
      throw std::runtime_error("tinygltf could not write " + path.string());
  }

  tinygltf::Model model;
  std::vector<int> roots;

 private:
  int accessor(const void* bytes, std::size_t size, std::size_t count, int type, int component) {
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    const auto* p = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), p, p + size);
    model.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
    a.byteOffset = 0;
    a.count = count;
    a.type = type;
    a.componentType = component;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }

  int vec3Accessor(const std::vector<glm::vec3>& values, bool withBounds) {
    const int index = accessor(values.data(), values.size() * sizeof(glm::vec3), values.size(),
                               TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT);
    if (withBounds) {  // POSITION needs min and max
      glm::vec3 low(1e30f), high(-1e30f);
      for (const glm::vec3& v : values) {
        low = glm::min(low, v);
        high = glm::max(high, v);
      }
      model.accessors.back().minValues = {low.x, low.y, low.z};
      model.accessors.back().maxValues = {high.x, high.y, high.z};
    }
    return index;
  }

  std::vector<unsigned char> data;
};

}  // namespace facet::test
