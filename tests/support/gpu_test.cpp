#include "gpu_test.hpp"

#include <mutex>

namespace facet::test {
namespace {

std::mutex& messageMutex() {
  static std::mutex mutex;
  return mutex;
}
std::vector<std::string>& messages() {
  static std::vector<std::string> list;
  return list;
}

}  // namespace

Renderer& sharedRenderer() {
  // The message store is built before the renderer, so it outlives it: messages sent while the
  // device is torn down at exit still land somewhere valid.
  messageMutex();
  messages();
  static Renderer renderer([] {
    RendererOptions options;
    options.validation = true;
    // Textures are sampled by docs/SHADING_MODEL.md's rule, which the reference repeats;
    // anisotropic filtering is the device's own (surface_test checks it separately).
    options.maxAnisotropy = 1.0f;
    options.onValidationMessage = [](const std::string& message) {
      std::lock_guard lock(messageMutex());
      messages().push_back(message);
    };
    return options;
  }());
  return renderer;
}

std::vector<std::string> takeValidationMessages() {
  std::lock_guard lock(messageMutex());
  std::vector<std::string> taken;
  taken.swap(messages());
  return taken;
}

void GpuTest::SetUp() {
  sharedRenderer();
  const auto before = takeValidationMessages();
  ASSERT_TRUE(before.empty()) << "validation message before the test: " << before.front();
}

void GpuTest::TearDown() {
  for (const std::string& message : takeValidationMessages())
    ADD_FAILURE() << "validation message: " << message;
}

Image GpuTest::render(const Scene& scene, int width, int height,
                      std::optional<ShadingMethod> method, OutputFormat format, int samples) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.method = method;
  settings.format = format;
  settings.samples = samples;
  return renderer().render(scene, settings);
}

Image GpuTest::renderAndCompare(const Scene& scene, int width, int height,
                                std::optional<ShadingMethod> method, OutputFormat format,
                                int samples) {
  Image image = render(scene, width, height, method, format, samples);
  const oracle::ReferenceImage expected =
      oracle::renderReference(scene, width, height, method, format, samples);
  EXPECT_TRUE(matchesReference(image, expected));
  return image;
}

}  // namespace facet::test
