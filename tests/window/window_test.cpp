// The real window under Xvfb: facet_view plays a script (key presses, drags, resizes, a
// minimise), writes each presented frame as read back from the swapchain, and the scene it drew
// beside it. Each screenshot must be the headless renderer's image of that scene, byte for byte
// (the swapchain is UNORM and the blit is 1:1), and must match the CPU reference with the
// suite's tolerances; each key must have done what it says to the scene. Validation is on in
// the window (any message fails the run) and in this process's headless renders.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/scene_loader.hpp"
#include "gpu_test.hpp"
#include "tiny_model.hpp"

namespace facet::test {
namespace {

struct ViewerRun {
  int exitCode = -1;
  std::string output;  // stdout and stderr
  std::filesystem::path dir;
};

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::filesystem::path runFolder() {
  return std::filesystem::current_path() / "window-runs" / currentTestName();
}

// Runs `command` (stderr into stdout); returns its exit status and appends its output.
int runCommand(const std::string& command, std::string& output) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return -1;
  char buffer[4096];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, got);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs facet_view in a fresh X server of its own with `script`; `extra` are more arguments.
// `prepare` may put files into the run's (fresh) folder first.
ViewerRun runViewer(const std::string& script, const std::string& extra = "",
                    const std::function<void(const std::filesystem::path&)>& prepare = {}) {
  ViewerRun run;
  run.dir = runFolder();
  std::filesystem::remove_all(run.dir);
  std::filesystem::create_directories(run.dir);
  if (prepare) prepare(run.dir);
  const std::filesystem::path scriptPath = run.dir / "script.txt";
  std::ofstream(scriptPath) << script;
  const std::string command = quoted(FACET_XVFB_SH) + " " + quoted(FACET_VIEW_BINARY) +
                              " --validation --script " + quoted(scriptPath.string()) +
                              " --output-dir " + quoted(run.dir.string()) + " " + extra;
  run.exitCode = runCommand(command, run.output);
  return run;
}

// A screenshot and the scene the window drew for it.
struct Shot {
  Image image;
  Scene scene;
};

Shot loadShot(const ViewerRun& run, const std::string& name) {
  Shot shot;
  shot.image = readImage(run.dir / (name + ".png"));
  shot.scene = loadSceneFile(run.dir / (name + ".json"));
  return shot;
}

// The number just before `suffix` in `output` ("14 frames presented" -> 14), or -1.
long long countBefore(const std::string& output, const std::string& suffix) {
  const std::size_t at = output.find(suffix);
  if (at == std::string::npos) return -1;
  std::size_t begin = at;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(output[begin - 1]))) --begin;
  return begin == at ? -1 : std::stoll(output.substr(begin, at - begin));
}

// Whether `line` is `pieces` in order with only the characters of a number between them.
bool matchesWithFigures(const std::string& line, const std::vector<std::string>& pieces) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const std::size_t found = line.find(pieces[i], at);
    if (found == std::string::npos) return false;
    const std::string gap = line.substr(at, found - at);
    if (i == 0 ? found != 0 : gap.empty()) return false;
    for (char c : gap)
      if (!std::isdigit(static_cast<unsigned char>(c)) && c != '.' && c != ',') return false;
    at = found + pieces[i].size();
  }
  return at == line.size();
}

std::string lineStarting(const std::string& output, const std::string& prefix) {
  const std::size_t at = output.find(prefix);
  if (at == std::string::npos) return {};
  const std::size_t end = output.find('\n', at);
  return output.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

std::size_t differingPixels(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return static_cast<std::size_t>(-1);
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.bytes.size(); i += 4)
    if (a.bytes[i] != b.bytes[i] || a.bytes[i + 1] != b.bytes[i + 1] ||
        a.bytes[i + 2] != b.bytes[i + 2] || a.bytes[i + 3] != b.bytes[i + 3])
      ++count;
  return count;
}

glm::dvec3 eyeSpacePosition(const Scene& scene, std::size_t light) {
  const EyeSpaceLight eye = toEyeSpace(scene, scene.lights.at(light));
  return glm::dvec3(eye.position);
}

glm::dvec3 worldPosition(const Scene& scene, std::size_t light) {
  const glm::dvec4 eye = toEyeSpace(scene, scene.lights.at(light)).position;
  return glm::dvec3(glm::inverse(glm::dmat4(scene.camera.view())) * eye);
}

// The CPU reference, with the pixels on a spot light's cone boundary counted as edge pixels.
// The shading model is discontinuous there (inside the cutoff the light counts, outside it does
// not), so a pixel centre within float rounding of the cone goes either way, exactly as a pixel
// centre on a triangle edge does. Such a pixel is one whose reference value changes when the
// cutoff moves by 0.02 degrees either way.
oracle::ReferenceImage referenceWithConeBoundaries(const Scene& scene, int width, int height) {
  oracle::ReferenceImage expected = oracle::renderReference(scene, width, height);
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    if (!scene.lights[l].spot()) continue;
    for (const float delta : {-0.02f, 0.02f}) {
      Scene nudged = scene;
      nudged.lights[l].spotCutoffDegrees =
          std::clamp(nudged.lights[l].spotCutoffDegrees + delta, 0.0f, 90.0f);
      const oracle::ReferenceImage other = oracle::renderReference(nudged, width, height);
      for (std::size_t i = 0; i < expected.nearEdge.size(); ++i)
        for (std::size_t c = 0; c < 4; ++c)
          if (other.rgba8[i * 4 + c] != expected.rgba8[i * 4 + c]) expected.nearEdge[i] = 1;
    }
  }
  return expected;
}

class WindowTest : public GpuTest {
 protected:
  // The window's frame against the headless renderer's image of the same scene and size, and
  // against the CPU reference.
  void expectHeadlessAndReference(const Shot& shot, const std::string& name) {
    SCOPED_TRACE(name);
    ASSERT_GT(shot.image.width, 0);
    const Image headless = render(shot.scene, shot.image.width, shot.image.height);
    EXPECT_EQ(differingPixels(shot.image, headless), 0u)
        << "the window's frame differs from the headless image of the same scene";
    const oracle::ReferenceImage expected =
        referenceWithConeBoundaries(shot.scene, shot.image.width, shot.image.height);
    EXPECT_TRUE(matchesReference(shot.image, expected));
    // The cone-boundary allowance covers a thin curve, not the picture.
    const oracle::ReferenceImage plain =
        oracle::renderReference(shot.scene, shot.image.width, shot.image.height);
    const auto edges = [](const oracle::ReferenceImage& r) {
      return std::count(r.nearEdge.begin(), r.nearEdge.end(), std::uint8_t{1});
    };
    EXPECT_LE(edges(expected) - edges(plain), 2 * (shot.image.width + shot.image.height))
        << "pixels on a spot light's cone boundary";
  }

  void expectCleanRun(const ViewerRun& run) {
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.output.find("validation"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("screenshots read from the swapchain"), std::string::npos)
        << run.output;
  }
};

TEST_F(WindowTest, SwitchingMethodsByKeyDrawsWhatTheHeadlessRendererDraws) {
  const ViewerRun run = runViewer(
      "wait 2\n"
      "screenshot own\n"
      "key f\nscreenshot flat\n"
      "key g\nscreenshot gouraud\n"
      "key p\nscreenshot phong\n"
      "key 0\nscreenshot own_again\n",
      "--size 160x96");
  expectCleanRun(run);
  const Scene initial = defaultScene();
  const Shot own = loadShot(run, "own");
  const Shot flat = loadShot(run, "flat");
  const Shot gouraud = loadShot(run, "gouraud");
  const Shot phong = loadShot(run, "phong");
  const Shot ownAgain = loadShot(run, "own_again");
  for (const auto& [shot, name] : {std::pair{&own, "own"},
                                   {&flat, "flat"},
                                   {&gouraud, "gouraud"},
                                   {&phong, "phong"},
                                   {&ownAgain, "own_again"}}) {
    EXPECT_EQ(shot->image.width, 160);
    EXPECT_EQ(shot->image.height, 96);
    expectHeadlessAndReference(*shot, name);
  }
  // What each key did to the scene: every object's method, and nothing else changed.
  ASSERT_EQ(flat.scene.objects.size(), initial.objects.size());
  for (std::size_t i = 0; i < initial.objects.size(); ++i) {
    EXPECT_EQ(own.scene.objects[i].method, initial.objects[i].method);
    EXPECT_EQ(flat.scene.objects[i].method, ShadingMethod::Flat);
    EXPECT_EQ(gouraud.scene.objects[i].method, ShadingMethod::Gouraud);
    EXPECT_EQ(phong.scene.objects[i].method, ShadingMethod::Phong);
    EXPECT_EQ(ownAgain.scene.objects[i].method, initial.objects[i].method);
    EXPECT_EQ(flat.scene.objects[i].model, initial.objects[i].model);
  }
  // The title bar's figures.
  EXPECT_TRUE(matchesWithFigures(
      lineStarting(run.output, "facet_view: title: "),
      {"facet_view: title: facet_view: scene's methods | moves camera | light 1/2 world | object "
       "flat_sphere (shininess 80) | ",
       " ms (median), ", " fps | ", " triangles | tess +0 (x1) | h: help"}))
      << run.output;
  // The three methods look different (the default scene is made to show it) ...
  EXPECT_GT(differingPixels(flat.image, gouraud.image), 200u);
  EXPECT_GT(differingPixels(gouraud.image, phong.image), 200u);
  EXPECT_GT(differingPixels(flat.image, phong.image), 200u);
  // ... and going back to the scene's own methods gives the first frame again.
  EXPECT_EQ(differingPixels(own.image, ownAgain.image), 0u);
}

// The lecture's cases: a light fixed in the world while the camera moves, a light moving alone,
// a light carried by the camera, and a light carried by an object.
TEST_F(WindowTest, LightMovedAndReattachedByScriptMatchesTheHeadlessRenderer) {
  const ViewerRun run = runViewer(
      "key p\nwait 1\nscreenshot start\n"
      "key m\n"  // the mouse moves the light (light 1, the spot)
      "drag 50 0\nscreenshot light_swung\n"
      "key a\n"         // light 1 now rides on the camera ...
      "key m\nkey m\n"  // ... and the mouse moves the camera
      "drag -60 10\nscreenshot camera_orbited\n"
      "key a\n"         // light 1 now rides on the selected object
      "key m\nkey m\n"  // the mouse moves that object
      "drag 80 0\npan 10 -5\nscreenshot object_moved\n",
      "--size 160x96");
  expectCleanRun(run);
  const Shot start = loadShot(run, "start");
  const Shot swung = loadShot(run, "light_swung");
  const Shot orbited = loadShot(run, "camera_orbited");
  const Shot moved = loadShot(run, "object_moved");
  for (const auto& [shot, name] : {std::pair{&start, "start"},
                                   {&swung, "light_swung"},
                                   {&orbited, "camera_orbited"},
                                   {&moved, "object_moved"}})
    expectHeadlessAndReference(*shot, name);

  // Swinging the light: it turned about the camera's target (same distance), the camera and
  // the objects stayed, the picture changed.
  const glm::dvec3 target(start.scene.camera.target);
  const glm::dvec3 before = worldPosition(start.scene, 0);
  const glm::dvec3 after = worldPosition(swung.scene, 0);
  EXPECT_GT(glm::length(after - before), 0.5);
  EXPECT_NEAR(glm::length(after - target), glm::length(before - target), 1e-4);
  EXPECT_EQ(swung.scene.camera.position, start.scene.camera.position);
  EXPECT_EQ(swung.scene.lights[0].attachment, LightAttachment::World);
  EXPECT_GT(differingPixels(start.image, swung.image), 100u);

  // On the camera: the orbit moved the camera, and the light kept its place in eye space.
  EXPECT_EQ(orbited.scene.lights[0].attachment, LightAttachment::Camera);
  EXPECT_NE(orbited.scene.camera.position, swung.scene.camera.position);
  const glm::dvec3 eyeBefore = eyeSpacePosition(swung.scene, 0);
  const glm::dvec3 eyeAfter = eyeSpacePosition(orbited.scene, 0);
  EXPECT_NEAR(glm::length(eyeAfter - eyeBefore), 0.0, 1e-4);
  // The second light stayed in the world.
  EXPECT_NEAR(glm::length(worldPosition(orbited.scene, 1) - worldPosition(swung.scene, 1)), 0.0,
              1e-4);

  // On the object: attaching did not move the light; moving the object carried it along.
  const Light& carried = moved.scene.lights[0];
  ASSERT_EQ(carried.attachment, LightAttachment::Node);
  const Object& object = moved.scene.objects.at(static_cast<std::size_t>(carried.node));
  EXPECT_NE(object.model, orbited.scene.objects[static_cast<std::size_t>(carried.node)].model);
  const glm::dvec4 local =
      glm::inverse(glm::dmat4(object.model)) * glm::dvec4(worldPosition(moved.scene, 0), 1.0);
  EXPECT_NEAR(glm::length(glm::dvec3(local) - glm::dvec3(carried.position)), 0.0, 1e-4);
  const glm::dmat4 objectBefore(
      orbited.scene.objects[static_cast<std::size_t>(carried.node)].model);
  const glm::dvec3 attachedAt(glm::inverse(objectBefore) *
                              glm::dvec4(worldPosition(orbited.scene, 0), 1.0));
  EXPECT_NEAR(glm::length(attachedAt - glm::dvec3(carried.position)), 0.0, 1e-3)
      << "the light is where it was attached, in the object's frame";
}

TEST_F(WindowTest, SwitchesForFacesTranslucencyTessellationAndShininess) {
  const ViewerRun run = runViewer(
      "key p\nwait 1\nscreenshot start\n"
      "key b\nkey t\nkey x\nkey =\nkey ]\nscreenshot switched\n"
      "key -\nkey -\nscreenshot coarse\n",
      "--size 160x96");
  expectCleanRun(run);
  const Shot start = loadShot(run, "start");
  const Shot switched = loadShot(run, "switched");
  const Shot coarse = loadShot(run, "coarse");
  expectHeadlessAndReference(start, "start");
  expectHeadlessAndReference(switched, "switched");
  expectHeadlessAndReference(coarse, "coarse");

  const Scene initial = defaultScene();
  const std::size_t selected = 1;  // the first object that is not the floor
  for (std::size_t i = 0; i < initial.objects.size(); ++i) {
    const Object& o = switched.scene.objects[i];
    EXPECT_EQ(o.cull, CullMode::Back);
    EXPECT_TRUE(o.twoSided);
    EXPECT_EQ(o.material.diffuse.a, i == selected ? 0.5f : initial.objects[i].material.diffuse.a);
    EXPECT_EQ(o.material.shininess, i == selected ? 2.0f * initial.objects[i].material.shininess
                                                  : initial.objects[i].material.shininess);
  }
  const Shape& sphere = initial.objects[selected].shape;
  EXPECT_EQ(switched.scene.objects[selected].shape.segments, 2 * sphere.segments);
  EXPECT_EQ(switched.scene.objects[selected].shape.rings, 2 * sphere.rings);
  EXPECT_EQ(switched.scene.objects[2].shape.level, 2 * initial.objects[2].shape.level);
  EXPECT_EQ(coarse.scene.objects[selected].shape.segments, sphere.segments / 2);
  EXPECT_EQ(coarse.scene.objects[2].shape.level, initial.objects[2].shape.level / 2);
  EXPECT_GT(differingPixels(start.image, switched.image), 200u);
}

TEST_F(WindowTest, ResizeAndMinimiseRecreateTheSwapchainWithoutAMessage) {
  const ViewerRun run = runViewer(
      "key g\nwait 2\nscreenshot before\n"
      "resize 200 80\nwait 2\nscreenshot resized\n"
      "minimise\nwait 4\nrestore\nwait 2\nscreenshot restored\n"
      "resize 96 120\nscreenshot resized_again\n",
      "--size 160x96 " + quoted(FACET_SOURCE_DIR "/scenes/lecture_sphere.json"));
  expectCleanRun(run);
  const Shot before = loadShot(run, "before");
  const Shot resized = loadShot(run, "resized");
  const Shot restored = loadShot(run, "restored");
  const Shot again = loadShot(run, "resized_again");
  EXPECT_EQ(before.image.width, 160);
  EXPECT_EQ(before.image.height, 96);
  EXPECT_EQ(resized.image.width, 200);
  EXPECT_EQ(resized.image.height, 80);
  EXPECT_EQ(restored.image.width, 200);
  EXPECT_EQ(again.image.width, 96);
  EXPECT_EQ(again.image.height, 120);
  for (const auto& [shot, name] : {std::pair{&before, "before"},
                                   {&resized, "resized"},
                                   {&restored, "restored"},
                                   {&again, "resized_again"}})
    expectHeadlessAndReference(*shot, name);
  EXPECT_EQ(differingPixels(resized.image, restored.image), 0u);
  // One swapchain at the start and one per size; frames were skipped while minimised.
  EXPECT_GE(countBefore(run.output, " swapchain(s) created"), 3) << run.output;
  EXPECT_GE(countBefore(run.output, " skipped while minimised"), 4) << run.output;
}

// A glTF model given directly: each screenshot's scene file places the model by its path, with
// the frame's camera, lights, method and placement; `facet` on that file draws the screenshot
// again, byte for byte. A switch a "models" entry cannot state leaves no scene file.
TEST_F(WindowTest, AGltfModelsScreenshotReplaysWithFacet) {
  const std::filesystem::path model = runFolder() / "tiny.glb";
  const ViewerRun run = runViewer(
      "wait 1\nscreenshot start\n"
      "key g\ndrag -30 12\n"          // Gouraud, the camera orbits
      "key m\ndrag 40 -20\n"          // the headlight swings round the target
      "key a\n"                       // ... and rides on the ball from now on
      "key m\ndrag 25 0\npan 6 -4\n"  // the ball (the whole model) turns and moves
      "screenshot changed\n"
      "key t\nscreenshot two_sided\n",
      "--size 96x80 " + quoted(model.string()),
      [&](const std::filesystem::path&) { writeTinyModel(model); });
  expectCleanRun(run);
  for (const std::string name : {"start", "changed"}) {
    SCOPED_TRACE(name);
    const std::filesystem::path replayed = run.dir / (name + "-replayed.png");
    std::string output;
    ASSERT_EQ(runCommand(quoted(FACET_CLI) + " -q --validation " +
                             quoted((run.dir / (name + ".json")).string()) + " -s 96x80 -o " +
                             quoted(replayed.string()),
                         output),
              0)
        << output;
    const Image shot = readImage(run.dir / (name + ".png"));
    EXPECT_EQ(differingPixels(shot, readImage(replayed)), 0u)
        << "facet draws the scene file otherwise than the window drew the model";
    std::size_t lit = 0;
    for (int y = 0; y < shot.height; ++y)
      for (int x = 0; x < shot.width; ++x) lit += pixel(shot, x, y).r > 40 ? 1 : 0;
    EXPECT_GT(lit, 500u) << "the ball is in the picture";
  }
  EXPECT_GT(differingPixels(readImage(run.dir / "start.png"), readImage(run.dir / "changed.png")),
            500u);
  EXPECT_TRUE(std::filesystem::exists(run.dir / "two_sided.png"));
  EXPECT_FALSE(std::filesystem::exists(run.dir / "two_sided.json"));
  EXPECT_NE(run.output.find("two_sided.png: no scene file beside it"), std::string::npos)
      << run.output;
}

// A model outside the output folder is referred to with "..", which a scene file allows only
// with the model's folder as an allowed root; the viewer says how to replay it.
TEST_F(WindowTest, AGltfModelOutsideTheOutputFolderReplaysWithAnAllowedRoot) {
  const std::string box = FACET_SOURCE_DIR "/tests/data/gltf/sample-models/Box";
  const ViewerRun run =
      runViewer("key f\ndrag 20 10\nscreenshot shot\n", "--size 80x64 " + quoted(box + "/Box.glb"));
  expectCleanRun(run);
  const std::string json = (run.dir / "shot.json").string();
  EXPECT_NE(run.output.find("--allow-root " + std::filesystem::weakly_canonical(box).string()),
            std::string::npos)
      << run.output;
  const std::string png = (run.dir / "replayed.png").string();
  std::string output;
  EXPECT_EQ(
      runCommand(quoted(FACET_CLI) + " -q " + quoted(json) + " -s 80x64 -o " + quoted(png), output),
      2)
      << output;
  ASSERT_EQ(runCommand(quoted(FACET_CLI) + " -q --validation " + quoted(json) +
                           " -s 80x64 --allow-root " + quoted(box) + " -o " + quoted(png),
                       output),
            0)
      << output;
  EXPECT_EQ(differingPixels(readImage(run.dir / "shot.png"), readImage(png)), 0u);
}

}  // namespace
}  // namespace facet::test
