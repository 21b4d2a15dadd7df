// facet_view: the interactive window. Shows a scene file (or the embedded default scene) through
// the same engine as the headless `facet`, and lets the user switch between flat, Gouraud and
// Phong shading and move the camera, the lights and the objects independently.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "bindings.hpp"
#include "command_line.hpp"
#include "controls.hpp"
#include "exit_codes.hpp"
#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "facet/presenter.hpp"
#include "facet/renderer.hpp"
#include "facet/scene_loader.hpp"
#include "facet/scene_writer.hpp"
#include "facet/strict_json.hpp"
#include "frame_clock.hpp"
#include "gltf_replay.hpp"
#include "script.hpp"

namespace {

using facet::cli::badFlag;
using facet::cli::parseInteger;
using facet::cli::parseSize;

using facet::cli::kExitFailure;  // no Vulkan, no usable device, a failed call, a validation message
using facet::cli::kExitOk;
using facet::cli::WindowSystemError;  // no display, no window: kExitNoDisplay

constexpr const char* kUsage = R"(usage: facet_view [SCENE.json | MODEL.gltf | MODEL.glb] [options]

Shows SCENE.json or a glTF model (or, without one, the embedded default scene) in a window,
rendered by the same engine as `facet`, and lets you switch shading methods and move the camera,
lights and objects.

options:
  -s, --size WxH         window size (default 1024x512 for the default scene, else 512x512)
  -d, --device SEL       Vulkan device by index or name substring (default: $FACET_DEVICE,
                         else lavapipe); the choice is printed
      --validation       Khronos validation layer on; any message makes the exit status 1
      --vsync            present in FIFO mode (one frame per refresh); default: mailbox or
                         immediate where offered, so that the figures measure rendering
      --script FILE      play the input events in FILE, then exit (docs/VIEWER.md)
      --output-dir DIR   where screenshots go (default: the current directory)
      --frames N         exit after N presented frames
  -q, --quiet            print nothing but errors
  -h, --help             this text

exit status: 0 closed normally, 1 Vulkan/device failure or a validation message, 2 bad input
(flag, scene, script: the message names file, field, value), 4 no display or no window, 5 out of
memory; the same in every Facet tool (README.md, "Exit status")

The title bar shows: method | what the mouse moves | selected light and its attachment |
selected object | median ms per frame over the last second, frames per second | triangles |
tessellation level.

Screenshots (s, or a script's `screenshot NAME`) write NAME.png and beside it NAME.json, the
frame as a scene file: `facet NAME.json -s WxH` draws it again. For a glTF model given directly
the .json places the model by its path ("models") with the frame's camera, lights, method and
placement; add `--allow-root MODEL_FOLDER` when the model lies outside the output folder (a
note says so). Where the scene format cannot describe the frame (b or t switched, one object of
several moved), a note says why and no .json is written (docs/VIEWER.md).

)";

struct Options {
  std::optional<std::string> scene;
  std::optional<std::pair<int, int>> size;
  std::optional<std::string> script;
  std::filesystem::path outputDir = ".";
  std::string device;
  long long maxFrames = 0;
  bool validation = false;
  bool vsync = false;
  bool quiet = false;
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
      std::fputs(facet::view::controlsHelp().c_str(), stdout);
      std::exit(kExitOk);
    } else if (arg == "-s" || arg == "--size") {
      options.size = parseSize(arg, value(), 1, 16384);
    } else if (arg == "-d" || arg == "--device") {
      options.device = value();
    } else if (arg == "--validation") {
      options.validation = true;
    } else if (arg == "--vsync") {
      options.vsync = true;
    } else if (arg == "--script") {
      options.script = value();
    } else if (arg == "--output-dir") {
      options.outputDir = value();
    } else if (arg == "--frames") {
      options.maxFrames = parseInteger(arg, value(), 1, 1LL << 40);
    } else if (arg == "-q" || arg == "--quiet") {
      options.quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      badFlag(arg, arg, "unknown option (see --help)");
    } else if (options.scene) {
      badFlag("SCENE", arg, "only one scene file may be given");
    } else {
      options.scene = arg;
    }
  }
  return options;
}

std::string& lastGlfwError() {
  static std::string message;
  return message;
}

void onGlfwError(int code, const char* description) {
  lastGlfwError() =
      std::string(description ? description : "?") + " (GLFW error " + std::to_string(code) + ")";
}

struct GlfwLibrary {
  GlfwLibrary() {
    glfwSetErrorCallback(&onGlfwError);
    if (glfwInit() != GLFW_TRUE)
      throw WindowSystemError("cannot open the display: " + lastGlfwError() +
                              "; set DISPLAY, or run under xvfb-run on a machine without one");
  }
  ~GlfwLibrary() { glfwTerminate(); }
  GlfwLibrary(const GlfwLibrary&) = delete;
  GlfwLibrary& operator=(const GlfwLibrary&) = delete;
};

struct Window {
  Window(int width, int height, const char* title) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    handle = glfwCreateWindow(width, height, title, nullptr, nullptr);
    if (handle == nullptr) throw WindowSystemError("cannot create a window: " + lastGlfwError());
  }
  ~Window() { glfwDestroyWindow(handle); }
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  GLFWwindow* handle = nullptr;
};

// A glTF model given directly, as loaded: what its screenshots' scene files refer to.
struct GltfSource {
  facet::GltfModel model;
  std::filesystem::path file;  // absolute
};

// Everything the window's callbacks and the script change between frames.
struct Viewer {
  facet::view::Controls controls;
  const GltfSource* gltf = nullptr;
  GLFWwindow* window = nullptr;
  facet::Presenter* presenter = nullptr;
  std::filesystem::path outputDir;
  bool quiet = false;
  bool quit = false;
  bool iconified = false;
  bool hidden = false;  // minimised by unmapping: no window manager honoured the iconify
  std::optional<std::string> screenshot;  // the next presented frame is captured under this name
  bool leftDown = false;
  bool rightDown = false;
  double cursorX = 0.0;
  double cursorY = 0.0;
  int framebufferWidth = 0;
  int framebufferHeight = 0;

  void command(const facet::view::Binding& binding) {
    switch (binding.command) {
      case facet::view::Command::Control:
        controls.apply(binding.action);
        break;
      case facet::view::Command::Screenshot:
        screenshot = nextScreenshotName();
        break;
      case facet::view::Command::Help:
        std::fputs(facet::view::controlsHelp().c_str(), stdout);
        std::fflush(stdout);
        break;
      case facet::view::Command::Quit:
        quit = true;
        break;
    }
  }

  std::string nextScreenshotName() const {
    for (int n = 1;; ++n) {
      const std::string name = "facet_view-" + std::to_string(n);
      std::error_code error;
      if (!std::filesystem::exists(outputDir / (name + ".png"), error)) return name;
    }
  }

  bool minimised() const {
    return iconified || hidden || framebufferWidth == 0 || framebufferHeight == 0;
  }
};

Viewer& viewerOf(GLFWwindow* window) {
  return *static_cast<Viewer*>(glfwGetWindowUserPointer(window));
}

void installCallbacks(GLFWwindow* window) {
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_RELEASE) return;
    const facet::view::Binding* binding = facet::view::bindingForKey(key);
    if (binding == nullptr) return;
    // Held arrows and wheel keys repeat; the switches do not.
    const bool repeats = binding->command == facet::view::Command::Control &&
                         (binding->action == facet::view::Action::StepLeft ||
                          binding->action == facet::view::Action::StepRight ||
                          binding->action == facet::view::Action::StepUp ||
                          binding->action == facet::view::Action::StepDown ||
                          binding->action == facet::view::Action::Nearer ||
                          binding->action == facet::view::Action::Farther);
    if (action == GLFW_REPEAT && !repeats) return;
    viewerOf(w).command(*binding);
  });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
    Viewer& viewer = viewerOf(w);
    const bool down = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_LEFT) viewer.leftDown = down;
    if (button == GLFW_MOUSE_BUTTON_RIGHT) viewer.rightDown = down;
    glfwGetCursorPos(w, &viewer.cursorX, &viewer.cursorY);
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    Viewer& viewer = viewerOf(w);
    const double dx = x - viewer.cursorX;
    const double dy = y - viewer.cursorY;
    viewer.cursorX = x;
    viewer.cursorY = y;
    if (viewer.leftDown) viewer.controls.drag(dx, dy);
    if (viewer.rightDown) viewer.controls.pan(dx, dy, viewer.framebufferHeight);
  });
  glfwSetScrollCallback(window,
                        [](GLFWwindow* w, double, double y) { viewerOf(w).controls.scroll(y); });
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int width, int height) {
    Viewer& viewer = viewerOf(w);
    viewer.framebufferWidth = width;
    viewer.framebufferHeight = height;
    viewer.presenter->resize(width, height);
  });
  glfwSetWindowIconifyCallback(
      window, [](GLFWwindow* w, int iconified) { viewerOf(w).iconified = iconified == GLFW_TRUE; });
}

// Runs the glfw event loop until `done` holds or `seconds` pass; returns whether it held.
template <typename Done>
bool waitForWindow(Done done, double seconds) {
  const double until = glfwGetTime() + seconds;
  while (!done()) {
    if (glfwGetTime() > until) return false;
    glfwWaitEventsTimeout(0.02);
  }
  return true;
}

// Plays a script's events between frames: everything up to the next wait or screenshot.
class ScriptPlayer {
 public:
  ScriptPlayer(std::vector<facet::view::ScriptEvent> events, std::string source)
      : events_(std::move(events)), source_(std::move(source)) {}

  // Plays events until one needs frames; returns false when the script is over.
  bool play(Viewer& viewer) {
    while (waitFrames_ == 0 && !viewer.screenshot) {
      if (next_ >= events_.size()) return false;
      run(events_[next_++], viewer);
    }
    return true;
  }

  void frameDone() {
    if (waitFrames_ > 0) --waitFrames_;
  }

 private:
  void run(const facet::view::ScriptEvent& event, Viewer& viewer) {
    using Kind = facet::view::ScriptEvent::Kind;
    GLFWwindow* window = viewer.window;
    switch (event.kind) {
      case Kind::Key:
        viewer.command(*facet::view::bindingNamed(event.name));
        break;
      case Kind::Drag:
        viewer.controls.drag(event.x, event.y);
        break;
      case Kind::Pan:
        viewer.controls.pan(event.x, event.y, viewer.framebufferHeight);
        break;
      case Kind::Scroll:
        viewer.controls.scroll(event.x);
        break;
      case Kind::Wait:
        waitFrames_ = static_cast<long>(event.x);
        break;
      case Kind::Resize: {
        const int w = static_cast<int>(event.x);
        const int h = static_cast<int>(event.y);
        glfwSetWindowSize(window, w, h);
        const bool resized = waitForWindow(
            [&] {
              int ww = 0, wh = 0;
              glfwGetWindowSize(window, &ww, &wh);
              return ww == w && wh == h;
            },
            5.0);
        if (!resized)
          throw WindowSystemError(source_ + ": line " + std::to_string(event.line) +
                                  ": the window system did not resize the window to " +
                                  std::to_string(w) + "x" + std::to_string(h));
        // The size is the server's now; its event may still be on the way to the callback.
        glfwGetFramebufferSize(window, &viewer.framebufferWidth, &viewer.framebufferHeight);
        viewer.presenter->resize(viewer.framebufferWidth, viewer.framebufferHeight);
        break;
      }
      case Kind::Minimise:
        glfwIconifyWindow(window);
        if (!waitForWindow([&] { return viewer.iconified; }, 0.5)) {
          // Without a window manager (Xvfb) nobody iconifies; unmapping is what is left of it.
          glfwHideWindow(window);
          viewer.hidden = true;
          if (!viewer.quiet)
            std::fprintf(stderr,
                         "facet_view: no window manager iconified the window; hid it instead\n");
        }
        break;
      case Kind::Restore:
        if (viewer.hidden) {
          glfwShowWindow(window);
          viewer.hidden = false;
        } else {
          glfwRestoreWindow(window);
          waitForWindow([&] { return !viewer.iconified; }, 0.5);
        }
        break;
      case Kind::Screenshot:
        if (viewer.minimised())
          throw facet::InputError(source_, "line " + std::to_string(event.line),
                                  "screenshot " + event.name,
                                  "the window is minimised, so nothing is presented to capture "
                                  "(restore it first)");
        viewer.screenshot = event.name;
        break;
    }
  }

  std::vector<facet::view::ScriptEvent> events_;
  std::string source_;
  std::size_t next_ = 0;
  long waitFrames_ = 0;
};

std::string withThousands(std::uint64_t value) {
  const std::string digits = std::to_string(value);
  std::string text;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) text.push_back(',');
    text.push_back(digits[i]);
  }
  return text;
}

// A glTF model's frame is written as a scene file that places the model (gltf_replay.hpp); where
// the format cannot say what the frame shows, no scene file is left beside the image.
void writeGltfReplay(const Viewer& viewer, const std::filesystem::path& png,
                     const std::filesystem::path& json, const facet::Scene& drawn) {
  const facet::view::GltfReplay replay = facet::view::describeGltfFrame(
      viewer.gltf->model, viewer.gltf->file, drawn, viewer.outputDir);
  if (!replay.problems.empty()) {
    std::error_code ignored;
    std::filesystem::remove(json, ignored);  // an older one would describe another picture
    if (viewer.quiet) return;
    std::string why;
    for (const std::string& problem : replay.problems) why += (why.empty() ? "" : "; ") + problem;
    std::fprintf(stderr,
                 "facet_view: %s: no scene file beside it: the scene format cannot describe this "
                 "frame (%s)\n",
                 png.c_str(), why.c_str());
    return;
  }
  facet::writeSceneFile(json, replay.scene, replay.models);
  if (replay.allowRoot && !viewer.quiet)
    std::fprintf(stderr,
                 "facet_view: note: %s refers to the model outside the output folder: replay it "
                 "with `facet %s --allow-root %s`\n",
                 json.c_str(), json.c_str(), replay.allowRoot->c_str());
}

void writeScreenshot(const Viewer& viewer, const std::string& name, const facet::Image& image,
                     const facet::Scene& drawn) {
  const std::filesystem::path png = viewer.outputDir / (name + ".png");
  const std::filesystem::path json = viewer.outputDir / (name + ".json");
  facet::writeImage(png, image);
  if (viewer.gltf) {
    writeGltfReplay(viewer, png, json, drawn);
    if (!viewer.quiet) std::printf("%s\n", std::filesystem::absolute(png).string().c_str());
    return;
  }
  try {
    facet::writeSceneFile(json, drawn);
  } catch (const facet::InputError& e) {
    if (std::string(e.what()).find("cannot be written into a scene file") == std::string::npos)
      throw;
    if (!viewer.quiet)
      std::fprintf(stderr, "facet_view: %s: no scene file beside it (%s)\n", png.c_str(), e.what());
  }
  if (!viewer.quiet) std::printf("%s\n", std::filesystem::absolute(png).string().c_str());
}

int run(int argc, char** argv) {
  const Options options = parse(argc, argv);
  // Bad input is reported before anything opens a window.
  facet::Scene scene;
  std::optional<GltfSource> gltf;
  // A FIFO or a device given as the input would block or never end: refused before opening.
  if (options.scene) {
    if (const auto problem = facet::specialFileProblem(*options.scene, "scene or glTF file"))
      throw facet::InputError(*options.scene, "file", *options.scene, *problem);
  }
  if (options.scene && facet::isGltfPath(*options.scene)) {
    facet::GltfModel model = facet::loadGltf(*options.scene, {});
    for (const std::string& warning : model.warnings)
      std::fprintf(stderr, "facet_view: note: %s\n", warning.c_str());
    scene = model.scene;  // the meshes are shared
    gltf = GltfSource{std::move(model), std::filesystem::absolute(*options.scene)};
  } else {
    scene = options.scene ? facet::loadSceneFile(*options.scene) : facet::defaultScene();
  }
  std::optional<ScriptPlayer> script;
  if (options.script)
    script.emplace(facet::view::loadScript(*options.script,
                                           [](const std::string& name) {
                                             return facet::view::bindingNamed(name) != nullptr;
                                           }),
                   *options.script);
  {
    std::error_code error;
    if (!std::filesystem::is_directory(options.outputDir, error))
      throw facet::InputError("<command line>", "--output-dir", options.outputDir.string(),
                              "no such directory");
  }
  int width = options.size ? options.size->first : (options.scene ? 512 : 1024);
  int height = options.size ? options.size->second : 512;

  GlfwLibrary glfw;
  if (glfwVulkanSupported() != GLFW_TRUE)
    throw facet::DeviceError("no Vulkan loader or driver found (" + lastGlfwError() +
                             "); on Debian install libvulkan1 and mesa-vulkan-drivers");
  std::uint32_t extensionCount = 0;
  const char** extensions = glfwGetRequiredInstanceExtensions(&extensionCount);
  if (extensions == nullptr)
    throw facet::DeviceError("the Vulkan driver cannot draw into windows: " + lastGlfwError());

  Window window(width, height, "facet_view");
  facet::RendererOptions rendererOptions;
  rendererOptions.validation = options.validation;
  rendererOptions.device = options.device;
  rendererOptions.printDevice = !options.quiet;
  for (std::uint32_t i = 0; i < extensionCount; ++i)
    rendererOptions.instanceExtensions.emplace_back(extensions[i]);
  rendererOptions.canPresent = [](VkInstance instance, VkPhysicalDevice device,
                                  std::uint32_t family) {
    return glfwGetPhysicalDevicePresentationSupport(instance, device, family) == GLFW_TRUE;
  };
  rendererOptions.onValidationMessage = [](const std::string& message) {
    std::fprintf(stderr, "facet_view: validation: %s\n", message.c_str());
  };
  facet::Renderer renderer(rendererOptions);

  Viewer viewer{facet::view::Controls(std::move(scene))};
  viewer.gltf = gltf ? &*gltf : nullptr;
  viewer.window = window.handle;
  viewer.outputDir = options.outputDir;
  viewer.quiet = options.quiet;
  glfwGetFramebufferSize(window.handle, &viewer.framebufferWidth, &viewer.framebufferHeight);
  facet::PresenterOptions presenterOptions;
  presenterOptions.vsync = options.vsync;
  facet::Presenter presenter(
      renderer,
      [&](VkInstance instance) {
        VkSurfaceKHR surface = VK_NULL_HANDLE;
        const VkResult result = glfwCreateWindowSurface(instance, window.handle, nullptr, &surface);
        if (result != VK_SUCCESS)
          throw facet::DeviceError("cannot create a Vulkan surface for the window: " +
                                   lastGlfwError());
        return surface;
      },
      viewer.framebufferWidth, viewer.framebufferHeight, presenterOptions);
  viewer.presenter = &presenter;
  glfwSetWindowUserPointer(window.handle, &viewer);
  installCallbacks(window.handle);

  facet::view::FrameClock clock;
  long long presented = 0;
  long long skipped = 0;
  double lastTitle = -1.0;
  std::string lastStatus;
  std::string title;
  while (!viewer.quit && glfwWindowShouldClose(window.handle) != GLFW_TRUE) {
    glfwPollEvents();
    if (script && !script->play(viewer)) break;
    if (viewer.quit) break;
    const facet::Scene drawn = viewer.controls.drawnScene();
    facet::Image capture;
    const bool capturing = viewer.screenshot.has_value() && !viewer.minimised();
    facet::PresentStatus status = facet::PresentStatus::NoSurface;
    if (!viewer.minimised())
      status = presenter.present(drawn, std::nullopt, capturing ? &capture : nullptr);
    if (status == facet::PresentStatus::NoSurface) {
      ++skipped;
      if (script) script->frameDone();
      glfwWaitEventsTimeout(script ? 0.005 : 0.1);  // nothing to draw: do not spin
      continue;
    }
    ++presented;
    clock.presented(facet::view::FrameClock::Clock::now());
    if (capturing) {
      writeScreenshot(viewer, *viewer.screenshot, capture, drawn);
      viewer.screenshot.reset();
    }
    if (script) script->frameDone();
    if (options.maxFrames > 0 && presented >= options.maxFrames) break;

    // The figures refresh four times a second; a change of state (a key, a script step) shows
    // in the title at once, so the title never names a method or light that is no longer drawn.
    const double now = glfwGetTime();
    std::string line = viewer.controls.status();
    if (now - lastTitle > 0.25 || line != lastStatus) {
      lastTitle = now;
      char figures[128];
      std::snprintf(figures, sizeof figures, " | %.1f ms (median), %.0f fps | %s triangles",
                    clock.medianMs(), clock.framesPerSecond(),
                    withThousands(viewer.controls.triangleCount()).c_str());
      // The tessellation level goes last, after the figures.
      const std::size_t tess = line.rfind(" | tess ");
      title = "facet_view: " + line.substr(0, tess) + figures +
              (tess == std::string::npos ? "" : line.substr(tess)) + " | h: help";
      glfwSetWindowTitle(window.handle, title.c_str());
      lastStatus = std::move(line);
    }
  }
  presenter.waitIdle();

  if (!options.quiet)
    std::fprintf(stderr,
                 "facet_view: %lld frames presented, %lld skipped while minimised, %llu "
                 "swapchain(s) created (%s, %s, %dx%d, screenshots read from the %s); last "
                 "second: %.2f ms per frame (median), %.1f fps\n",
                 presented, skipped, static_cast<unsigned long long>(presenter.swapchainsCreated()),
                 presenter.formatName().c_str(), presenter.presentModeName().c_str(),
                 presenter.width(), presenter.height(), presenter.captureSource(), clock.medianMs(),
                 clock.framesPerSecond());
  if (!options.quiet && !title.empty())
    std::fprintf(stderr, "facet_view: title: %s\n", title.c_str());
  if (renderer.validationMessageCount() > 0) {
    std::fprintf(stderr, "facet_view: %llu validation message(s)\n",
                 static_cast<unsigned long long>(renderer.validationMessageCount()));
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  if (const auto done = facet::cli::handleVersion(argc, argv, "facet_view")) return *done;
  return facet::cli::runMain("facet_view", [&] { return run(argc, argv); });
}
