// SPDX-License-Identifier: MIT
// The job file reader (format: docs/BATCH.md). Strict like the scene loader: unknown fields,
// duplicate keys, wrong types and bad values are errors naming the job file, the job and the
// field. The field readers are the scene file's own (io/json_fields.hpp), and camera and light
// overrides are read by the scene file's camera and light readers, each field at the path where
// it was written, so that they follow exactly the rules of a scene file.
#include "batch/job.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string_view>
#include <unordered_map>

#include <glm/ext/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include "batch/output_template.hpp"
#include "facet/errors.hpp"
#include "facet/gltf.hpp"
#include "facet/limits.hpp"
#include "facet/scene_loader.hpp"
#include "facet/strict_json.hpp"
#include "gltf/uri_rules.hpp"
#include "io/json_fields.hpp"

namespace facet::batch {

const char* toString(FileFormat format) {
  switch (format) {
    case FileFormat::Png:
      return "png";
    case FileFormat::Jpeg:
      return "jpeg";
    case FileFormat::Exr:
      return "exr";
    case FileFormat::Tiff:
      return "tiff";
  }
  return "?";
}

Scene composeScene(const Job& job) {
  Scene scene = *job.scene;
  scene.camera = job.camera;
  if (job.lights) scene.lights = *job.lights;
  return scene;
}

namespace {

using io::contains;
using io::Json;
using io::listWords;
using io::Words;
using Origin = io::Member;

constexpr std::uintmax_t kMaxJobFileBytes = 64u << 20;
constexpr int kMaxImageSide =
    1 << 16;  // beyond any device; the device's own limit is checked later
constexpr const char* kDefaultSceneName = "@default";

const Words kJobKeys = {"scene",     "output",     "size",        "method",    "format",
                        "samples",   "camera",     "lights",      "turntable", "sweep",
                        "png_level", "png_filter", "jpeg_quality"};
const Words kSweepKeys = {"scene",  "method", "size",      "format",     "samples",
                          "camera", "lights", "png_level", "png_filter", "jpeg_quality"};
const Words kTurntableKeys = {"views", "degrees", "start", "axis"};
const Words kTopKeys = {"defaults", "jobs"};

Json parseJson(const std::string& text, const std::string& source, const std::string& prefix,
               std::size_t firstLine, JobFileWork* work) {
  return parseStrictJson(text, source,
                         {prefix, "jobs", firstLine, work ? &work->jsonValues : nullptr});
}

// Each job field as written, and where (an Origin): layers (defaults, the job, a sweep value)
// replace each other field by field, and camera fields one by one.
struct Fields {
  io::Members plain;
  io::Members camera;
  std::string cameraPath;  // the innermost camera object given
};

struct SweepDimension {
  std::string key;
  std::vector<Origin> values;
};

class Reader : private io::JsonFields {
 public:
  Reader(std::string source, std::filesystem::path baseDir, const JobFileOptions& options)
      : io::JsonFields(std::move(source)), baseDir_(std::move(baseDir)), options_(options) {
    outputDir_ = options_.outputDir.empty() ? std::filesystem::current_path()
                                            : std::filesystem::absolute(options_.outputDir);
    outputDir_ = outputDir_.lexically_normal();
    std::error_code error;
    realOutputDir_ = std::filesystem::weakly_canonical(outputDir_, error);
    if (error) realOutputDir_ = outputDir_;
    const std::filesystem::path jobFolder = std::filesystem::weakly_canonical(
        std::filesystem::absolute(baseDir_.empty() ? "." : baseDir_), error);
    if (!error) sceneRoots_.push_back(jobFolder);
    for (const std::filesystem::path& root : options_.sceneRoots) {
      const std::filesystem::path real =
          std::filesystem::weakly_canonical(std::filesystem::absolute(root), error);
      if (!error) sceneRoots_.push_back(real);
    }
  }

  JobList readJson(const std::string& text) {
    const Json root = parseJson(text, source(), "", 1, options_.work);
    Fields defaults;
    const Json* jobs = &root;
    if (root.is_object()) {
      checkKeys(root, "", kTopKeys, "");
      if (const auto it = root.find("defaults"); it != root.end()) {
        requireObject(*it, "defaults");
        checkKeys(*it, "defaults", kJobKeys, "sweep");
        layer(defaults, *it, "defaults");
      }
      const auto it = root.find("jobs");
      if (it == root.end())
        throw InputError(source(), "jobs", "(missing)",
                         "a job file is an array of jobs, or an object with \"jobs\": [...]");
      jobs = &*it;
    }
    if (!jobs->is_array())
      fail(root.is_object() ? "jobs" : "(document)", *jobs,
           "expected an array of jobs [{...}, ...] (or an object with \"jobs\")");
    std::vector<std::pair<const Json*, std::string>> entries;
    entries.reserve(jobs->size());
    for (std::size_t i = 0; i < jobs->size(); ++i)
      entries.emplace_back(&(*jobs)[i], jsonElement("jobs", i));
    countImages(entries, root.is_object() ? root.find("defaults") : root.end(), root.end());
    for (std::size_t i = 0; i < jobs->size(); ++i)
      entry((*jobs)[i], jsonElement("jobs", i), i, defaults);
    return finish();
  }

  JobList readLines(const std::string& text) {
    std::vector<Json> documents;                             // kept alive: Origins point into them
    std::vector<std::pair<std::size_t, std::size_t>> lines;  // (document, line number)
    std::size_t begin = 0;
    std::size_t number = 0;
    while (begin <= text.size()) {
      std::size_t end = text.find('\n', begin);
      if (end == std::string::npos) end = text.size();
      ++number;
      const std::string line = text.substr(begin, end - begin);
      if (line.find_first_not_of(" \t\r") != std::string::npos) {
        const std::string prefix = "line " + std::to_string(number) + ":";
        documents.push_back(parseJson(line, source(), prefix, number, options_.work));
        lines.emplace_back(documents.size() - 1, number);
      }
      if (end == text.size()) break;
      begin = end + 1;
    }
    const Fields none;
    std::vector<std::pair<const Json*, std::string>> entries;
    entries.reserve(lines.size());
    for (const auto& [document, line] : lines)
      entries.emplace_back(&documents[document], "line " + std::to_string(line));
    const Json empty;
    countImages(entries, empty.end(), empty.end());
    for (std::size_t i = 0; i < lines.size(); ++i)
      entry(documents[lines[i].first], "line " + std::to_string(lines[i].second) + ":", i, none);
    return finish();
  }

 private:
  // ---- JSON reading (io::JsonFields, for fields at their Origin) ----------------------------

  void checkKeys(const Json& object, const std::string& prefix, const Words& allowed,
                 std::string_view forbidden) const {
    if (!forbidden.empty()) {
      if (const auto it = object.find(forbidden); it != object.end())
        fail(jsonMember(prefix, forbidden), *it, "not allowed here (a sweep belongs to a job)");
    }
    io::JsonFields::checkKeys(object, prefix, allowed);
  }

  int integer(const Origin& o, int low, int high) const {
    return integerIn(*o.value, o.path, low, high);
  }

  const std::string& string(const Origin& o) const {
    return io::JsonFields::string(*o.value, o.path);
  }

  template <class Enum>
  Enum keyword(const Origin& o,
               std::initializer_list<std::pair<std::string_view, Enum>> choices) const {
    return io::JsonFields::keyword<Enum>(*o.value, o.path, choices);
  }

  // ---- Counting before expanding ----------------------------------------------------------

  // The images an entry makes: the product of its sweep's list lengths times its turntable's
  // views (its own turntable, else the defaults'). Read without checking: a malformed field
  // counts as 1 here and is reported when the entry is read.
  static std::uint64_t imagesOf(const Json& entry, const Json* defaultTurntable) {
    if (!entry.is_object()) return 1;
    std::uint64_t images = 1;
    if (const auto sweep = entry.find("sweep"); sweep != entry.end() && sweep->is_object()) {
      for (const auto& [key, list] : sweep->items()) {
        if (list.is_array() && !list.empty()) images *= list.size();
        if (images > kMaxJobs) return images;
      }
    }
    const auto own = entry.find("turntable");
    const Json* turntable = own != entry.end() ? &*own : defaultTurntable;
    if (turntable && turntable->is_object()) {
      const auto views = turntable->find("views");
      if (views != turntable->end() && views->is_number_unsigned())
        images *= std::max<std::uint64_t>(
            1, std::min<std::uint64_t>(views->get<std::uint64_t>(), kMaxJobs + 1));
    }
    return images;
  }

  // The whole file's count, before any entry is expanded: a file that makes more than kMaxJobs
  // images is refused at the entry that passes the limit, without expanding one.
  void countImages(const std::vector<std::pair<const Json*, std::string>>& entries,
                   Json::const_iterator defaults, Json::const_iterator none) {
    const Json* defaultTurntable = nullptr;
    if (defaults != none && defaults->is_object()) {
      const auto it = defaults->find("turntable");
      if (it != defaults->end()) defaultTurntable = &*it;
    }
    std::uint64_t total = 0;
    for (const auto& [value, name] : entries) {
      if (options_.work) ++options_.work->entriesCounted;
      const std::uint64_t images = imagesOf(*value, defaultTurntable);
      if (images > kMaxJobs || total + images > kMaxJobs)
        throw InputError(source(), name,
                         "(" + std::to_string(total) + " images before it, " +
                             (images > kMaxJobs ? "more than " + std::to_string(kMaxJobs)
                                                : std::to_string(images)) +
                             " in it)",
                         "the file makes more than " + std::to_string(kMaxJobs) +
                             " images (counted before expanding any)");
      total += images;
    }
  }

  // ---- Layers and sweeps -------------------------------------------------------------------

  void layerField(Fields& fields, const std::string& key, const Json& value,
                  const std::string& path) const {
    if (key == "camera") {
      requireObject(value, path);
      for (const auto& [sub, v] : value.items()) fields.camera[sub] = {&v, jsonMember(path, sub)};
      fields.cameraPath = path;
    } else {
      fields.plain[key] = {&value, path};
    }
  }

  void layer(Fields& fields, const Json& object, const std::string& prefix) const {
    for (const auto& [key, value] : object.items()) {
      if (key == "sweep") continue;
      layerField(fields, key, value, jsonMember(prefix, key));
    }
  }

  void entry(const Json& value, const std::string& prefix, std::size_t entryIndex,
             const Fields& defaults) {
    const std::string name = prefix.back() == ':' ? prefix.substr(0, prefix.size() - 1) : prefix;
    requireObject(value, name);
    checkKeys(value, prefix, kJobKeys, "");
    Fields fields = defaults;
    layer(fields, value, prefix);

    std::vector<SweepDimension> sweep;
    std::size_t combinations = 1;
    if (const auto it = value.find("sweep"); it != value.end()) {
      const std::string path = jsonMember(prefix, "sweep");
      requireObject(*it, path);
      if (it->empty())
        fail(path, *it,
             "an empty sweep; give lists of values, e.g. {\"method\": [\"flat\", \"phong\"]}");
      for (const auto& [key, list] : it->items()) {
        const std::string keyPath = jsonMember(path, key);
        if (!contains(kSweepKeys, key))
          fail(keyPath, list, "cannot be swept (these can: " + listWords(kSweepKeys) + ")");
        if (!list.is_array() || list.empty())
          fail(keyPath, list, "expected a non-empty array of the values to sweep over");
        SweepDimension dimension{key, {}};
        for (std::size_t i = 0; i < list.size(); ++i)
          dimension.values.push_back({&list[i], jsonElement(keyPath, i)});
        combinations = checkedProduct(combinations, list.size(), keyPath, list);
        sweep.push_back(std::move(dimension));
      }
    }

    // Every combination, the first sweep key varying slowest.
    std::vector<std::size_t> at(sweep.size(), 0);
    std::size_t n = 0;
    for (std::size_t c = 0; c < combinations; ++c) {
      Fields combined = fields;
      std::map<std::string, std::int64_t, std::less<>> sweepIndex;
      for (std::size_t d = 0; d < sweep.size(); ++d) {
        const Origin& chosen = sweep[d].values[at[d]];
        layerField(combined, sweep[d].key, *chosen.value, chosen.path);
        sweepIndex[sweep[d].key] = static_cast<std::int64_t>(at[d]);
      }
      expand(combined, name, prefix, entryIndex, sweepIndex, combinations, n);
      for (std::size_t d = sweep.size(); d-- > 0;) {
        if (++at[d] < sweep[d].values.size()) break;
        at[d] = 0;
      }
    }
  }

  std::size_t checkedProduct(std::size_t a, std::size_t b, const std::string& path,
                             const Json& value) const {
    if (b != 0 && a > kMaxJobs / b)
      fail(path, value, "the sweep makes more than " + std::to_string(kMaxJobs) + " images");
    return a * b;
  }

  // ---- One combination: its scene, overrides and views -----------------------------------

  const Origin* find(const Fields& f, std::string_view key) const {
    const auto it = f.plain.find(key);
    return it == f.plain.end() ? nullptr : &it->second;
  }

  struct LoadedScene {
    std::size_t id = 0;  // in the order first loaded: what caches of per-scene work are keyed by
    std::shared_ptr<const Scene> scene;
    std::string stem;
    // A glTF model rendered directly: its colours are linear, so 8-bit outputs default to sRGB.
    bool gltf = false;
    std::uint64_t meshBytes = 0;  // its distinct meshes (facet/limits.hpp)
  };

  const LoadedScene& scene(const Origin& o) {
    const std::string& name = string(o);
    if (name.empty()) fail(o.path, *o.value, "empty; give a scene file or \"@default\"");
    std::string key = name;
    std::filesystem::path file;
    if (name != kDefaultSceneName) {
      file = scenePath(o, name);
      key = file.string();
    }
    if (const auto it = scenes_.find(key); it != scenes_.end()) return it->second;
    LoadedScene loaded;
    loaded.id = scenes_.size();
    try {
      if (name == kDefaultSceneName) {
        loaded.scene = std::make_shared<const Scene>(defaultScene());
        loaded.stem = "default";
      } else {
        if (isGltfPath(file)) {
          // As `facet model.glb` renders it: the file's first camera or one that frames the
          // model, and a headlight when the file has no lights (docs/GLTF.md).
          loaded.scene = std::make_shared<const Scene>(loadGltf(file).scene);
          loaded.gltf = true;
        } else {
          loaded.scene = std::make_shared<const Scene>(loadSceneFile(file));
        }
        loaded.stem = file.stem().string();
      }
    } catch (const InputError& e) {
      fail(o.path, *o.value, "cannot load the scene: " + std::string(e.what()));
    }
    loaded.meshBytes = sceneMeshMemoryBytes(*loaded.scene);
    return scenes_.emplace(key, std::move(loaded)).first->second;
  }

  // The rules of a glTF URI (gltf/uri_rules.hpp), relative to the job file's folder, unless
  // options_.sceneRoots allows more; the path returned is absolute and normalised.
  std::filesystem::path scenePath(const Origin& o, const std::string& name) const {
    namespace fs = std::filesystem;
    const bool roots = !options_.sceneRoots.empty();
    const fs::path written(name);
    if (written.is_absolute() && !roots)
      fail(o.path, *o.value,
           "absolute paths are not allowed: a scene path is relative to the job file's folder "
           "(--allow-root DIR allows scene files in DIR)");
    // Control characters, backslashes and schemes; ".." is checked below.
    const std::size_t start = written.is_absolute() ? name.find_first_not_of('/') : 0;
    if (const auto problem = gltf::uriProblem(
            start == std::string::npos ? std::string() : name.substr(start), /*allowParent=*/true))
      fail(o.path, *o.value, *problem);
    if (!roots) {
      for (const fs::path& part : written)
        if (part == "..")
          fail(o.path, *o.value,
               "\"..\" is not allowed: scene files must lie inside the job file's folder "
               "(--allow-root DIR allows scene files in DIR)");
    }
    const fs::path file = (written.is_absolute() ? written : baseDir_ / written).lexically_normal();
    std::error_code error;
    const fs::path real = fs::weakly_canonical(file, error);
    bool inside = false;
    for (const fs::path& root : sceneRoots_)
      if (!error && isUnder(real, root)) inside = true;
    if (!inside)
      fail(o.path, *o.value,
           "resolves outside the job file's folder" +
               std::string(roots ? " and every --allow-root folder" : "") +
               " (symbolic links are followed before the check)");
    return file;
  }

  // `path` is `root` or lies below it (both canonical).
  static bool isUnder(const std::filesystem::path& path, const std::filesystem::path& root) {
    auto p = path.begin();
    for (auto r = root.begin(); r != root.end(); ++r, ++p) {
      if (r->empty()) continue;  // a trailing separator
      if (p == path.end() || *p != *r) return false;
    }
    return true;
  }

  Camera camera(const Fields& f, const Scene& base, const std::string& prefix) const {
    if (f.camera.empty()) return base.camera;
    return io::readCamera(*this, f.camera,
                          f.cameraPath.empty() ? jsonMember(prefix, "camera") : f.cameraPath,
                          base.camera);
  }

  // Read once per scene and written value: a sweep or turntable repeats the same lights.
  std::shared_ptr<const std::vector<Light>> lights(const Fields& f, const LoadedScene& loaded) {
    const Origin* o = find(f, "lights");
    if (!o) return nullptr;
    const auto key = std::make_pair(loaded.id, o->value);
    if (const auto it = lights_.find(key); it != lights_.end()) return it->second;
    auto read = std::make_shared<const std::vector<Light>>(
        io::readLights(source(), *o->value, o->path, *loaded.scene));
    return lights_.emplace(key, std::move(read)).first->second;
  }

  struct Turntable {
    int views = 1;
    double degrees = 360.0;
    double start = 0.0;
    std::optional<glm::dvec3> axis;
  };

  Turntable turntable(const Fields& f) const {
    Turntable t;
    const Origin* o = find(f, "turntable");
    if (!o) return t;
    requireObject(*o->value, o->path);
    checkKeys(*o->value, o->path, kTurntableKeys, "");
    const auto views = o->value->find("views");
    if (views == o->value->end())
      throw InputError(source(), jsonMember(o->path, "views"), "(missing)",
                       "a turntable needs the number of views");
    t.views = integer({&*views, jsonMember(o->path, "views")}, 1, static_cast<int>(kMaxJobs));
    if (const auto it = o->value->find("degrees"); it != o->value->end())
      t.degrees = number(*it, jsonMember(o->path, "degrees"));
    if (const auto it = o->value->find("start"); it != o->value->end())
      t.start = number(*it, jsonMember(o->path, "start"));
    if (const auto it = o->value->find("axis"); it != o->value->end()) {
      const std::string path = jsonMember(o->path, "axis");
      if (!it->is_array() || it->size() != 3) fail(path, *it, "expected 3 numbers [x, y, z]");
      const glm::dvec3 axis(number((*it)[0], path), number((*it)[1], path), number((*it)[2], path));
      if (glm::dot(axis, axis) < 1e-24) fail(path, *it, "must not be zero");
      t.axis = axis;
    }
    return t;
  }

  static Camera orbit(const Camera& c, const glm::dvec3& axis, double degrees) {
    const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis));
    const glm::dvec3 target(c.target);
    Camera out = c;
    out.position =
        glm::vec3(target + glm::dvec3(r * glm::dvec4(glm::dvec3(c.position) - target, 0.0)));
    out.up = glm::vec3(glm::dvec3(r * glm::dvec4(glm::dvec3(c.up), 0.0)));
    return out;
  }

  static std::optional<FileFormat> fileFormatOf(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext == ".png") return FileFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg") return FileFormat::Jpeg;
    if (ext == ".exr") return FileFormat::Exr;
    if (ext == ".tif" || ext == ".tiff") return FileFormat::Tiff;
    return std::nullopt;
  }

  static std::string angleText(double degrees) {
    if (degrees == std::floor(degrees) && std::abs(degrees) < 1e15)
      return std::to_string(static_cast<std::int64_t>(degrees));
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", degrees);
    return text;
  }

  void expand(const Fields& f, const std::string& name, const std::string& prefix,
              std::size_t entryIndex,
              const std::map<std::string, std::int64_t, std::less<>>& sweepIndex,
              std::size_t combinations, std::size_t& n) {
    const Origin* sceneField = find(f, "scene");
    if (!sceneField)
      throw InputError(source(), jsonMember(prefix, "scene"), "(missing)",
                       "every job needs a scene: a scene file (relative to the job file) or "
                       "\"@default\"");
    const LoadedScene& loaded = scene(*sceneField);
    const Origin* outputField = find(f, "output");
    if (!outputField)
      throw InputError(source(), jsonMember(prefix, "output"), "(missing)",
                       "every job needs an output path, e.g. \"out/{scene}_{index:04}.png\"");
    const std::string& pattern = string(*outputField);
    try {
      checkTemplate(pattern);
    } catch (const TemplateError& e) {
      fail(outputField->path, *outputField->value, e.what());
    }

    Job job;
    job.scene = loaded.scene;
    RenderSettings& settings = job.settings;
    if (const Origin* o = find(f, "size")) {
      if (o->value->is_number_integer()) {
        settings.width = settings.height = integer(*o, 1, kMaxImageSide);
      } else if (o->value->is_array() && o->value->size() == 2) {
        settings.width = integer({&(*o->value)[0], o->path}, 1, kMaxImageSide);
        settings.height = integer({&(*o->value)[1], o->path}, 1, kMaxImageSide);
      } else {
        fail(o->path, *o->value, "expected [width, height] or one integer for a square");
      }
    }
    if (const Origin* o = find(f, "method"))
      settings.method = keyword<ShadingMethod>(*o, {{"flat", ShadingMethod::Flat},
                                                    {"gouraud", ShadingMethod::Gouraud},
                                                    {"phong", ShadingMethod::Phong}});
    settings.samples = loaded.scene->samples;
    if (const Origin* o = find(f, "samples")) {
      settings.samples = static_cast<int>(integer(*o, 1, 4));
      if (settings.samples != 1 && settings.samples != 4)
        fail(o->path, *o->value, "must be 1 or 4");
    }
    std::optional<OutputFormat> format;
    const Origin* formatField = find(f, "format");
    if (formatField)
      format = keyword<OutputFormat>(*formatField, {{"rgba8", OutputFormat::Rgba8},
                                                    {"srgb8", OutputFormat::Rgba8Srgb},
                                                    {"float", OutputFormat::Rgba32F}});
    ImageWriteOptions& encoding = job.encoding;
    encoding.pngCompressionLevel = 6;
    encoding.pngFilter = PngFilter::None;
    encoding.jpegQuality = 90;
    encoding.dropOpaqueAlpha = true;
    if (const Origin* o = find(f, "png_level")) encoding.pngCompressionLevel = integer(*o, 0, 9);
    if (const Origin* o = find(f, "png_filter"))
      encoding.pngFilter = keyword<PngFilter>(*o, {{"none", PngFilter::None},
                                                   {"sub", PngFilter::Sub},
                                                   {"up", PngFilter::Up},
                                                   {"average", PngFilter::Average},
                                                   {"paeth", PngFilter::Paeth},
                                                   {"adaptive", PngFilter::Adaptive}});
    if (const Origin* o = find(f, "jpeg_quality")) encoding.jpegQuality = integer(*o, 1, 100);

    const Camera base = camera(f, *loaded.scene, prefix);
    job.lights = lights(f, loaded);
    const Turntable spin = turntable(f);
    const glm::dvec3 axis = spin.axis.value_or(glm::dvec3(base.up));
    const std::size_t perEntry = checkedProduct(combinations, static_cast<std::size_t>(spin.views),
                                                jsonMember(prefix, "turntable"), Json());
    if (jobs_.size() + static_cast<std::size_t>(spin.views) > kMaxJobs)
      throw InputError(source(), name, "(" + std::to_string(jobs_.size()) + " images before it)",
                       "the file makes more than " + std::to_string(kMaxJobs) + " images");

    TemplateValues values;
    values["scene"] = loaded.stem;
    values["method"] = std::string(toString(settings.method.value_or(loaded.scene->method)));
    values["width"] = std::int64_t{settings.width};
    values["height"] = std::int64_t{settings.height};
    values["size"] = std::to_string(settings.width) + "x" + std::to_string(settings.height);
    values["views"] = std::int64_t{spin.views};
    values["entry"] = static_cast<std::int64_t>(entryIndex);
    values["samples"] = std::int64_t{settings.samples};
    values["png_level"] = std::int64_t{encoding.pngCompressionLevel};
    values["png_filter"] = std::string(toString(encoding.pngFilter));
    values["jpeg_quality"] = std::int64_t{encoding.jpegQuality};
    for (const char* key : {"camera", "lights"}) {
      const auto it = sweepIndex.find(key);
      values[key] = it == sweepIndex.end() ? std::int64_t{0} : it->second;
    }

    for (int view = 0; view < spin.views; ++view, ++n) {
      const double angle = spin.start + spin.degrees * view / spin.views;
      job.camera = find(f, "turntable") ? orbit(base, axis, angle) : base;
      job.index = jobs_.size();
      job.label = perEntry > 1 ? name + " #" + std::to_string(n) : name;
      values["view"] = std::int64_t{view};
      values["angle"] = angleText(angle);
      values["index"] = static_cast<std::int64_t>(job.index);
      values["n"] = static_cast<std::int64_t>(n);

      // {format} may be in the path, and the default pixel format follows the extension.
      const OutputFormat eightBit = loaded.gltf ? OutputFormat::Rgba8Srgb : OutputFormat::Rgba8;
      const OutputFormat provisional = format.value_or(eightBit);
      values["format"] = std::string(toString(provisional));
      std::string expanded = expandOutput(*outputField, pattern, values);
      std::filesystem::path output = resolveOutput(*outputField, expanded);
      const std::optional<FileFormat> fileFormat = fileFormatOf(output);
      if (!fileFormat)
        fail(outputField->path, *outputField->value,
             "\"" + expanded + "\": unknown image type; end the path in .png, .jpg, .exr or .tif");
      job.fileFormat = *fileFormat;
      settings.format =
          format.value_or(*fileFormat == FileFormat::Exr ? OutputFormat::Rgba32F : eightBit);
      if (settings.format != provisional) {
        values["format"] = std::string(toString(settings.format));
        expanded = expandOutput(*outputField, pattern, values);
        output = resolveOutput(*outputField, expanded);
        if (fileFormatOf(output) != fileFormat)
          fail(outputField->path, *outputField->value, "{format} must not change the extension");
      }
      const bool isFloat = settings.format == OutputFormat::Rgba32F;
      if (isFloat && (*fileFormat == FileFormat::Png || *fileFormat == FileFormat::Jpeg))
        fail(formatField ? formatField->path : outputField->path,
             formatField ? *formatField->value : *outputField->value,
             "float images need .exr or .tif (\"" + expanded + "\" is " + toString(*fileFormat) +
                 ")");
      if (!isFloat && *fileFormat == FileFormat::Exr)
        fail(formatField ? formatField->path : outputField->path,
             formatField ? *formatField->value : *outputField->value,
             ".exr holds float images; use \"format\": \"float\" (or a .png path)");
      job.output = output;
      checkImageMemory(f, prefix, settings, loaded);

      const auto [it, inserted] = outputs_.emplace(realOutput(output).string(), job.index);
      if (!inserted) {
        const Job& other = jobs_[it->second];
        fail(outputField->path, *outputField->value,
             "\"" + expanded + "\" is also the output of " + other.label +
                 "; every job needs its own output (use {view}, {method}, {index}, ... in the "
                 "path)");
      }
      jobs_.push_back(job);
      if (options_.work) ++options_.work->imagesExpanded;
    }
  }

  // One image (its pixels and its scene's meshes) within the budget of one image.
  void checkImageMemory(const Fields& f, const std::string& prefix, const RenderSettings& settings,
                        const LoadedScene& loaded) {
    const std::uint64_t image =
        imageMemoryBytes(settings.width, settings.height, settings.format, settings.samples);
    if (image + loaded.meshBytes > kImageMemoryBudget) {
      const Origin* size = find(f, "size");
      throw InputError(source(), size ? size->path : jsonMember(prefix, "size"),
                       std::to_string(settings.width) + "x" + std::to_string(settings.height),
                       "needs about " + mebibytes(image + loaded.meshBytes) + " (" +
                           mebibytes(image) + " for the " + toString(settings.format) + " image, " +
                           mebibytes(loaded.meshBytes) +
                           " for the scene's meshes); one image may use at most " +
                           mebibytes(kImageMemoryBudget) + " (docs/LIMITS.md)");
    }
    largestImage_ = std::max(largestImage_, image);
  }

  std::string expandOutput(const Origin& field, const std::string& pattern,
                           const TemplateValues& values) const {
    try {
      std::string expanded = expandTemplate(pattern, values);
      if (expanded.empty()) fail(field.path, *field.value, "expands to an empty path");
      if (const auto problem = outputPathProblem(expanded))
        fail(field.path, *field.value, *problem);
      return expanded;
    } catch (const TemplateError& e) {
      fail(field.path, *field.value, e.what());
    }
  }

  std::filesystem::path resolveOutput(const Origin& field, const std::string& expanded) {
    std::filesystem::path output(expanded);
    if (!options_.allowOutsideOutput) {
      if (output.is_absolute())
        fail(field.path, *field.value,
             "\"" + expanded +
                 "\": absolute paths are not allowed: outputs lie under the output folder "
                 "(--allow-outside-output allows them)");
      for (const std::filesystem::path& part : output)
        if (part == "..")
          fail(field.path, *field.value,
               "\"" + expanded +
                   "\": \"..\" is not allowed: outputs lie under the output folder "
                   "(--allow-outside-output allows it)");
    }
    if (output.is_relative()) output = outputDir_ / output;
    output = output.lexically_normal();
    if (!output.has_filename())
      fail(field.path, *field.value, "\"" + expanded + "\" names a folder, not a file");
    if (const auto problem = outputPathProblem(output.string()))
      fail(field.path, *field.value, "\"" + expanded + "\": " + *problem);
    if (!options_.allowOutsideOutput) {
      // A folder on the way (or the file itself) may be a symbolic link that leads elsewhere.
      std::filesystem::path real = realOutput(output);
      std::error_code error;
      bool resolved = true;
      // A link at the file itself, dangling or not (weakly_canonical keeps a dangling one).
      for (int hops = 0; std::filesystem::is_symlink(std::filesystem::symlink_status(real, error));
           ++hops) {
        const std::filesystem::path target = std::filesystem::read_symlink(real, error);
        if (error || hops == 40) {
          resolved = false;
          break;
        }
        real = std::filesystem::weakly_canonical(real.parent_path() / target, error);
        if (error) {
          resolved = false;
          break;
        }
      }
      if (!resolved || !isUnder(real, realOutputDir_))
        fail(field.path, *field.value,
             "\"" + expanded + "\" leads out of the output folder " + outputDir_.string() +
                 " through a symbolic link (" + real.string() +
                 "; --allow-outside-output allows it)");
    }
    return output;
  }

  // The output's folder with every symbolic link resolved, and its name: two jobs whose outputs
  // have the same real path write one file. Folders are resolved once each.
  std::filesystem::path realOutput(const std::filesystem::path& output) {
    const std::string folder = output.parent_path().string();
    auto it = realFolders_.find(folder);
    if (it == realFolders_.end()) {
      std::error_code error;
      std::filesystem::path real = std::filesystem::weakly_canonical(output.parent_path(), error);
      if (error) real = output.parent_path();
      it = realFolders_.emplace(folder, std::move(real)).first;
    }
    return it->second / output.filename();
  }

  JobList finish() {
    if (jobs_.empty()) throw InputError(source(), "jobs", "[]", "the file lists no jobs");
    // Memory: every scene stays loaded for the run, and framesInFlight images are in flight.
    std::uint64_t scenes = 0;
    for (const auto& [key, loaded] : scenes_) scenes += loaded.meshBytes;
    const std::uint64_t frames =
        largestImage_ * static_cast<std::uint64_t>(std::max(1, options_.framesInFlight));
    if (scenes + frames > kRunMemoryBudget)
      throw InputError(source(), "jobs", std::to_string(scenes_.size()) + " scenes",
                       "the run needs about " + mebibytes(scenes + frames) + " (" +
                           mebibytes(scenes) + " for the scenes' meshes, " + mebibytes(frames) +
                           " for " + std::to_string(std::max(1, options_.framesInFlight)) +
                           " frames in flight of the largest image); one run may use at most " +
                           mebibytes(kRunMemoryBudget) +
                           " (docs/LIMITS.md; split the file, or use fewer frames in flight)");
    JobList list;
    list.source = source();
    list.jobs = std::move(jobs_);
    return list;
  }

  std::filesystem::path baseDir_;
  JobFileOptions options_;
  std::filesystem::path outputDir_;
  std::filesystem::path realOutputDir_;
  std::vector<std::filesystem::path> sceneRoots_;  // canonical: the job file's folder, the others
  std::unordered_map<std::string, std::filesystem::path> realFolders_;
  std::map<std::string, LoadedScene> scenes_;
  std::map<std::pair<std::size_t, const Json*>, std::shared_ptr<const std::vector<Light>>> lights_;
  std::unordered_map<std::string, std::size_t> outputs_;
  std::vector<Job> jobs_;
  std::uint64_t largestImage_ = 0;  // bytes (facet/limits.hpp)
};

}  // namespace

JobList parseJobs(const std::string& text, const std::string& source, bool jsonLines,
                  const std::filesystem::path& baseDir, const JobFileOptions& options) {
  Reader reader(source, baseDir, options);
  try {
    return jsonLines ? reader.readLines(text) : reader.readJson(text);
  } catch (const Json::exception& e) {
    // Every type is checked before a value is read; this is a safety net.
    throw InputError(source, "(document)", "", e.what());
  }
}

JobList loadJobFile(const std::filesystem::path& path, const JobFileOptions& options) {
  const std::string name = path.string();
  const std::string text = readInputFile(path, kMaxJobFileBytes, "job file", "; use sweeps");
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool lines = ext == ".jsonl" || ext == ".ndjson";
  const std::filesystem::path base = std::filesystem::absolute(path).parent_path();
  return parseJobs(text, name, lines, base, options);
}

}  // namespace facet::batch
