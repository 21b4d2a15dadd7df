// glTF's textures, samplers and images (docs/GLTF.md, "Textures"): a material's textureInfo
// becomes a TextureBinding (its sampler, texture-coordinate set and KHR_texture_transform), and
// every image a drawn material uses is read (bytes from a buffer view, a data URI or a file
// inside the model's folder), checked on its header against the limits, and decoded once, on a
// few threads, into the TextureImage that every binding of it shares. Nothing is decoded for an
// image that no drawn material uses.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "facet/gltf.hpp"
#include "facet/texture.hpp"
#include "gltf/file_guard.hpp"
#include "gltf/tinygltf_config.hpp"

namespace facet::gltf {

// An image's bytes as tinygltf's image hook saw them: set for a base64 data URI (tinygltf
// decodes those itself), empty for images in a buffer view or a file.
struct EmbeddedImage {
  bool present = false;
  std::string mimeType;
  std::vector<unsigned char> bytes;
};

// What one textureInfo asks for, before the primitive that uses it is known.
struct TextureUse {
  int texture = -1;
  int texCoord = 0;  // after KHR_texture_transform's texCoord override
  TextureTransform transform;
};

class TextureTable {
 public:
  using Warn = std::function<void(const std::string&)>;
  TextureTable(const tinygltf::Model& model, const std::string& source, const GltfOptions& options,
               FileGuard& guard, std::vector<EmbeddedImage>& embedded, Warn warn);

  // The texture a textureInfo at `field` ("materials[0].normalTexture") names: nothing when it
  // has none (index absent) or is dropped with a warning (texCoord > 1). Throws InputError for a
  // broken reference or transform.
  std::optional<TextureUse> use(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                                const std::string& field);

  // The binding for a use: the texture's sampler and its image, registered for decoding (once
  // per image, shared by every binding). Nothing when the texture has no source (a warning).
  std::optional<TextureBinding> bind(const TextureUse& use, const std::string& field);

  // Reads every image registered so far and checks its header (type, size, the model's texel
  // budget), then decodes them on min(hardware threads, images) threads. Throws InputError
  // naming the image's field ("images[2].uri") and the first use of it.
  void decodeImages();

  std::size_t imagesRegistered() const { return pending_.size(); }

 private:
  struct Pending {
    std::shared_ptr<TextureImage> image;
    std::string usedBy;  // "textures[1].source of materials[0].normalTexture"
    std::string field;   // "images[2].uri", once read
    std::string value;
    std::vector<unsigned char> fileBytes;  // an external file's bytes
    const unsigned char* bytes = nullptr;
    std::size_t size = 0;
    std::string error;  // of the decode, on its thread
  };

  [[noreturn]] void fail(const std::string& field, const std::string& value,
                         const std::string& why) const;
  TextureSampler sampler(int index, const std::string& usedAt) const;
  void locate(int index, Pending& pending);

  const tinygltf::Model& model_;
  const std::string& source_;
  const GltfOptions& options_;
  FileGuard& guard_;
  std::vector<EmbeddedImage>& embedded_;
  Warn warn_;
  std::map<int, Pending> pending_;  // by image index, so that errors come in file order
  bool decoded_ = false;
};

}  // namespace facet::gltf
