#include "script.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "facet/errors.hpp"

namespace facet::view {
namespace {

constexpr int kMaxWindowSize = 16384;
constexpr int kMaxWaitFrames = 100000;
constexpr double kMaxDrag = 100000.0;

bool validName(const std::string& name) {
  if (name.empty() || name.size() > 100) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return name.front() != '.';
}

}  // namespace

std::vector<ScriptEvent> parseScript(const std::string& text, const std::string& source,
                                     const std::function<bool(const std::string&)>& isKey) {
  std::vector<ScriptEvent> events;
  std::istringstream lines(text);
  std::string raw;
  int number = 0;
  while (std::getline(lines, raw)) {
    ++number;
    std::string line = raw.substr(0, raw.find('#'));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string command;
    if (!(words >> command)) continue;
    std::vector<std::string> args;
    for (std::string word; words >> word;) args.push_back(word);

    const std::string field = "line " + std::to_string(number);
    auto fail = [&](const std::string& why) -> void { throw InputError(source, field, raw, why); };
    auto arity = [&](std::size_t n, const char* usage) {
      if (args.size() != n) fail(std::string("expected ") + usage);
    };
    auto real = [&](const std::string& word, double limit) {
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(word, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != word.size() || !std::isfinite(value) || std::abs(value) > limit)
        fail("\"" + word + "\" is not a number in [-" + std::to_string(static_cast<long>(limit)) +
             ", " + std::to_string(static_cast<long>(limit)) + "]");
      return value;
    };
    auto whole = [&](const std::string& word, int minimum, int maximum) {
      std::size_t used = 0;
      long value = 0;
      try {
        value = std::stol(word, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != word.size() || value < minimum || value > maximum)
        fail("\"" + word + "\" is not an integer in [" + std::to_string(minimum) + ", " +
             std::to_string(maximum) + "]");
      return static_cast<int>(value);
    };

    ScriptEvent event;
    event.line = number;
    if (command == "key") {
      arity(1, "key NAME");
      if (!isKey(args[0])) fail("no key is named \"" + args[0] + "\" (see --help)");
      event.kind = ScriptEvent::Kind::Key;
      event.name = args[0];
    } else if (command == "drag" || command == "pan") {
      arity(2, (command + " DX DY").c_str());
      event.kind = command == "drag" ? ScriptEvent::Kind::Drag : ScriptEvent::Kind::Pan;
      event.x = real(args[0], kMaxDrag);
      event.y = real(args[1], kMaxDrag);
    } else if (command == "scroll") {
      arity(1, "scroll N");
      event.kind = ScriptEvent::Kind::Scroll;
      event.x = real(args[0], 1000.0);
    } else if (command == "wait") {
      arity(1, "wait FRAMES");
      event.kind = ScriptEvent::Kind::Wait;
      event.x = whole(args[0], 1, kMaxWaitFrames);
    } else if (command == "resize") {
      arity(2, "resize WIDTH HEIGHT");
      event.kind = ScriptEvent::Kind::Resize;
      event.x = whole(args[0], 1, kMaxWindowSize);
      event.y = whole(args[1], 1, kMaxWindowSize);
    } else if (command == "minimise" || command == "minimize") {
      arity(0, "minimise (no arguments)");
      event.kind = ScriptEvent::Kind::Minimise;
    } else if (command == "restore") {
      arity(0, "restore (no arguments)");
      event.kind = ScriptEvent::Kind::Restore;
    } else if (command == "screenshot") {
      arity(1, "screenshot NAME");
      if (!validName(args[0]))
        fail("a screenshot name is letters, digits, '_', '-' and '.' (not first), at most 100");
      event.kind = ScriptEvent::Kind::Screenshot;
      event.name = args[0];
    } else {
      fail("unknown command \"" + command +
           "\" (known: key, drag, pan, scroll, wait, resize, minimise, restore, screenshot)");
    }
    events.push_back(event);
  }
  return events;
}

std::vector<ScriptEvent> loadScript(const std::filesystem::path& path,
                                    const std::function<bool(const std::string&)>& isKey) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw InputError(path.string(), "file", path.string(), "no such file");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path.string(), "file", path.string(), "cannot be read");
  std::ostringstream text;
  text << file.rdbuf();
  return parseScript(text.str(), path.string(), isKey);
}

}  // namespace facet::view
