// SPDX-License-Identifier: MIT
// libFuzzer target for facet_batch's job files (docs/BATCH.md): the input is parsed and expanded
// as JSON, or as JSON Lines when its size is odd, with its scene paths relative to a scratch
// folder that holds three small scene files (a.json, b.json with named objects and lights,
// c.json that places the glTF model m.gltf) and the model. No device: the job file reader
// never needs one. Any result is fine except a crash, a sanitizer report, a hang or an exception
// other than InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "batch/job.hpp"
#include "facet/errors.hpp"
#include "fuzz_scratch.hpp"

extern "C" const char* __lsan_default_suppressions() {
  // As in loader_fuzzer.cpp: OpenImageIO's PNG and JPEG readers leak on corrupt files.
  return "leak:libOpenImageIO.so\n";
}

namespace {

const facet::fuzz::Scratch& scenes() {
  static const facet::fuzz::Scratch scratch;
  return scratch;
}

void writeScenes(const facet::fuzz::Scratch& s) {
  s.write("a.json", R"({"objects": [{"shape": "sphere", "segments": 8, "rings": 4}],
 "lights": [{"type": "point", "position": [2, 2, 3]}]})");
  s.write("b.json", R"({"method": "gouraud",
 "materials": {"red": {"diffuse": [0.8, 0.1, 0.1]}},
 "objects": [{"name": "ball", "shape": "sphere", "segments": 8, "rings": 4, "material": "red"},
             {"name": "floor", "shape": "plane", "translate": [0, -1, 0]}],
 "lights": [{"type": "spot", "position": [0, 3, 0], "spot_direction": [0, -1, 0],
             "attach": {"node": "ball"}},
            {"type": "directional", "direction": [0, -1, -1], "attach": "camera"}]})");
  s.write("c.json", R"({"models": [{"name": "m", "file": "m.gltf"}]})");
  // One triangle, its buffer embedded as a data URI.
  s.write("m.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"name": "tri", "mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0]}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}],
 "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = [] {
    writeScenes(scenes());
    return true;
  }();
  (void)ready;
  const std::string text(reinterpret_cast<const char*>(data), size);
  facet::batch::JobFileOptions options;
  // Never created or written: the reader only checks where the outputs would lie.
  options.outputDir = scenes().root() / "out";
  options.framesInFlight = 1 + static_cast<int>(size % 3);
  try {
    facet::batch::parseJobs(text, size % 2 ? "jobs.jsonl" : "jobs.json", size % 2 == 1,
                            scenes().root(), options);
  } catch (const facet::InputError&) {
  }
  return 0;
}
