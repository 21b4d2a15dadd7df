#include "gltf/textures.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <system_error>
#include <thread>
#include <utility>

#include "facet/errors.hpp"
#include "facet/image.hpp"
#include "geometry/number_text.hpp"
#include "gltf/uri_rules.hpp"

namespace facet::gltf {

namespace tg = tinygltf;

namespace {

std::string at(const std::string& prefix, const std::string& key) {
  return prefix + "." + key;
}
std::string at(const std::string& prefix, std::size_t index) {
  return prefix + "[" + std::to_string(index) + "]";
}

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// A URI as a message quotes it: a data URI by its header alone.
std::string quotedUri(const std::string& uri) {
  if (startsWith(uri, "data:")) {
    const std::size_t comma = uri.find(',');
    const std::string header = uri.substr(0, std::min<std::size_t>(comma, 60));
    return "\"" + header + ",...\" (" + std::to_string(uri.size()) + " characters)";
  }
  return "\"" + uri + "\"";
}

const char* kKtx2Refusal =
    "KTX2 / Basis Universal textures (KHR_texture_basisu) are not supported: only PNG and JPEG "
    "images are read";

}  // namespace

TextureTable::TextureTable(const tg::Model& model, const std::string& source,
                           const GltfOptions& options, FileGuard& guard,
                           std::vector<EmbeddedImage>& embedded, Warn warn)
    : model_(model),
      source_(source),
      options_(options),
      guard_(guard),
      embedded_(embedded),
      warn_(std::move(warn)) {}

void TextureTable::fail(const std::string& field, const std::string& value,
                        const std::string& why) const {
  throw InputError(source_, field, value, why);
}

std::optional<TextureUse> TextureTable::use(int index, int texCoord,
                                            const tg::ExtensionMap& extensions,
                                            const std::string& field) {
  if (index < 0) return std::nullopt;
  if (static_cast<std::size_t>(index) >= model_.textures.size())
    fail(at(field, "index"), std::to_string(index),
         "no such texture (the file has " + std::to_string(model_.textures.size()) + ")");
  TextureUse use;
  use.texture = index;
  use.texCoord = texCoord;
  if (texCoord < 0) fail(at(field, "texCoord"), std::to_string(texCoord), "must be >= 0");
  std::string setField = at(field, "texCoord");
  if (const auto it = extensions.find("KHR_texture_transform"); it != extensions.end()) {
    const std::string ext = at(field, "extensions.KHR_texture_transform");
    const tg::Value& t = it->second;
    if (!t.IsObject()) fail(ext, "(not an object)", "expected an object {...}");
    auto pair = [&](const char* key, glm::vec2& out) {
      if (!t.Has(key)) return;
      const tg::Value& v = t.Get(key);
      if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber())
        fail(at(ext, key), "(not 2 numbers)", "expected 2 numbers");
      for (int c = 0; c < 2; ++c) {
        const double x = v.Get(c).GetNumberAsDouble();
        if (!std::isfinite(x) || std::abs(x) > 1e30)
          fail(at(ext, key), geometry::numberText(x), "must be finite (at most 1e30)");
        out[c] = static_cast<float>(x);
      }
    };
    pair("offset", use.transform.offset);
    pair("scale", use.transform.scale);
    if (t.Has("rotation")) {
      const tg::Value& v = t.Get("rotation");
      const double r = v.IsNumber() ? v.GetNumberAsDouble() : std::nan("");
      if (!std::isfinite(r) || std::abs(r) > 1e6)
        fail(at(ext, "rotation"), v.IsNumber() ? geometry::numberText(r) : "(not a number)",
             "must be a finite angle in radians (at most 1e6)");
      use.transform.rotation = static_cast<float>(r);
    }
    if (t.Has("texCoord")) {
      const tg::Value& v = t.Get("texCoord");
      if (!v.IsInt() || v.GetNumberAsInt() < 0)
        fail(at(ext, "texCoord"), v.IsNumber() ? geometry::numberText(v.GetNumberAsDouble()) : "?",
             "must be an integer >= 0");
      use.texCoord = v.GetNumberAsInt();
      setField = at(ext, "texCoord");
    }
  }
  if (use.texCoord > 1) {
    warn_(setField + " = " + std::to_string(use.texCoord) +
          ": only TEXCOORD_0 and TEXCOORD_1 are read; drawn without this texture");
    return std::nullopt;
  }
  return use;
}

TextureSampler TextureTable::sampler(int index, const std::string& usedAt) const {
  TextureSampler s;
  if (index < 0) return s;  // glTF: repeat, and filters of the implementation's choice
  if (static_cast<std::size_t>(index) >= model_.samplers.size())
    fail(at(usedAt, "sampler"), std::to_string(index),
         "no such sampler (the file has " + std::to_string(model_.samplers.size()) + ")");
  const tg::Sampler& g = model_.samplers[static_cast<std::size_t>(index)];
  const std::string field = at(std::string("samplers"), static_cast<std::size_t>(index));
  auto wrap = [&](int value, const char* key) {
    switch (value) {
      case TINYGLTF_TEXTURE_WRAP_REPEAT:
        return TextureWrap::Repeat;
      case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
        return TextureWrap::ClampToEdge;
      case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
        return TextureWrap::MirroredRepeat;
      default:
        fail(at(field, key), std::to_string(value),
             "expected 10497 (REPEAT), 33071 (CLAMP_TO_EDGE) or 33648 (MIRRORED_REPEAT)");
    }
  };
  s.wrapU = wrap(g.wrapS, "wrapS");
  s.wrapV = wrap(g.wrapT, "wrapT");
  switch (g.magFilter) {
    case -1:
    case TINYGLTF_TEXTURE_FILTER_LINEAR:
      s.magFilter = TextureFilter::Linear;
      break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
      s.magFilter = TextureFilter::Nearest;
      break;
    default:
      fail(at(field, "magFilter"), std::to_string(g.magFilter),
           "expected 9728 (NEAREST) or 9729 (LINEAR)");
  }
  // minFilter: the filter within a level, and whether (and how) levels are chosen.
  switch (g.minFilter) {
    case -1:  // absent: LINEAR_MIPMAP_LINEAR
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR:
      s.minFilter = TextureFilter::Linear;
      s.mipmaps = true;
      s.mipFilter = TextureFilter::Linear;
      break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
      s.minFilter = TextureFilter::Nearest;
      s.mipmaps = false;
      break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR:
      s.minFilter = TextureFilter::Linear;
      s.mipmaps = false;
      break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
      s.minFilter = TextureFilter::Nearest;
      s.mipmaps = true;
      s.mipFilter = TextureFilter::Nearest;
      break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
      s.minFilter = TextureFilter::Linear;
      s.mipmaps = true;
      s.mipFilter = TextureFilter::Nearest;
      break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
      s.minFilter = TextureFilter::Nearest;
      s.mipmaps = true;
      s.mipFilter = TextureFilter::Linear;
      break;
    default:
      fail(at(field, "minFilter"), std::to_string(g.minFilter),
           "expected 9728, 9729 or 9984 to 9987 (NEAREST, LINEAR, *_MIPMAP_*)");
  }
  return s;
}

std::optional<TextureBinding> TextureTable::bind(const TextureUse& use, const std::string& field) {
  const tg::Texture& texture = model_.textures[static_cast<std::size_t>(use.texture)];
  const std::string textureField =
      at(std::string("textures"), static_cast<std::size_t>(use.texture));
  if (texture.source < 0) {
    if (const auto it = texture.extensions.find("KHR_texture_basisu");
        it != texture.extensions.end())
      fail(at(textureField, "extensions.KHR_texture_basisu"), "{...}",
           std::string(kKtx2Refusal) + ", and the texture has no PNG or JPEG \"source\" (" + field +
               ")");
    if (texture.extensions.count("EXT_texture_webp"))
      fail(at(textureField, "extensions.EXT_texture_webp"), "{...}",
           "WebP textures are not supported (only PNG and JPEG), and the texture has no PNG or "
           "JPEG \"source\" (" +
               field + ")");
    warn_(textureField + " has no source: " + field + " is drawn without it");
    return std::nullopt;
  }
  if (static_cast<std::size_t>(texture.source) >= model_.images.size())
    fail(at(textureField, "source"), std::to_string(texture.source),
         "no such image (the file has " + std::to_string(model_.images.size()) + ")");
  TextureBinding binding;
  binding.sampler = sampler(texture.sampler, textureField);
  binding.texCoord = use.texCoord;
  binding.transform = use.transform;
  Pending& pending = pending_[texture.source];
  if (!pending.image) {
    if (decoded_) fail(field, "", "internal: an image was bound after the images were decoded");
    pending.image = std::make_shared<TextureImage>();
    const tg::Image& image = model_.images[static_cast<std::size_t>(texture.source)];
    pending.image->name = at(std::string("images"), static_cast<std::size_t>(texture.source));
    if (!image.name.empty())
      pending.image->name += " (\"" + image.name + "\")";
    else if (!image.uri.empty() && !startsWith(image.uri, "data:"))
      pending.image->name += " (\"" + image.uri + "\")";
    pending.usedBy = at(textureField, "source") + " of " + field;
  }
  binding.image = pending.image;
  return binding;
}

// Where image `index`'s bytes are: its buffer view, the data URI tinygltf decoded, or its file.
void TextureTable::locate(int index, Pending& pending) {
  const tg::Image& image = model_.images[static_cast<std::size_t>(index)];
  const std::string field = at(std::string("images"), static_cast<std::size_t>(index));
  const std::string usedBy = " (" + pending.usedBy + ")";
  if (image.bufferView >= 0) {
    pending.field = at(field, "bufferView");
    pending.value = std::to_string(image.bufferView);
    if (static_cast<std::size_t>(image.bufferView) >= model_.bufferViews.size())
      fail(pending.field, pending.value, "no such buffer view" + usedBy);
    const tg::BufferView& view = model_.bufferViews[static_cast<std::size_t>(image.bufferView)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size())
      fail(pending.field, pending.value, "its buffer view names no buffer" + usedBy);
    const std::vector<unsigned char>& data =
        model_.buffers[static_cast<std::size_t>(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
      fail(pending.field, pending.value,
           "the buffer view lies past the end of its buffer (" + std::to_string(data.size()) +
               " bytes)" + usedBy);
    pending.bytes = data.data() + view.byteOffset;
    pending.size = view.byteLength;
    return;
  }
  pending.field = at(field, "uri");
  const EmbeddedImage* embedded = static_cast<std::size_t>(index) < embedded_.size() &&
                                          embedded_[static_cast<std::size_t>(index)].present
                                      ? &embedded_[static_cast<std::size_t>(index)]
                                      : nullptr;
  if (embedded) {
    // tinygltf keeps only the MIME type of the data URIs it decodes (not their text).
    pending.value =
        (embedded->mimeType.empty() ? std::string("a data URI")
                                    : "\"data:" + embedded->mimeType + ";base64,...\"") +
        " (" + std::to_string(embedded->bytes.size()) + " bytes)";
    pending.bytes = embedded->bytes.data();
    pending.size = embedded->bytes.size();
    return;
  }
  const std::string& uri = image.uri;
  pending.value = quotedUri(uri);
  if (uri.empty()) fail(pending.field, "\"\"", "an image needs a uri or a bufferView" + usedBy);
  if (startsWith(uri, "data:")) {
    // tinygltf decodes only the data URIs it knows (image/png, image/jpeg, ...); the rest stay.
    if (startsWith(uri, "data:image/ktx2"))
      fail(pending.field, pending.value, kKtx2Refusal + usedBy);
    fail(pending.field, pending.value,
         "not an image Facet reads: image data URIs must be data:image/png;base64,... or "
         "data:image/jpeg;base64,..." +
             usedBy);
  }
  std::string why;
  if (!guard_.readImageFile(percentDecode(uri), pending.fileBytes, why))
    fail(pending.field, pending.value, why + usedBy);
  pending.bytes = pending.fileBytes.data();
  pending.size = pending.fileBytes.size();
}

void TextureTable::decodeImages() {
  decoded_ = true;
  if (pending_.empty()) return;
  const GltfLimits& limits = options_.limits;
  TextureLimits perImage;
  perImage.maxSide = limits.maxTextureSide;
  perImage.maxTexels = limits.maxTextureTexels;
  std::uint64_t texels = 0;
  // The bytes of every image and their headers, in file order, before any pixel is decoded.
  for (auto& [index, pending] : pending_) {
    locate(index, pending);
    const std::string usedBy = " (" + pending.usedBy + ")";
    const tg::Image& image = model_.images[static_cast<std::size_t>(index)];
    const EncodedImageType type = encodedImageType(pending.bytes, pending.size);
    if (type == EncodedImageType::Ktx2 || image.mimeType == "image/ktx2")
      fail(pending.field, pending.value, kKtx2Refusal + usedBy);
    EncodedImageHeader header;
    try {
      header = readImageHeader(pending.bytes, pending.size);
    } catch (const TextureDecodeError& e) {
      fail(pending.field, pending.value, e.what() + usedBy);
    }
    const std::string expected = type == EncodedImageType::Png ? "image/png" : "image/jpeg";
    if (!image.mimeType.empty() && image.mimeType != expected)
      warn_(at(std::string("images"), static_cast<std::size_t>(index)) + ".mimeType = \"" +
            image.mimeType + "\", but the bytes are " + toString(type) + ": read as " +
            toString(type));
    if (const auto problem = textureSizeProblem(header, perImage))
      fail(pending.field, pending.value, *problem + usedBy);
    texels += static_cast<std::uint64_t>(header.width) * static_cast<std::uint64_t>(header.height);
    if (texels > limits.maxTotalTexels)
      fail(pending.field, pending.value,
           "the model's textures exceed the limit of " + std::to_string(limits.maxTotalTexels) +
               " texels in all" + usedBy);
  }

  std::vector<Pending*> work;
  for (auto& [index, pending] : pending_) work.push_back(&pending);
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threadCount = std::min<std::size_t>(hardware, work.size());
  std::atomic<std::size_t> next{0};
  auto decodeSome = [&] {
    for (std::size_t i = next++; i < work.size(); i = next++) {
      Pending& p = *work[i];
      try {
        *p.image = decodeTexture(p.bytes, p.size, p.image->name, perImage);
      } catch (const std::exception& e) {
        p.error = e.what();
      }
    }
  };
  std::vector<std::thread> threads;
  try {
    for (std::size_t t = 1; t < threadCount; ++t) threads.emplace_back(decodeSome);
  } catch (const std::system_error&) {
    // No more threads to be had: those started and this one share the rest.
  }
  decodeSome();
  for (std::thread& thread : threads) thread.join();
  for (auto& [index, pending] : pending_) {
    if (!pending.error.empty())
      fail(pending.field, pending.value, pending.error + " (" + pending.usedBy + ")");
    pending.fileBytes = {};
  }
}

}  // namespace facet::gltf
