// Scripted runs (--script FILE): input events played one after another between frames, so that a
// test drives the real window exactly as a user would. The format is in docs/VIEWER.md.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace facet::view {

struct ScriptEvent {
  enum class Kind {
    Key,       // key NAME: a key press, by the name --help lists
    Drag,      // drag DX DY: a left-button drag of (DX, DY) pixels
    Pan,       // pan DX DY: a right-button drag
    Scroll,    // scroll N: wheel steps, positive towards the scene
    Wait,      // wait N: N frames are presented (or skipped while minimised)
    Resize,    // resize W H: the window's size, waited for
    Minimise,  // minimise / restore
    Restore,
    Screenshot,  // screenshot NAME: the next presented frame to NAME.png, its scene to NAME.json
  };
  Kind kind = Kind::Wait;
  std::string name;  // Key, Screenshot
  double x = 0.0;    // Drag, Pan: dx; Scroll: steps; Wait: frames; Resize: width
  double y = 0.0;    // Drag, Pan: dy; Resize: height
  int line = 0;
};

// Parses a script; `isKey` says whether a key name exists. Throws InputError naming the file,
// "line N" and the line's text.
std::vector<ScriptEvent> parseScript(const std::string& text, const std::string& source,
                                     const std::function<bool(const std::string&)>& isKey);
std::vector<ScriptEvent> loadScript(const std::filesystem::path& path,
                                    const std::function<bool(const std::string&)>& isKey);

}  // namespace facet::view
