// glTF to Scene: the container and JSON are checked first (precheck.cpp), tinygltf parses with
// Facet's file callbacks (file_guard.cpp) and an image hook that only keeps the bytes of data
// URIs, and then the Converter runs the parts in order: the node tree (node_tree.cpp) walks the
// scene and places each node's primitives (primitives.cpp: read through accessors.cpp, their
// materials mapped by materials.cpp; normals where the file has none from
// geometry/corner_normals.cpp, the mirrored copies from mirrored_mesh.cpp), the images that drawn
// materials use are read and decoded (textures.cpp), then lights and the camera
// (lights_cameras.cpp).
#include <algorithm>
#include <cctype>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "gltf/accessors.hpp"
#include "gltf/convert_context.hpp"
#include "gltf/file_guard.hpp"
#include "gltf/lights_cameras.hpp"
#include "gltf/load_work.hpp"
#include "gltf/materials.hpp"
#include "gltf/node_tree.hpp"
#include "gltf/precheck.hpp"
#include "gltf/primitives.hpp"
#include "gltf/textures.hpp"
#include "gltf/tinygltf_config.hpp"

namespace facet {

namespace {

namespace tg = tinygltf;

// tinygltf's image hook: decodes nothing. The bytes of a base64 data URI (which tinygltf has
// decoded into a temporary) are kept for the texture table; an image in a buffer view is read
// from its buffer later, and tinygltf never opens an image file (TINYGLTF_NO_EXTERNAL_IMAGE).
bool recordImage(tg::Image* image, const int index, std::string*, std::string*, int, int,
                 const unsigned char* bytes, int size, void* records) {
  auto& embedded = *static_cast<std::vector<gltf::EmbeddedImage>*>(records);
  if (index < 0 || image->bufferView >= 0 || bytes == nullptr || size <= 0) return true;
  if (embedded.size() <= static_cast<std::size_t>(index))
    embedded.resize(static_cast<std::size_t>(index) + 1);
  gltf::EmbeddedImage& record = embedded[static_cast<std::size_t>(index)];
  record.present = true;
  record.mimeType = image->mimeType;
  record.bytes.assign(bytes, bytes + size);
  return true;
}

std::string trimmed(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ';');
  return text;
}

class Converter {
 public:
  Converter(const tg::Model& model, const std::string& source, const GltfOptions& options,
            GltfModel& out, gltf::LoadWork& work, gltf::FileGuard& guard,
            std::vector<gltf::EmbeddedImage>& embedded)
      : context_{model, source, options, out, work},
        textures_(model, source, options, guard, embedded,
                  [this](const std::string& text) { warn(text); }),
        accessors_(context_),
        materials_(context_, textures_),
        primitives_(context_, accessors_, materials_),
        tree_(context_),
        lightsAndCameras_(context_) {}

  void run() {
    const tg::Model& model = context_.model;
    GltfModel& out = context_.out;
    out.nodes.resize(model.nodes.size());
    for (std::size_t i = 0; i < model.nodes.size(); ++i) out.nodes[i].name = model.nodes[i].name;
    for (const tg::Material& material : model.materials) out.materialNames.push_back(material.name);
    const std::vector<int> order = tree_.traverse(tree_.roots());
    for (int node : order) tree_.addNodeMeshes(node, primitives_);
    accessors_.reportAttributes();
    if (out.scene.objects.empty()) {
      throw InputError(context_.source, tree_.sceneField(), tree_.sceneValue(),
                       "the scene has no triangles to draw (no node with a triangle mesh)");
    }
    textures_.decodeImages();
    for (int node : order) lightsAndCameras_.addNodeLight(node);
    lightsAndCameras_.chooseCamera(order);
    if (out.scene.lights.empty() && context_.options.headlightWhenUnlit)
      lightsAndCameras_.addHeadlight();
    reportUnused();
    validateScene(out.scene, context_.source);
  }

 private:
  void warn(const std::string& text) {
    context_.out.warnings.push_back(context_.source + ": " + text);
  }

  void reportUnused() {
    if (!context_.model.animations.empty())
      warn("animations are ignored (the scene is drawn at rest)");
    // Extensions the file uses that change nothing Facet reads (it draws without them).
    static const std::set<std::string> kRead = {"KHR_lights_punctual",
                                                "KHR_materials_emissive_strength",
                                                "KHR_texture_transform", "KHR_mesh_quantization"};
    std::string ignored;
    for (const std::string& name : context_.model.extensionsUsed)
      if (!kRead.count(name)) ignored += (ignored.empty() ? "" : ", ") + name;
    if (!ignored.empty()) warn("extensions ignored (drawn without them): " + ignored);
  }

  const gltf::ConvertContext context_;
  gltf::TextureTable textures_;
  gltf::AccessorReader accessors_;
  gltf::MaterialMapper materials_;
  gltf::PrimitiveConverter primitives_;
  gltf::NodeTree tree_;
  gltf::LightsAndCameras lightsAndCameras_;
};

}  // namespace

bool isGltfPath(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".gltf" || extension == ".glb";
}

GltfModel parseGltf(const std::uint8_t* bytes, std::size_t size, const std::string& source,
                    const std::filesystem::path& baseDir, const GltfOptions& options) {
  return gltf::parseGltfCounted(bytes, size, source, baseDir, options, nullptr);
}

GltfModel gltf::parseGltfCounted(const std::uint8_t* bytes, std::size_t size,
                                 const std::string& source, const std::filesystem::path& baseDir,
                                 const GltfOptions& options, LoadWork* work) {
  LoadWork uncounted;
  LoadWork& counted = work ? *work : uncounted;
  GltfModel result;
  if (size > options.limits.maxFileBytes) {
    throw InputError(source, "file", std::to_string(size) + " bytes",
                     "too large for a glTF file (limit " +
                         std::to_string(options.limits.maxFileBytes) + " bytes)");
  }
  gltf::FileGuard guard(source, baseDir, options);
  const bool binary = gltf::looksLikeGlb(bytes, size);
  gltf::GlbLayout glb;
  std::optional<gltf::AmendedDocument> amended;
  if (binary) {
    glb = gltf::checkGlb(bytes, size, source);
    amended =
        gltf::precheckDocument(reinterpret_cast<const char*>(bytes + glb.jsonOffset),
                               glb.jsonLength, source, options.limits, true, glb.binLength,
                               guard.allowsParentSegments(), result.warnings, &counted.jsonValues);
  } else {
    amended = gltf::precheckDocument(reinterpret_cast<const char*>(bytes), size, source,
                                     options.limits, false, 0, guard.allowsParentSegments(),
                                     result.warnings, &counted.jsonValues);
  }
  // Valid glTF that tinygltf 2.7 refuses goes to it amended (precheck.hpp); the checks above
  // were made on the file as written.
  std::vector<std::uint8_t> rebuilt;
  std::size_t glbLength = glb.length;
  if (amended) {
    if (binary) {
      rebuilt = gltf::rebuildGlb(bytes, glb, amended->json);
    } else {
      rebuilt.assign(amended->json.begin(), amended->json.end());
    }
    bytes = rebuilt.data();
    size = rebuilt.size();
    glbLength = rebuilt.size();
  }

  tg::TinyGLTF loader;
  std::vector<gltf::EmbeddedImage> images;
  loader.SetImageLoader(&recordImage, &images);
  loader.SetFsCallbacks(guard.callbacks());
  tg::Model model;
  std::string error, warning;
  bool loaded = false;
  try {
    loaded = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes,
                                                  static_cast<unsigned int>(glbLength),
                                                  guard.baseDirText())
                    : loader.LoadASCIIFromString(
                          &model, &error, &warning, reinterpret_cast<const char*>(bytes),
                          static_cast<unsigned int>(size), guard.baseDirText());
  } catch (const std::exception& e) {
    throw InputError(source, "(document)", "", std::string("glTF: ") + e.what());
  }
  if (!guard.refusal().empty()) {
    throw InputError(source, "uri", "\"" + guard.refusedPath() + "\"", guard.refusal());
  }
  if (!loaded) throw InputError(source, "(document)", "", "glTF: " + trimmed(error));
  if (!warning.empty()) result.warnings.push_back(source + ": " + trimmed(warning));
  if (amended && !amended->viewlessIndices.empty()) {
    // The buffer view and buffer added for tinygltf go again (precheck.hpp).
    for (std::size_t i : amended->viewlessIndices) model.accessors[i].bufferView = -1;
    model.bufferViews.pop_back();
    model.buffers.pop_back();
  }

  Converter(model, source, options, result, counted, guard, images).run();
  return result;
}

GltfModel loadGltf(const std::filesystem::path& path, const GltfOptions& options) {
  const std::string source = path.string();
  const std::vector<std::uint8_t> bytes =
      gltf::readFileCapped(path, options.limits.maxFileBytes, source);
  std::filesystem::path baseDir = path.parent_path();
  if (baseDir.empty()) baseDir = ".";
  return parseGltf(bytes.data(), bytes.size(), source, baseDir, options);
}

}  // namespace facet
