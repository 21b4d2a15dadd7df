#include "facet/strict_json.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <type_traits>
#include <unordered_set>
#include <utility>
#include <vector>

#include "facet/errors.hpp"

namespace facet {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kQuotedLineLength = 60;
constexpr std::size_t kQuotedValueLength = 60;

// The 1-based line of a byte offset, and that line's text (for parse error messages).
std::pair<std::size_t, std::string> lineAt(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::size_t line =
      1 + static_cast<std::size_t>(
              std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
  const std::size_t start = offset == 0 ? std::string::npos : text.rfind('\n', offset - 1);
  const std::size_t begin = start == std::string::npos ? 0 : start + 1;
  std::size_t end = text.find('\n', begin);
  if (end == std::string::npos) end = text.size();
  std::string lineText = text.substr(begin, end - begin);
  if (!lineText.empty() && lineText.back() == '\r') lineText.pop_back();
  const auto first = lineText.find_first_not_of(" \t");
  lineText = first == std::string::npos ? std::string() : lineText.substr(first);
  if (lineText.size() > kQuotedLineLength)
    lineText = lineText.substr(0, kQuotedLineLength - 3) + "...";
  return {line, lineText};
}

// Where the document's first value begins: after a UTF-8 byte order mark, white space and
// comments (text.size() when there is none).
std::size_t documentStart(const std::string& text) {
  std::size_t i = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
    } else if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) return text.size();
    } else if (text.compare(i, 2, "/*") == 0) {
      i = text.find("*/", i + 2);
      if (i == std::string::npos) return text.size();
      i += 2;
    } else {
      return i;
    }
  }
  return text.size();
}

std::string withoutExceptionId(const std::string& what) {
  const auto bracket = what.find("] ");
  if (what.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
    return what.substr(bracket + 2);
  return what;
}

// The document, built in one pass by a SAX handler of Facet's own. nlohmann's parser with a
// callback (what this replaced) looks back over the parent array after each element it keeps
// (json_sax.hpp in 3.11.2), which made a 1,000,000-job array take minutes; its DOM parser without
// one searches an ordered object's keys on every insert. Here every value is appended where it
// belongs, so the work is linear in the size of the text. On the way, a key given twice in one
// object is an error (nlohmann would keep the last silently; a pasted "diffuse" twice is a
// mistake), and so is nesting deeper than kMaxDepth.
class StrictDocument {
 public:
  // `maxDepth` and `depthToCaller` serve parseJsonDocument: its own limit, thrown as JsonTooDeep.
  StrictDocument(const std::string& source, const StrictJsonOptions& options, Json& root,
                 std::size_t maxDepth = kMaxDepth, bool depthToCaller = false)
      : source_(source),
        options_(options),
        root_(root),
        maxDepth_(maxDepth),
        depthToCaller_(depthToCaller) {}

  bool null() { return value(Json(nullptr)); }
  bool boolean(bool b) { return value(Json(b)); }
  bool number_integer(Json::number_integer_t n) { return value(Json(n)); }
  bool number_unsigned(Json::number_unsigned_t n) { return value(Json(n)); }
  bool number_float(Json::number_float_t n, const Json::string_t&) { return value(Json(n)); }
  bool string(Json::string_t& text) { return value(Json(std::move(text))); }
  bool binary(Json::binary_t& bytes) { return value(Json::binary(std::move(bytes))); }

  bool start_object(std::size_t) { return open(false); }
  bool start_array(std::size_t) { return open(true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(Json::string_t& key) {
    Frame& frame = frames_.back();
    if (!frame.keys.insert(key).second)
      throw InputError(source_, jsonMember(frame.path, key), "(given twice)",
                       "duplicate key (each key may appear once per JSON object)");
    frame.key = std::move(key);
    return true;
  }

  // A syntax error, or a number too large for a double: thrown as nlohmann's DOM parser does,
  // and turned into an InputError naming the line by parseStrictJson.
  // For parseJsonDocument, a number too large for a double names the value's path.
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& error) {
    if constexpr (std::is_same_v<Exception, Json::out_of_range>) {
      if (depthToCaller_)
        throw JsonNumberTooLarge(childPath(false), token,
                                 position >= token.size() ? position - token.size() : 0);
    }
    throw error;
  }

  std::size_t valuesRead() const { return values_; }

 private:
  struct Frame {
    Json* container;
    bool array;
    std::string path;
    std::unordered_set<std::string> keys;
    std::string key;
    std::size_t index;
  };

  // Files nest a few levels; a hostile file nesting thousands would cost memory and stack.
  static constexpr std::size_t kMaxDepth = 64;

  bool open(bool array) {
    if (frames_.size() >= maxDepth_ && depthToCaller_)
      throw JsonTooDeep(frames_.size() + 1, maxDepth_);
    if (frames_.size() >= maxDepth_)
      throw InputError(source_, childPath(array),
                       "(nested " + std::to_string(frames_.size()) + " deep)",
                       "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
    std::string path = childPath(array);
    Json* container = place(array ? Json::array() : Json::object());
    frames_.push_back({container, array, std::move(path), {}, {}, 0});
    return true;
  }

  bool close() {
    frames_.pop_back();
    elementDone();
    return true;
  }

  bool value(Json&& v) {
    place(std::move(v));
    elementDone();
    return true;
  }

  // Appends `v` to the open container (or makes it the document) and returns where it is. An
  // object's member goes at the end of its ordered map without a search (keys are unique).
  Json* place(Json&& v) {
    ++values_;
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& parent = frames_.back();
    if (parent.array) {
      auto& elements = parent.container->get_ref<Json::array_t&>();
      elements.push_back(std::move(v));
      return &elements.back();
    }
    auto& members =
        static_cast<Json::object_t::Container&>(parent.container->get_ref<Json::object_t&>());
    members.emplace_back(parent.key, std::move(v));
    return &members.back().second;
  }

  std::string childPath(bool array) const {
    if (frames_.empty())
      return array && options_.rootPath.empty() ? options_.topArrayName : options_.rootPath;
    const Frame& parent = frames_.back();
    return parent.array ? jsonElement(parent.path, parent.index)
                        : jsonMember(parent.path, parent.key);
  }

  void elementDone() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }

  const std::string& source_;
  const StrictJsonOptions& options_;
  Json& root_;
  std::size_t maxDepth_;
  bool depthToCaller_;
  std::vector<Frame> frames_;
  std::size_t values_ = 0;
};

}  // namespace

Json parseStrictJson(const std::string& text, const std::string& source,
                     const StrictJsonOptions& options) {
  auto lineField = [&](std::size_t line) {
    return "line " + std::to_string(options.firstLine + line - 1);
  };
  try {
    Json root;
    StrictDocument document(source, options, root);
    Json::sax_parse(text, &document, Json::input_format_t::json, /*strict=*/true,
                    /*ignore_comments=*/true);
    if (options.valuesRead) *options.valuesRead += document.valuesRead();
    return root;
  } catch (const Json::parse_error& e) {
    // A file that is not JSON at all (a job file naming /etc/passwd as its scene) is not quoted:
    // its first line may be anything.
    if (const std::size_t start = documentStart(text);
        start < text.size() && text[start] != '{' && text[start] != '[')
      throw InputError(source, lineField(lineAt(text, start).first), "(not shown)",
                       "not JSON: a JSON document begins with { or [ (the text is not quoted)");
    // e.byte counts from 1 and points at (or just past) the offending character.
    const auto [line, lineText] = lineAt(text, e.byte == 0 ? 0 : e.byte - 1);
    throw InputError(source, lineField(line), "\"" + lineText + "\"",
                     "invalid JSON: " + withoutExceptionId(e.what()));
  } catch (const Json::out_of_range& e) {
    // A number too large for a double ("1e400"): nlohmann names the token but not where it is.
    const std::string why = withoutExceptionId(e.what());
    std::size_t offset = std::string::npos;
    if (const auto open = why.find('\''), close = why.rfind('\'');
        open != std::string::npos && close > open) {
      offset = text.find(why.substr(open + 1, close - open - 1));
    }
    if (offset == std::string::npos)
      throw InputError(source, options.rootPath.empty() ? "(document)" : options.rootPath, "",
                       "invalid JSON: " + why);
    const auto [line, lineText] = lineAt(text, offset);
    throw InputError(source, lineField(line), "\"" + lineText + "\"", "invalid JSON: " + why);
  }
}

JsonTooDeep::JsonTooDeep(std::size_t depth, std::size_t limit)
    : std::runtime_error("JSON nested " + std::to_string(depth) + " deep, deeper than " +
                         std::to_string(limit) + " levels"),
      depth_(depth),
      limit_(limit) {}

JsonNumberTooLarge::JsonNumberTooLarge(std::string path, std::string token, std::size_t byte)
    : std::runtime_error("number too large for a double: " + token),
      path_(std::move(path)),
      token_(std::move(token)),
      byte_(byte) {}

Json parseJsonDocument(std::string_view text, const std::string& source, std::size_t maxDepth,
                       std::size_t* valuesRead) {
  const StrictJsonOptions options;
  Json root;
  StrictDocument document(source, options, root, maxDepth, /*depthToCaller=*/true);
  Json::sax_parse(text.data(), text.data() + text.size(), &document, Json::input_format_t::json,
                  /*strict=*/true, /*ignore_comments=*/false);
  if (valuesRead) *valuesRead += document.valuesRead();
  return root;
}

std::string jsonMember(const std::string& prefix, std::string_view key) {
  if (prefix.empty()) return std::string(key);
  if (prefix.back() == ':') return prefix + " " + std::string(key);
  return prefix + "." + std::string(key);
}

std::string jsonElement(const std::string& prefix, std::size_t index) {
  return prefix + "[" + std::to_string(index) + "]";
}

std::string quotedJson(const Json& value) {
  std::string text = value.dump();
  if (text.size() > kQuotedValueLength) text = text.substr(0, kQuotedValueLength - 3) + "...";
  return text;
}

std::optional<std::string> specialFileProblem(const std::filesystem::path& path,
                                              const std::string& kind) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return std::nullopt;
  const char* what = nullptr;
  if (S_ISDIR(info.st_mode))
    what = "a directory";
  else if (S_ISFIFO(info.st_mode))
    what = "a FIFO (named pipe)";
  else if (S_ISSOCK(info.st_mode))
    what = "a socket";
  else if (S_ISCHR(info.st_mode))
    what = "a character device";
  else if (S_ISBLK(info.st_mode))
    what = "a block device";
  else if (!S_ISREG(info.st_mode))
    what = "not a regular file";
  if (!what) return std::nullopt;
  return "is " + std::string(what) + ", not a " + kind;
}

std::string readInputFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                          const std::string& kind, const std::string& hint) {
  const std::string name = path.string();
  const std::string tooLarge =
      "too large for a " + kind + " (limit " + std::to_string(maxBytes) + " bytes" + hint + ")";
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    throw InputError(name, "file", name, "no such file");
  }
  // A FIFO or a device is refused before it is opened (opening one may block or act).
  if (const auto problem = specialFileProblem(path, kind))
    throw InputError(name, "file", name, *problem);
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > maxBytes) {
    throw InputError(name, "file", std::to_string(size) + " bytes", tooLarge);
  }
  // O_NONBLOCK: if the path was replaced by a FIFO since the check, open() does not wait for a
  // writer, and fstat() below sees it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(name, "file", name, "cannot be opened for reading");
  struct stat opened {};
  if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
    ::close(fd);
    throw InputError(name, "file", name, "is not a regular file, not a " + kind);
  }
  std::string text;
  char chunk[1 << 14];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      throw InputError(name, "file", name, "read error");
    }
    if (n == 0) break;
    text.append(chunk, static_cast<std::size_t>(n));
    if (text.size() > maxBytes) {
      ::close(fd);
      throw InputError(name, "file", name, tooLarge);
    }
  }
  ::close(fd);
  return text;
}

}  // namespace facet
