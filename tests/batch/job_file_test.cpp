// The job file reader and the shard choice, without a device: expansion order, templates,
// overrides read with the scene file's rules, and messages that name the file, job and field.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "batch/job.hpp"
#include "batch/output_template.hpp"
#include "batch/shard.hpp"
#include "facet/errors.hpp"
#include "facet/scene_loader.hpp"

namespace facet::batch {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(FACET_SOURCE_DIR) / "scenes";
const std::filesystem::path kOut = "/batch-out";

JobList parse(const std::string& text, bool lines = false) {
  return parseJobs(text, "jobs.json", lines, kScenes, JobFileOptions{kOut});
}

std::string errorOf(const std::string& text, bool lines = false) {
  try {
    parse(text, lines);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string rel(const Job& job) {
  return job.output.lexically_relative(kOut).string();
}

TEST(JobFile, SweepIsTheProductInWrittenOrderWithViewsInnermost) {
  const JobList list = parse(R"({"jobs": [{"scene": "lecture_sphere.json",
    "output": "{method}_{size}_{view}.png", "turntable": {"views": 2},
    "sweep": {"method": ["flat", "phong"], "size": [[8, 4], 16]}}]})");
  std::vector<std::string> names;
  for (const Job& job : list.jobs) names.push_back(rel(job));
  EXPECT_EQ(names,
            (std::vector<std::string>{"flat_8x4_0.png", "flat_8x4_1.png", "flat_16x16_0.png",
                                      "flat_16x16_1.png", "phong_8x4_0.png", "phong_8x4_1.png",
                                      "phong_16x16_0.png", "phong_16x16_1.png"}));
  for (std::size_t i = 0; i < list.jobs.size(); ++i) EXPECT_EQ(list.jobs[i].index, i);
  EXPECT_EQ(list.jobs[2].settings.width, 16);
  EXPECT_EQ(list.jobs[0].settings.height, 4);
  EXPECT_EQ(list.jobs[4].settings.method, ShadingMethod::Phong);
  EXPECT_EQ(list.jobs[3].label, "jobs[0] #3");
}

TEST(JobFile, ScenesAreLoadedOncePerFileAndShared) {
  const JobList list = parse(R"([{"scene": "lecture_sphere.json", "output": "a.png"},
    {"scene": "./lecture_sphere.json", "output": "b.png"}, {"scene": "@default", "output": "c.png"}])");
  ASSERT_EQ(list.jobs.size(), 3u);
  EXPECT_EQ(list.jobs[0].scene, list.jobs[1].scene);
  EXPECT_NE(list.jobs[0].scene, list.jobs[2].scene);
  EXPECT_EQ(list.jobs[2].scene->objects.size(), defaultScene().objects.size());
}

TEST(JobFile, TurntableOrbitsTheCameraAboutItsTarget) {
  const JobList list = parse(R"({"jobs": [{"scene": "lecture_sphere.json", "output": "{angle}.png",
    "camera": {"position": [0, 1, 4], "target": [0, 1, 0]}, "turntable": {"views": 4}}]})");
  ASSERT_EQ(list.jobs.size(), 4u);
  const glm::vec3 expected[] = {{0, 1, 4}, {4, 1, 0}, {0, 1, -4}, {-4, 1, 0}};
  for (int i = 0; i < 4; ++i) {
    const Camera& c = list.jobs[static_cast<std::size_t>(i)].camera;
    EXPECT_NEAR(c.position.x, expected[i].x, 1e-5) << i;
    EXPECT_NEAR(c.position.y, expected[i].y, 1e-5) << i;
    EXPECT_NEAR(c.position.z, expected[i].z, 1e-5) << i;
    EXPECT_EQ(c.target, glm::vec3(0, 1, 0));
    EXPECT_NEAR(glm::length(c.up - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  }
  EXPECT_EQ(rel(list.jobs[1]), "90.png");
  EXPECT_EQ(rel(list.jobs[3]), "270.png");
}

TEST(JobFile, CameraFieldsMergeOverTheScenesAndDefaults) {
  const JobList list =
      parse(R"({"defaults": {"scene": "lecture_sphere.json", "camera": {"fov_y": 30}},
    "jobs": [{"output": "a.png", "camera": {"near": 0.5}}, {"output": "b.png"}]})");
  EXPECT_FLOAT_EQ(list.jobs[0].camera.fovYDegrees, 30.0f);
  EXPECT_FLOAT_EQ(list.jobs[0].camera.nearPlane, 0.5f);
  EXPECT_EQ(list.jobs[0].camera.position, glm::vec3(0, 0, 3));  // the scene's
  EXPECT_FLOAT_EQ(list.jobs[1].camera.nearPlane, 0.1f);
}

TEST(JobFile, LightsReplaceTheScenesAndMayAttachToItsObjects) {
  const JobList list = parse(R"({"jobs": [{"scene": "lecture_sphere.json", "output": "a.png",
    "lights": [{"type": "point", "position": [0, 2, 0], "attach": {"node": "sphere"}},
               {"type": "directional", "direction": [0, 0, 1]}]}]})");
  ASSERT_TRUE(list.jobs[0].lights);
  ASSERT_EQ(list.jobs[0].lights->size(), 2u);
  EXPECT_EQ((*list.jobs[0].lights)[0].attachment, LightAttachment::Node);
  EXPECT_EQ((*list.jobs[0].lights)[0].node, 0);
  const Scene scene = composeScene(list.jobs[0]);
  EXPECT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].mesh, list.jobs[0].scene->objects[0].mesh);
}

TEST(JobFile, FormatFollowsTheExtension) {
  const JobList list = parse(R"([{"scene": "@default", "output": "a.exr"},
    {"scene": "@default", "output": "b.JPG", "jpeg_quality": 70}, {"scene": "@default", "output": "c.png", "format": "srgb8"}])");
  EXPECT_EQ(list.jobs[0].settings.format, OutputFormat::Rgba32F);
  EXPECT_EQ(list.jobs[0].fileFormat, FileFormat::Exr);
  EXPECT_EQ(list.jobs[1].fileFormat, FileFormat::Jpeg);
  EXPECT_EQ(list.jobs[1].encoding.jpegQuality, 70);
  EXPECT_EQ(list.jobs[2].settings.format, OutputFormat::Rgba8Srgb);
  EXPECT_EQ(list.jobs[2].encoding.pngFilter, PngFilter::None);
}

TEST(JobFile, SamplesComeFromTheJobElseTheScene) {
  const JobList list = parse(R"([{"scene": "@default", "output": "a.png"},
    {"scene": "@default", "output": "{samples}x.png", "samples": 4},
    {"scene": "@default", "output": "s{samples}.png", "sweep": {"samples": [1, 4]}}])");
  ASSERT_EQ(list.jobs.size(), 4u);
  EXPECT_EQ(list.jobs[0].settings.samples, 1);
  EXPECT_EQ(list.jobs[1].settings.samples, 4);
  EXPECT_EQ(list.jobs[1].output.filename(), "4x.png");
  EXPECT_EQ(list.jobs[2].settings.samples, 1);
  EXPECT_EQ(list.jobs[3].settings.samples, 4);
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "a.png", "samples": 2}])"),
            "jobs.json: jobs[0].samples = 2: must be 1 or 4");
}

// A glTF model as a job's scene, rendered as `facet model.glb` renders it; its 8-bit images are
// sRGB-encoded unless the job says otherwise (glTF colours are linear).
TEST(JobFile, AGltfModelIsASceneAndItsImagesDefaultToSrgb) {
  const std::filesystem::path cases =
      std::filesystem::path(FACET_SOURCE_DIR) / "tests/data/gltf/tinygltf-cases";
  const JobList list = parseJobs(R"([{"scene": "box01.glb", "output": "a.png"},
    {"scene": "box01.glb", "output": "b.png", "format": "rgba8"},
    {"scene": "box01.glb", "output": "c.exr"},
    {"scene": "@default", "output": "d.png"}])",
                                 "jobs.json", false, cases, JobFileOptions{kOut});
  ASSERT_EQ(list.jobs.size(), 4u);
  ASSERT_EQ(list.jobs[0].scene->objects.size(), 1u);
  EXPECT_EQ(list.jobs[0].scene->lights.size(), 1u);  // the headlight of a file without lights
  EXPECT_EQ(list.jobs[0].settings.format, OutputFormat::Rgba8Srgb);
  EXPECT_EQ(list.jobs[1].settings.format, OutputFormat::Rgba8);
  EXPECT_EQ(list.jobs[2].settings.format, OutputFormat::Rgba32F);
  EXPECT_EQ(list.jobs[3].settings.format, OutputFormat::Rgba8);  // scene files: no gamma
}

TEST(JobFile, JsonLinesNameTheLine) {
  const std::string text =
      "{\"scene\": \"@default\", \"output\": \"a.png\"}\n\n{\"scene\": \"@default\", \"output\": "
      "\"b.png\", \"size\": 0}\n";
  EXPECT_EQ(errorOf(text, true), "jobs.json: line 3: size = 0: must be in [1, 65536]");
  EXPECT_EQ(parse("{\"scene\": \"@default\", \"output\": \"a.png\"}\n", true).jobs[0].label,
            "line 1");
}

TEST(JobFile, ErrorsNameTheFileTheJobAndTheField) {
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "a.png", "methd": "flat"}])"),
            "jobs.json: jobs[0].methd = \"flat\": unknown field (allowed here: scene, output, "
            "size, method, format, samples, camera, lights, turntable, sweep, png_level, "
            "png_filter, jpeg_quality)");
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "a.png", "size": 4, "size": 5}])"),
            "jobs.json: jobs[0].size = (given twice): duplicate key (each key may appear once "
            "per JSON object)");
  EXPECT_EQ(errorOf(R"([{"output": "a.png"}])"),
            "jobs.json: jobs[0].scene = (missing): every job needs a scene: a scene file "
            "(relative to the job file) or \"@default\"");
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "a.png", "camera": {"fov_y": 200}}])"),
            "jobs.json: jobs[0].camera.fov_y = 200: must be in (0, 180) degrees");
  EXPECT_EQ(
      errorOf(
          R"({"defaults": {"camera": {"far": 0.01}}, "jobs": [{"scene": "@default", "output": "a.png"}]})"),
      errorOf(
          R"({"defaults": {"camera": {"far": 0.01}}, "jobs": [{"scene": "@default", "output": "a.png"}]})"));
  EXPECT_NE(
      errorOf(
          R"({"defaults": {"camera": {"far": 0.01}}, "jobs": [{"scene": "@default", "output": "a.png"}]})")
          .find("jobs.json: defaults.camera.far = "),
      std::string::npos);
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "a.gif"}])"),
            "jobs.json: jobs[0].output = \"a.gif\": \"a.gif\": unknown image type; end the path "
            "in .png, .jpg, .exr or .tif");
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "a.png", "format": "float"}])"),
            "jobs.json: jobs[0].format = \"float\": float images need .exr or .tif (\"a.png\" is "
            "png)");
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "{sene}.png"}])"),
            "jobs.json: jobs[0].output = \"{sene}.png\": unknown placeholder {sene} (known: "
            "scene, method, width, height, size, format, view, views, angle, index, entry, n, "
            "camera, lights, samples, png_level, png_filter, jpeg_quality)");
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "a.png", "sweep": {"method": []}}])"),
            "jobs.json: jobs[0].sweep.method = []: expected a non-empty array of the values to "
            "sweep over");
  EXPECT_EQ(
      errorOf(
          R"([{"scene": "@default", "output": "a.png", "turntable": {"views": 2, "axis": [0, 0, 0]}}])"),
      "jobs.json: jobs[0].turntable.axis = [0,0,0]: must not be zero");
  EXPECT_EQ(errorOf("[]"), "jobs.json: jobs = []: the file lists no jobs");
}

// Camera fields layered from several places (defaults, the job, a sweep value) are each named
// where they were written, also by the checks of the camera as a whole.
TEST(JobFile, OverrideErrorsNameTheFieldWhereItWasWritten) {
  EXPECT_EQ(errorOf(R"({"defaults": {"camera": {"far": 0.05}},
    "jobs": [{"scene": "@default", "output": "a.png", "camera": {"near": 0.5}}]})"),
            "jobs.json: defaults.camera.far = 0.05: must be finite and greater than near (0.5)");
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "{n}.png",
    "sweep": {"camera": [{"fov_y": 30}, {"fov_y": 200}]}}])"),
            "jobs.json: jobs[0].sweep.camera[1].fov_y = 200: must be in (0, 180) degrees");
  EXPECT_EQ(errorOf(R"({"defaults": {"camera": {"fovy": 30}},
    "jobs": [{"scene": "@default", "output": "a.png"}]})"),
            "jobs.json: defaults.camera.fovy = 30: unknown field (allowed here: position, target, "
            "up, projection, fov_y, ortho_height, near, far)");
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "a.png", "camera": {"near": "0.1"}}])"),
            "jobs.json: jobs[0].camera.near = \"0.1\": expected a number");
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "a.png",
    "lights": [{"type": "point"}, {"type": "spot", "position": [0, 1, 0]}]}])"),
            "jobs.json: jobs[0].lights[1].spot_cutoff = (missing): a spot light needs the "
            "half-angle of its cone, in [0, 90] degrees");
  EXPECT_EQ(errorOf(R"([{"scene": "lecture_sphere.json", "output": "a.png",
    "lights": [{"attach": {"node": 3}}]}])"),
            "jobs.json: jobs[0].lights[0].attach.node = 3: object index out of range (1 objects)");
  EXPECT_EQ(
      errorOf(R"([{"scene": "@default", "output": "{n}.png",
    "sweep": {"lights": [[], {"type": "point"}]}}])"),
      "jobs.json: jobs[0].sweep.lights[1] = {\"type\":\"point\"}: expected a JSON array [...]");
}

// A sweep over other fields repeats the same written lights: they are read once per scene.
TEST(JobFile, TheSameLightsOfTheSameSceneAreSharedAcrossJobs) {
  const JobList list = parse(R"([{"scene": "lecture_sphere.json", "output": "{method}.png",
    "lights": [{"type": "point", "position": [0, 2, 0]}],
    "sweep": {"method": ["flat", "gouraud", "phong"]}},
    {"scene": "@default", "output": "d.png", "lights": [{"type": "point", "position": [0, 2, 0]}]}])");
  ASSERT_EQ(list.jobs.size(), 4u);
  ASSERT_TRUE(list.jobs[0].lights);
  EXPECT_EQ(list.jobs[0].lights, list.jobs[1].lights);
  EXPECT_EQ(list.jobs[0].lights, list.jobs[2].lights);
  ASSERT_TRUE(list.jobs[3].lights);
  EXPECT_NE(list.jobs[0].lights, list.jobs[3].lights);  // another scene, another reading
  EXPECT_EQ(list.jobs[3].lights->at(0).position, glm::vec4(0, 2, 0, 1));
}

TEST(JobFile, DuplicateOutputsAcrossJobsAreAnError) {
  // ".." is refused under the output folder by default; allowed, it is normalised first.
  JobFileOptions outside{kOut};
  outside.allowOutsideOutput = true;
  std::string error;
  try {
    parseJobs(R"([{"scene": "@default", "output": "x/a.png"},
                  {"scene": "lecture_sphere.json", "output": "x/../x/a.png"}])",
              "jobs.json", false, kScenes, outside);
  } catch (const InputError& e) {
    error = e.what();
  }
  EXPECT_EQ(error,
            "jobs.json: jobs[1].output = \"x/../x/a.png\": \"x/../x/a.png\" is also the output "
            "of jobs[0]; every job needs its own output (use {view}, {method}, {index}, ... in "
            "the path)");
  EXPECT_EQ(errorOf(R"([{"scene": "@default", "output": "x/a.png"},
                        {"scene": "@default", "output": "./x//a.png"}])"),
            "jobs.json: jobs[1].output = \"./x//a.png\": \"./x//a.png\" is also the output "
            "of jobs[0]; every job needs its own output (use {view}, {method}, {index}, ... in "
            "the path)");
}

TEST(JobFile, TooManyImagesIsAnError) {
  EXPECT_NE(errorOf(R"([{"scene": "@default", "output": "{index}.png",
    "sweep": {"png_level": [0,1,2,3,4,5,6,7,8,9]}, "turntable": {"views": 200000}}])")
                .find("more than 1000000 images"),
            std::string::npos);
}

TEST(OutputTemplate, ExpandsPadsAndEscapes) {
  TemplateValues values{{"view", std::int64_t{7}}, {"scene", std::string("teapot")}};
  EXPECT_EQ(expandTemplate("{{{scene}}}_{view:03}", values), "{teapot}_007");
  EXPECT_THROW(expandTemplate("{scene:03}", values), TemplateError);
  EXPECT_THROW(checkTemplate("{view"), TemplateError);
  EXPECT_THROW(checkTemplate("view}"), TemplateError);
  EXPECT_THROW(checkTemplate("{view:3}"), TemplateError);
}

Environment fakeEnvironment(std::map<std::string, std::string> vars) {
  return [vars](const std::string& name) -> std::optional<std::string> {
    const auto it = vars.find(name);
    if (it == vars.end()) return std::nullopt;
    return it->second;
  };
}

TEST(Shards, EveryJobBelongsToExactlyOneShard) {
  for (int count : {1, 2, 3, 8}) {
    std::multiset<std::size_t> seen;
    for (int i = 0; i < count; ++i) {
      const Shard s = chooseShard("" + std::to_string(i) + "/" + std::to_string(count),
                                  std::nullopt, fakeEnvironment({}));
      for (std::size_t job = 0; job < 50; ++job)
        if (s.owns(job)) seen.insert(job);
    }
    for (std::size_t job = 0; job < 50; ++job) EXPECT_EQ(seen.count(job), 1u) << job;
  }
}

TEST(Shards, KubernetesAndSlurmIndicesCountFromTheirFirstTask) {
  Shard k =
      chooseShard(std::nullopt, std::nullopt,
                  fakeEnvironment({{"JOB_COMPLETION_INDEX", "3"}, {"FACET_SHARD_COUNT", "4"}}));
  EXPECT_EQ(k.index, 3);
  EXPECT_EQ(k.count, 4);
  Shard s = chooseShard(std::nullopt, std::nullopt,
                        fakeEnvironment({{"SLURM_ARRAY_TASK_ID", "7"},
                                         {"SLURM_ARRAY_TASK_MIN", "3"},
                                         {"SLURM_ARRAY_TASK_STEP", "2"},
                                         {"SLURM_ARRAY_TASK_MAX", "9"},
                                         {"SLURM_ARRAY_TASK_COUNT", "4"}}));
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(chooseShard(std::nullopt, std::nullopt, fakeEnvironment({})).count, 1);
  EXPECT_THROW(
      chooseShard(std::nullopt, std::nullopt, fakeEnvironment({{"JOB_COMPLETION_INDEX", "3"}})),
      InputError);
  EXPECT_THROW(chooseShard(std::string("2/2"), std::nullopt, fakeEnvironment({})), InputError);
}

}  // namespace
}  // namespace facet::batch
