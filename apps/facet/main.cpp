// facet: the headless renderer. Renders a scene file (or the embedded default scene) to an image.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "command_line.hpp"
#include "exit_codes.hpp"
#include "facet/auto_method.hpp"
#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "facet/image.hpp"
#include "facet/limits.hpp"
#include "facet/renderer.hpp"
#include "facet/scene_loader.hpp"
#include "facet/strict_json.hpp"

namespace {

using facet::cli::badFlag;
using facet::cli::parseInteger;
using facet::cli::parseNumber;
using facet::cli::parseSize;

using facet::cli::kExitFailure;
using facet::cli::kExitOk;

constexpr const char* kUsage = R"(usage: facet [SCENE.json | MODEL.gltf | MODEL.glb] [options]

Renders SCENE.json or a glTF 2.0 model (or, without one, the embedded default scene) headless and
writes an image.

options:
  -o, --output PATH      image to write (default: <scene name>.png; .png, .exr, .jpg, .tif)
  -s, --size WxH         image size in pixels (default 1024x512 for the default scene, else 512x512)
  -m, --method METHOD    flat | gouraud | phong: overrides every object's method; auto: per
                         object the cheapest method and tessellation predicted within
                         --tolerance (docs/STUDY.md), printed per object
      --tolerance E      for --method auto: the error allowed, p99 in 1/255 (default 4)
      --outline-tolerance PX  for --method auto: how far the polygonal outline may lie from the
                         true surface's, in pixels (default 0.5); both figures are printed
  -f, --format FORMAT    rgba8 (default, no gamma) | srgb8 | float (use with .exr)
      --background R,G,B[,A]  the background colour, each in [0, 1] (default: the scene's)
      --samples 1|4      samples per pixel: 4 is multisampling, smoother edges (default: the
                         scene file's "samples", else 1)
  -d, --device SEL       Vulkan device by index or name substring (default: $FACET_DEVICE,
                         else lavapipe); the choice is printed
      --validation       enable the Khronos validation layer; any message fails the run
      --print-scene      print the embedded default scene's JSON and exit
  -q, --quiet            print nothing but errors

glTF (docs/GLTF.md; the options also apply to glTF models placed by a scene file):
      --scene NAME|INDEX   the glTF scene to draw (default: the file's, else the first)
      --camera NAME|INDEX  the glTF camera to view from (default: the first in the scene, else
                           one that frames the model)
      --normals flat|smooth  normals where a primitive has none (default flat, as glTF says)
      --crease DEGREES     smooth normals keep an edge where faces meet at more (default 45)
      --light-falloff lecture|gltf  spot and range falloff of the file's lights (default lecture)
      --allow-root DIR     external buffers may also be read from DIR (repeatable)
  -h, --help             this text

exit status: 0 written, 1 Vulkan/device failure (nothing written), 2 bad input (the message names
file, field, value), 5 out of memory; the same in every Facet tool (README.md, "Exit status")
)";

struct Options {
  std::optional<std::string> scene;
  std::optional<std::string> output;
  std::optional<std::pair<int, int>> size;
  std::optional<facet::ShadingMethod> method;
  bool autoMethod = false;
  std::optional<double> tolerance;
  std::optional<double> outlineTolerance;
  std::optional<int> samples;
  std::optional<glm::vec4> background;
  std::optional<facet::OutputFormat> format;  // default: sRGB for glTF input, else rgba8
  std::string device;
  bool validation = false;
  bool quiet = false;
  bool printScene = false;
  facet::GltfOptions gltf;
};

Options parse(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) badFlag(arg, "", "needs a value");
      return argv[++i];
    };
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(kExitOk);
    } else if (arg == "-o" || arg == "--output") {
      options.output = value();
      if (const auto problem = facet::outputPathProblem(*options.output))
        badFlag(arg, *options.output, *problem);
    } else if (arg == "-s" || arg == "--size") {
      options.size = parseSize(arg, value());
    } else if (arg == "-m" || arg == "--method") {
      const std::string text = value();
      options.autoMethod = text == "auto";
      options.method = facet::parseShadingMethod(text);
      if (!options.method && !options.autoMethod)
        badFlag(arg, text, "expected flat, gouraud, phong or auto");
    } else if (arg == "--tolerance") {
      const std::string text = value();
      const double tolerance = parseNumber(arg, text);
      if (!(tolerance > 0.0)) badFlag(arg, text, "expected a positive number (p99 error in 1/255)");
      options.tolerance = tolerance;
    } else if (arg == "--outline-tolerance") {
      const std::string text = value();
      const double tolerance = parseNumber(arg, text);
      if (!(tolerance > 0.0)) badFlag(arg, text, "expected a positive number (pixels)");
      options.outlineTolerance = tolerance;
    } else if (arg == "--background") {
      const std::string text = value();
      // R,G,B or R,G,B,A, each in [0, 1].
      std::vector<std::string> parts(1);
      for (char c : text) {
        if (c == ',')
          parts.emplace_back();
        else
          parts.back().push_back(c);
      }
      if (parts.size() != 3 && parts.size() != 4) badFlag(arg, text, "expected R,G,B or R,G,B,A");
      glm::vec4 colour(0.0f, 0.0f, 0.0f, 1.0f);
      for (std::size_t k = 0; k < parts.size(); ++k) {
        const double c = parseNumber(arg, parts[k]);
        if (!(c >= 0.0 && c <= 1.0)) badFlag(arg, text, "each component must be in [0, 1]");
        colour[static_cast<glm::length_t>(k)] = static_cast<float>(c);
      }
      options.background = colour;
    } else if (arg == "--samples") {
      const std::string text = value();
      options.samples = static_cast<int>(parseInteger(arg, text, 1, 4));
      if (*options.samples != 1 && *options.samples != 4) badFlag(arg, text, "expected 1 or 4");
    } else if (arg == "-f" || arg == "--format") {
      const std::string text = value();
      if (text == "rgba8")
        options.format = facet::OutputFormat::Rgba8;
      else if (text == "srgb8")
        options.format = facet::OutputFormat::Rgba8Srgb;
      else if (text == "float")
        options.format = facet::OutputFormat::Rgba32F;
      else
        badFlag(arg, text, "expected rgba8, srgb8 or float");
    } else if (arg == "-d" || arg == "--device") {
      options.device = value();
    } else if (arg == "--validation") {
      options.validation = true;
    } else if (arg == "--print-scene") {
      options.printScene = true;
    } else if (arg == "-q" || arg == "--quiet") {
      options.quiet = true;
    } else if (arg == "--scene") {
      options.gltf.scene = value();
    } else if (arg == "--camera") {
      options.gltf.camera = value();
    } else if (arg == "--normals") {
      const std::string text = value();
      if (text == "flat")
        options.gltf.missingNormals = facet::GltfNormals::Flat;
      else if (text == "smooth")
        options.gltf.missingNormals = facet::GltfNormals::Smooth;
      else
        badFlag(arg, text, "expected flat or smooth");
    } else if (arg == "--crease") {
      const std::string text = value();
      const auto degrees = parseInteger(arg, text);
      if (degrees < 0 || degrees > 180) badFlag(arg, text, "expected 0 to 180 degrees");
      options.gltf.creaseAngleDegrees = static_cast<float>(degrees);
    } else if (arg == "--light-falloff") {
      const std::string text = value();
      if (text == "lecture")
        options.gltf.lightFalloff = facet::LightFalloff::Lecture;
      else if (text == "gltf")
        options.gltf.lightFalloff = facet::LightFalloff::Gltf;
      else
        badFlag(arg, text, "expected lecture or gltf");
    } else if (arg == "--allow-root") {
      options.gltf.allowedRoots.emplace_back(value());
    } else if (!arg.empty() && arg[0] == '-') {
      badFlag(arg, arg, "unknown option (see --help)");
    } else if (options.scene) {
      badFlag("SCENE", arg, "only one scene file may be given");
    } else {
      options.scene = arg;
    }
  }
  if (options.tolerance && !options.autoMethod)
    badFlag("--tolerance", std::to_string(*options.tolerance), "needs --method auto");
  if (options.outlineTolerance && !options.autoMethod)
    badFlag("--outline-tolerance", std::to_string(*options.outlineTolerance),
            "needs --method auto");
  return options;
}

int run(int argc, char** argv) {
  const Options options = parse(argc, argv);
  if (options.printScene) {
    std::fputs(facet::defaultSceneJson().c_str(), stdout);
    return kExitOk;
  }
  facet::Scene scene;
  // A FIFO or a device given as the input would block or never end: refused before opening.
  if (options.scene) {
    if (const auto problem = facet::specialFileProblem(*options.scene, "scene or glTF file"))
      throw facet::InputError(*options.scene, "file", *options.scene, *problem);
  }
  facet::RendererOptions rendererOptions;
  rendererOptions.device = options.device;
  rendererOptions.validation = options.validation;
  rendererOptions.printDevice = !options.quiet;
  // Counted here rather than by the renderer, so that what the layer reports while the device
  // and the instance are destroyed (a leak, a misuse at teardown) fails the run too: the image
  // is written only after the renderer is gone and nothing was reported.
  auto validationMessages = std::make_shared<std::atomic<unsigned long long>>(0);
  rendererOptions.onValidationMessage = [validationMessages](const std::string& message) {
    validationMessages->fetch_add(1);
    std::fprintf(stderr, "facet: validation: %s\n", message.c_str());
  };
  // For a glTF the device starts while the model loads (its textures decode meanwhile); bad
  // input is still what is reported, the renderer only asked for once the model is good.
  std::optional<std::future<facet::Renderer>> starting;
  if (options.scene && facet::isGltfPath(*options.scene)) {
    facet::preloadImageIo();  // the textures decode through the image module: load it meanwhile
    starting = std::async(std::launch::async,
                          [rendererOptions] { return facet::Renderer(rendererOptions); });
  }
  if (options.scene && facet::isGltfPath(*options.scene)) {
    facet::GltfModel model = facet::loadGltf(*options.scene, options.gltf);
    if (!options.quiet) {
      for (const std::string& warning : model.warnings)
        std::fprintf(stderr, "facet: note: %s\n", warning.c_str());
    }
    scene = std::move(model.scene);
  } else {
    scene =
        options.scene ? facet::loadSceneFile(*options.scene, options.gltf) : facet::defaultScene();
  }

  facet::RenderSettings settings;
  if (options.size) {
    settings.width = options.size->first;
    settings.height = options.size->second;
  } else if (!options.scene) {
    settings.width = 1024;
    settings.height = 512;
  }
  settings.method = options.method;
  // glTF models are authored in linear colour: their images are sRGB-encoded for display unless
  // -f says otherwise. Scene files keep the shading value itself (no gamma), as the lecture does.
  const bool gltfInput = options.scene && facet::isGltfPath(*options.scene);
  settings.format = options.format.value_or(gltfInput ? facet::OutputFormat::Rgba8Srgb
                                                      : facet::OutputFormat::Rgba8);
  settings.samples = options.samples.value_or(scene.samples);
  if (options.background) scene.background = *options.background;
  if (options.autoMethod) {
    const facet::AutoTolerances tolerance{
        options.tolerance.value_or(4.0),
        options.outlineTolerance.value_or(facet::kDefaultOutlineTolerancePx)};
    const auto choices =
        facet::chooseAutomatically(scene, settings.width, settings.height, tolerance);
    facet::applyChoices(scene, choices);
    for (const facet::AutoChoice& choice : choices) {
      if (!options.quiet)
        std::fprintf(stderr, "facet: auto: %s\n",
                     facet::describeChoice(scene, choice, tolerance).c_str());
    }
  }

  const std::string stem =
      options.scene ? std::filesystem::path(*options.scene).stem().string() : "facet-default";
  std::filesystem::path output = options.output.value_or(
      stem + (settings.format == facet::OutputFormat::Rgba32F ? ".exr" : ".png"));
  // Memory: the image and the scene's meshes within the budget of one image (docs/LIMITS.md).
  const std::uint64_t imageBytes =
      facet::imageMemoryBytes(settings.width, settings.height, settings.format, settings.samples);
  const std::uint64_t meshBytes = facet::sceneMeshMemoryBytes(scene);
  if (imageBytes + meshBytes > facet::kImageMemoryBudget)
    badFlag("--size", std::to_string(settings.width) + "x" + std::to_string(settings.height),
            "needs about " + facet::mebibytes(imageBytes + meshBytes) + " (" +
                facet::mebibytes(imageBytes) + " for the image, " + facet::mebibytes(meshBytes) +
                " for the meshes); one image may use at most " +
                facet::mebibytes(facet::kImageMemoryBudget) + " (docs/LIMITS.md)");
  // Whether the image can be written at all is known before rendering.
  if (const auto problem = facet::outputPathProblem(std::filesystem::absolute(output).string()))
    badFlag("--output", output.string(), *problem);
  if (const auto problem = facet::outputFormatProblem(output, settings.format))
    badFlag(options.output ? "--output" : "--format", output.string(),
            *problem + " (-f float writes .exr by default)");
  // EXR, JPEG, TIFF: the image module loads while the device starts (PNG needs none).
  if (facet::writeNeedsImageModule(output, settings.format)) facet::preloadImageIo();

  facet::Image image;
  facet::FrameStats stats;
  {
    facet::Renderer renderer = starting ? starting->get() : facet::Renderer(rendererOptions);
    image = renderer.render(scene, settings);
    stats = renderer.lastFrameStats();
  }
  if (validationMessages->load() > 0) {
    std::fprintf(stderr, "facet: %llu validation message(s); not writing %s\n",
                 validationMessages->load(), output.string().c_str());
    return kExitFailure;
  }
  facet::writeImage(output, image);
  if (!options.quiet) {
    std::fprintf(stderr,
                 "facet: %dx%d, %llu triangles, %d pipeline(s) built in %.1f ms, frame %.1f ms\n",
                 settings.width, settings.height, static_cast<unsigned long long>(stats.triangles),
                 stats.pipelinesCreated, stats.pipelineCreationMs, stats.gpuMs);
    std::printf("%s\n", std::filesystem::absolute(output).string().c_str());
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto done = facet::cli::handleVersion(argc, argv, "facet")) return *done;
  return facet::cli::runMain("facet", [&] { return run(argc, argv); });
}
