// facet_bench: ms per frame for each method on the lecture sphere (see docs/BENCHMARKS.md),
// first-frame time (pipeline creation, i.e. shader compilation) reported apart, medians of
// repeated runs. Prints one JSON object per configuration, one per line.
//
// usage: facet_bench [--sizes 512,1024] [--seg 64] [--frames 30] [--repeats 5] [--methods ...]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "exit_codes.hpp"
#include "facet/errors.hpp"
#include "facet/renderer.hpp"
#include "facet/scene.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');) parts.push_back(part);
  return parts;
}

// The lecture sphere of the peer (peer_gl.py beside this file), exactly as the peer renders it.
facet::Scene lectureSphere(int segments) {
  facet::Scene scene;
  scene.camera.position = {0.0f, 0.0f, 3.0f};
  scene.camera.fovYDegrees = 45.0f;
  scene.camera.nearPlane = 0.1f;
  scene.camera.farPlane = 100.0f;
  facet::Light light;
  light.position = {2.0f, 2.0f, 1.0f, 1.0f};
  light.attachment = facet::LightAttachment::Camera;
  light.ambient = light.diffuse = light.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  scene.lights.push_back(light);
  facet::Object sphere;
  sphere.shape.kind = facet::ShapeKind::Sphere;
  sphere.shape.segments = segments;
  sphere.shape.rings = segments / 2;
  sphere.mesh = facet::buildMesh(sphere.shape);
  sphere.material.ambient = {0.1f, 0.1f, 0.1f, 1.0f};
  sphere.material.diffuse = {0.8f, 0.3f, 0.2f, 1.0f};
  sphere.material.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  sphere.material.shininess = 100.0f;
  scene.objects.push_back(sphere);
  return scene;
}

int run(int argc, char** argv) {
  std::vector<int> sizes = {512, 1024};
  std::vector<std::string> methods = {"flat", "gouraud", "phong"};
  int segments = 64;
  int frames = 30;
  int repeats = 5;
  std::string device;
  facet::FlatStrategy flatStrategy = facet::FlatStrategy::Automatic;
  bool cullHidden = true;
  bool keepAllocatorMemory = true;  // glibc's default trimming with "default"
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc)
        throw facet::InputError("<command line>", arg, "(missing)", "needs a value");
      return argv[++i];
    };
    if (arg == "--sizes") {
      sizes.clear();
      for (const auto& s : split(next())) sizes.push_back(std::stoi(s));
    } else if (arg == "--methods") {
      methods = split(next());
    } else if (arg == "--seg") {
      segments = std::stoi(next());
    } else if (arg == "--frames") {
      frames = std::stoi(next());
    } else if (arg == "--repeats") {
      repeats = std::stoi(next());
    } else if (arg == "--flat") {
      const std::string strategy = next();
      if (strategy == "auto")
        flatStrategy = facet::FlatStrategy::Automatic;
      else if (strategy == "pull")
        flatStrategy = facet::FlatStrategy::VertexPulling;
      else if (strategy == "geometry")
        flatStrategy = facet::FlatStrategy::GeometryStage;
      else
        throw facet::InputError("<command line>", "--flat", strategy,
                                "expected auto, pull or geometry");
    } else if (arg == "--cull-hidden") {
      const std::string value = next();
      if (value != "on" && value != "off")
        throw facet::InputError("<command line>", "--cull-hidden", value, "expected on or off");
      cullHidden = value == "on";
    } else if (arg == "--allocator") {
      const std::string value = next();
      if (value != "keep" && value != "default")
        throw facet::InputError("<command line>", "--allocator", value, "expected keep or default");
      keepAllocatorMemory = value == "keep";
    } else if (arg == "--device") {
      device = next();
    } else if (arg == "-h" || arg == "--help") {
      std::puts(
          "usage: facet_bench [--sizes 512,1024] [--methods flat,gouraud,phong] [--seg 64]"
          " [--frames 30] [--repeats 5] [--flat auto|pull|geometry] [--cull-hidden on|off]"
          " [--allocator keep|default] [--device SEL]\n"
          "exit status: 0 done, 1 Vulkan/device failure, 2 bad input, 5 out of memory; the same "
          "in every Facet tool (README.md, \"Exit status\")");
      return facet::cli::kExitOk;
    } else {
      throw facet::InputError("<command line>", arg, arg, "unknown option");
    }
  }

  const facet::Scene scene = lectureSphere(segments);
  for (const std::string& name : methods) {
    const std::optional<facet::ShadingMethod> method = facet::parseShadingMethod(name);
    if (!method)
      throw facet::InputError("<command line>", "--methods", name, "expected flat, gouraud, phong");
    for (int size : sizes) {
      facet::RendererOptions options;
      options.device = device;
      options.flatStrategy = flatStrategy;
      options.keepAllocatorMemory = keepAllocatorMemory;
      // A fresh renderer per configuration, so the first frame pays for its pipeline.
      const auto createStart = Clock::now();
      facet::Renderer renderer(options);
      const double createMs =
          std::chrono::duration<double, std::milli>(Clock::now() - createStart).count();
      facet::RenderSettings settings;
      settings.width = settings.height = size;
      settings.method = *method;
      settings.cullHiddenFaces = cullHidden;
      const auto firstStart = Clock::now();
      renderer.render(scene, settings);
      const double firstMs =
          std::chrono::duration<double, std::milli>(Clock::now() - firstStart).count();
      const double pipelineMs = renderer.lastFrameStats().pipelineCreationMs;
      for (int w = 0; w < 3; ++w) renderer.render(scene, settings);  // warm-up

      std::vector<double> drawRuns, fullRuns;
      for (int r = 0; r < repeats; ++r) {
        auto start = Clock::now();
        for (int f = 0; f < frames; ++f) renderer.renderOnly(scene, settings);
        drawRuns.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count() /
                           frames);
        start = Clock::now();
        for (int f = 0; f < frames; ++f) renderer.render(scene, settings);
        fullRuns.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count() /
                           frames);
      }
      std::printf(
          "{\"renderer\":\"facet\",\"device\":\"%s\",\"method\":\"%s\",\"flat\":\"%s\","
          "\"size\":%d,"
          "\"triangles\":%llu,\"draw_ms\":%.3f,\"draw_readback_ms\":%.3f,\"first_frame_ms\":%.1f,"
          "\"pipeline_ms\":%.1f,\"renderer_create_ms\":%.1f,\"frames\":%d,\"repeats\":%d,"
          "\"cull_hidden\":%s}\n",
          renderer.deviceName().c_str(), name.c_str(),
          renderer.flatStrategy() == facet::FlatStrategy::GeometryStage ? "geometry" : "pull", size,
          static_cast<unsigned long long>(renderer.lastFrameStats().triangles), median(drawRuns),
          median(fullRuns), firstMs, pipelineMs, createMs, frames, repeats,
          renderer.lastFrameStats().hiddenFacesCulled > 0 ? "true" : "false");
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto done = facet::cli::handleVersion(argc, argv, "facet_bench")) return *done;
  return facet::cli::runMain("facet_bench", [&] { return run(argc, argv); });
}
