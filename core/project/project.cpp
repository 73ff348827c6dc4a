#include "core/project/project.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/base/file_util.h"
#include "core/base/limits.h"
#include "core/base/utf8.h"
#include "core/io/clip_io.h"

namespace choros {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string RelativeTo(const std::string& path, const std::string& dir) {
  if (path.empty() || dir.empty()) return path;
  std::error_code ec;
  const fs::path rel = fs::proximate(fs::path(path), fs::path(dir), ec);
  return ec ? path : rel.generic_string();
}

std::string Resolve(const std::string& path, const std::string& dir) {
  if (path.empty()) return path;
  const fs::path p(path);
  if (p.is_absolute() || dir.empty()) return p.lexically_normal().string();
  return (fs::path(dir) / p).lexically_normal().string();
}

json EdgesToJson(const std::vector<EdgeRef>& edges) {
  json out = json::array();
  for (const EdgeRef& e : edges) out.push_back({e.from, e.to});
  return out;
}

// The value of a JSON integer that fits an int; nothing for any other value (never truncated
// modulo 2^32: 4294967396 is not 100).
std::optional<int> ToInt(const json& v) {
  if (v.is_number_unsigned()) {
    const std::uint64_t u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(INT_MAX)) return std::nullopt;
    return static_cast<int>(u);
  }
  if (v.is_number_integer()) {
    const std::int64_t i = v.get<std::int64_t>();
    if (i < INT_MIN || i > INT_MAX) return std::nullopt;
    return static_cast<int>(i);
  }
  return std::nullopt;
}

constexpr const char* kIntRange = "must be an integer from -2147483648 to 2147483647";

// Walks the document as nlohmann's parser does and records where it stops and the key path of
// the value there, for the errors nlohmann reports without either (a number beyond double's
// range: "1e400").
class KeyPathLocator final : public nlohmann::json_sax<json> {
 public:
  bool null() override { return Value(); }
  bool boolean(bool) override { return Value(); }
  bool number_integer(number_integer_t) override { return Value(); }
  bool number_unsigned(number_unsigned_t) override { return Value(); }
  bool number_float(number_float_t, const string_t&) override { return Value(); }
  bool string(string_t&) override { return Value(); }
  bool binary(binary_t&) override { return Value(); }
  bool start_object(std::size_t) override { return Push(false); }
  bool key(string_t& key) override {
    levels_.back().key = key;
    return true;
  }
  bool end_object() override { return Pop(); }
  bool start_array(std::size_t) override { return Push(true); }
  bool end_array() override { return Pop(); }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception&) override {
    token_ = last_token;
    token_offset_ = position >= last_token.size() ? position - last_token.size() : 0;
    return false;
  }

  // "synthesis.stitching.joint_cutoff_hz", "takes[0].pinned_boundaries[2]".
  [[nodiscard]] std::string path() const {
    std::string out;
    for (const Level& level : levels_) {
      if (level.array) {
        out += "[" + std::to_string(level.index) + "]";
      } else {
        out += (out.empty() ? "" : ".") + level.key;
      }
    }
    return out;
  }
  [[nodiscard]] const std::string& token() const { return token_; }
  [[nodiscard]] std::size_t token_offset() const { return token_offset_; }

 private:
  struct Level {
    bool array = false;
    std::string key;
    std::size_t index = 0;
  };
  bool Push(bool array) {
    levels_.push_back({array, {}, 0});
    return true;
  }
  bool Pop() {
    levels_.pop_back();
    return Value();
  }
  bool Value() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
    return true;
  }
  std::vector<Level> levels_;
  std::string token_;
  std::size_t token_offset_ = 0;
};

// Reads typed values out of the parsed document; the first problem wins and names its key path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[nodiscard]] bool ok() const { return !failed_; }
  [[nodiscard]] Error error() const { return error_; }

  const json* Object(const json& parent, const char* key, const std::string& path) {
    if (!parent.contains(key)) return nullptr;
    const json& v = parent.at(key);
    if (!v.is_object()) return Fail(path + key, "must be an object"), nullptr;
    return &v;
  }

  void Number(const json& obj, const char* key, const std::string& path, double& out) {
    if (!obj.contains(key) || !ok()) return;
    const json& v = obj.at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      return Fail(path + key, "must be a finite number");
    out = v.get<double>();
  }
  void Integer(const json& obj, const char* key, const std::string& path, int& out) {
    if (!obj.contains(key) || !ok()) return;
    const std::optional<int> v = ToInt(obj.at(key));
    if (!v) return Fail(path + key, kIntRange);
    out = *v;
  }
  void Unsigned(const json& obj, const char* key, const std::string& path, std::uint64_t& out) {
    if (!obj.contains(key) || !ok()) return;
    const json& v = obj.at(key);
    if (!v.is_number_unsigned()) return Fail(path + key, "must be a non-negative integer");
    out = v.get<std::uint64_t>();
  }
  void Bool(const json& obj, const char* key, const std::string& path, bool& out) {
    if (!obj.contains(key) || !ok()) return;
    const json& v = obj.at(key);
    if (!v.is_boolean()) return Fail(path + key, "must be true or false");
    out = v.get<bool>();
  }
  void String(const json& obj, const char* key, const std::string& path, std::string& out) {
    if (!obj.contains(key) || !ok()) return;
    const json& v = obj.at(key);
    if (!v.is_string()) return Fail(path + key, "must be a string");
    out = v.get<std::string>();
  }
  template <typename T>
  void OptionalNumber(const json& obj, const char* key, const std::string& path,
                      std::optional<T>& out) {
    if (!obj.contains(key) || obj.at(key).is_null() || !ok()) return;
    if constexpr (std::is_integral_v<T>) {
      int v = 0;
      Integer(obj, key, path, v);
      out = v;
    } else {
      double v = 0;
      Number(obj, key, path, v);
      out = v;
    }
  }
  void IntList(const json& obj, const char* key, const std::string& path, std::vector<int>& out) {
    if (!obj.contains(key) || !ok()) return;
    const json& v = obj.at(key);
    if (!v.is_array()) return Fail(path + key, "must be a list of integers");
    out.clear();
    for (size_t i = 0; i < v.size(); ++i) {
      const std::optional<int> item = ToInt(v[i]);
      if (!item) return Fail(path + key + "[" + std::to_string(i) + "]", kIntRange);
      out.push_back(*item);
    }
  }
  void Edges(const json& obj, const char* key, const std::string& path, std::vector<EdgeRef>& out) {
    if (!obj.contains(key) || !ok()) return;
    const json& v = obj.at(key);
    if (!v.is_array()) return Fail(path + key, "must be a list of [from, to] pairs");
    out.clear();
    for (const json& item : v) {
      if (!item.is_array() || item.size() != 2 || !ToInt(item[0]) || !ToInt(item[1]))
        return Fail(path + key, "must be a list of [from, to] pairs");
      out.push_back({*ToInt(item[0]), *ToInt(item[1])});
    }
  }
  void Fail(const std::string& key_path, const std::string& problem) {
    if (failed_) return;
    failed_ = true;
    error_ = MakeFileError(file_, 0, 0, "'" + key_path + "' " + problem);
  }
  void FailWith(const std::string& message) {
    if (failed_) return;
    failed_ = true;
    error_ = MakeFileError(file_, 0, 0, message);
  }

 private:
  std::string file_;
  bool failed_ = false;
  Error error_;
};

std::vector<std::string> KeyParts(std::string_view key) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = key.find('.', begin);
    parts.emplace_back(key.substr(begin, dot == std::string_view::npos ? dot : dot - begin));
    if (dot == std::string_view::npos) return parts;
    begin = dot + 1;
  }
}

// One table entry from its key path; absent keys keep the default, type errors name the key.
void ReadSetting(Reader& r, const json& doc, const SettingSpec& spec, PipelineSettings& out) {
  const std::vector<std::string> parts = KeyParts(spec.key);
  const json* node = &doc;
  std::string path;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    node = r.Object(*node, parts[i].c_str(), path);
    if (node == nullptr || !r.ok()) return;
    path += parts[i] + ".";
  }
  const char* key = parts.back().c_str();
  if (!node->contains(key) || !r.ok()) return;
  if (spec.optional() && node->at(key).is_null()) return spec.Set(out, std::monostate{});
  SettingValue value;
  switch (spec.type()) {
    case SettingType::kBool: {
      bool v = false;
      r.Bool(*node, key, path, v);
      value = v;
      break;
    }
    case SettingType::kInt: {
      int v = 0;
      r.Integer(*node, key, path, v);
      value = static_cast<std::int64_t>(v);
      break;
    }
    case SettingType::kUnsigned: {
      std::uint64_t v = 0;
      r.Unsigned(*node, key, path, v);
      value = v;
      break;
    }
    case SettingType::kDouble: {
      double v = 0.0;
      r.Number(*node, key, path, v);
      value = v;
      break;
    }
    case SettingType::kChoice: {
      std::string name;
      r.String(*node, key, path, name);
      if (!r.ok()) return;
      const std::optional<SettingValue> choice = ParseSettingValue(spec, name);
      // Names are exact in files (the CLI ignores case).
      if (!choice ||
          spec.choices[static_cast<size_t>(std::get<std::int64_t>(*choice))].name != name) {
        return r.Fail(path + key, CheckSettingValue(spec, std::int64_t{-1}));
      }
      value = *choice;
      break;
    }
  }
  if (r.ok()) spec.Set(out, value);
}

json SettingJson(const SettingSpec& spec, const SettingValue& value) {
  if (std::holds_alternative<std::monostate>(value)) return nullptr;
  if (spec.type() == SettingType::kChoice) return FormatSettingValue(spec, value);
  if (const bool* b = std::get_if<bool>(&value)) return *b;
  if (const auto* i = std::get_if<std::int64_t>(&value)) return *i;
  if (const auto* u = std::get_if<std::uint64_t>(&value)) return *u;
  return std::get<double>(value);
}

void WriteSetting(json& doc, const SettingSpec& spec, const PipelineSettings& settings) {
  const std::vector<std::string> parts = KeyParts(spec.key);
  json* node = &doc;
  for (size_t i = 0; i + 1 < parts.size(); ++i) node = &(*node)[parts[i]];
  (*node)[parts.back()] = SettingJson(spec, spec.Get(settings));
}

// The synthesis edits, which are not settings: graph edits and walk pins.
void ReadSynthesisEdits(Reader& r, const json& s, SynthesisSettings& out) {
  const std::string p = "synthesis.";
  if (const json* g = r.Object(s, "graph", p)) {
    const std::string gp = p + "graph.";
    r.Edges(*g, "added_edges", gp, out.edits.added_edges);
    r.Edges(*g, "removed_edges", gp, out.edits.removed_edges);
    r.IntList(*g, "excluded_patterns", gp, out.edits.excluded_patterns);
  }
  if (const json* w = r.Object(s, "walk", p)) {
    const std::string wp = p + "walk.";
    if (w->contains("pins") && r.ok()) {
      const json& pins = w->at("pins");
      if (!pins.is_array()) return r.Fail(wp + "pins", "must be a list of {position, pattern}");
      out.walk.pins.clear();
      out.walk.pins.reserve(pins.size());
      for (size_t i = 0; i < pins.size(); ++i) {
        const json& pin = pins[i];
        if (!pin.is_object() || !pin.contains("position") || !pin.contains("pattern"))
          return r.Fail(wp + "pins", "must be a list of {position, pattern}");
        const std::optional<int> position = ToInt(pin["position"]);
        const std::optional<int> pattern = ToInt(pin["pattern"]);
        const std::string where = wp + "pins[" + std::to_string(i) + "].";
        if (!position) return r.Fail(where + "position", kIntRange);
        if (!pattern) return r.Fail(where + "pattern", kIntRange);
        out.walk.pins.push_back({*position, *pattern});
      }
    }
  }
}

// "character": its path (resolved against the project folder) and its inline joint map.
void ReadCharacter(Reader& r, const json& doc, const std::string& file_name,
                   const std::string& project_dir, Project& project) {
  const json* c = r.Object(doc, "character", "");
  if (c == nullptr) return;
  ProjectCharacter character;
  r.String(*c, "path", "character.", character.path);
  if (r.ok() && character.path.empty()) return r.Fail("character.path", "must name the file");
  character.path = Resolve(character.path, project_dir);
  if (r.ok() && c->contains("joint_map")) {
    Result<JointMap> map =
        ParseJointMap(c->at("joint_map").dump(), file_name, "character.joint_map.");
    if (!map.ok()) return r.FailWith(map.error().message);
    character.joint_map = std::move(*map);
  }
  if (r.ok()) project.character = std::move(character);
}

// 1-based line and column of a byte offset.
std::pair<int, int> LineColumn(std::string_view text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// The walk's rules plus the output bound: a walk of `output_frames` frames has at most that many
// entries, so a pin at or past it can never be met (checked here, before anything is sized by a
// pin's position; SnakeWalk checks it again against the length it is given).
Status ValidateWalk(const WalkSettings& walk, int output_frames) {
  if (Status s = walk.Validate(); !s) return s;
  for (const WalkPin& pin : walk.pins) {
    if (output_frames > 0 && pin.position >= output_frames) {
      return MakeError("walk pin at position " + std::to_string(pin.position) +
                       " lies beyond the output: " + std::to_string(output_frames) +
                       " frames hold at most " + std::to_string(output_frames) + " patterns");
    }
  }
  return Status::Ok();
}

// A name stored in the project must be UTF-8 (JSON text); saving never replaces bytes of a path,
// which would make the project point at a file that does not exist.
Status CheckUtf8(const std::string& text, const std::string& what) {
  if (IsValidUtf8(text)) return Status::Ok();
  return MakeError(what + " '" + ToValidUtf8(text) +
                   "' is not valid UTF-8; a project stores names as UTF-8 (rename it)");
}

}  // namespace

Status Project::Validate() const {
  if (schema_version > kProjectSchemaVersion || schema_version < 1)
    return MakeError("unsupported project schema version " + std::to_string(schema_version));
  if (Status s = ValidateSettings(*this); !s) return s;
  for (size_t t = 0; t < takes.size(); ++t) {
    const ProjectTake& take = takes[t];
    const std::string where = "take " + std::to_string(t + 1);
    if (take.path.empty()) return MakeError(where + " has no file path");
    if (take.edits.manual_boundaries) {
      const std::vector<int>& b = *take.edits.manual_boundaries;
      if (b.size() < 2) return MakeError(where + ": manual boundaries need at least two frames");
      for (size_t i = 0; i < b.size(); ++i) {
        if (b[i] < 0 || (i > 0 && b[i] <= b[i - 1]))
          return MakeError(where + ": manual boundaries must be increasing frame numbers >= 0");
      }
    }
    for (int pin : take.edits.pinned_boundaries) {
      if (pin < 0)
        return MakeError(where + ": pinned boundary " + std::to_string(pin) + " is negative");
    }
  }
  if (character) {
    if (character->path.empty()) return MakeError("the character has no file path");
    if (character->joint_map) {
      std::vector<std::string> targets;
      for (const JointPair& pair : character->joint_map->pairs) targets.push_back(pair.target);
      std::sort(targets.begin(), targets.end());
      const auto twice = std::adjacent_find(targets.begin(), targets.end());
      if (twice != targets.end()) {
        return MakeError("the character's joint map maps target joint '" + *twice + "' twice");
      }
    }
  }
  if (synthesis.output_frames < 0) return MakeError("output length must not be negative");
  if (Status s = CheckClipSize(synthesis.output_frames, 1, "the dance"); !s) {
    return MakeError("output length: " + s.error().message);
  }
  if (Status s = ValidateWalk(synthesis.walk, synthesis.output_frames); !s) return s;
  return Status::Ok();
}

std::string SerializeProject(const Project& project, const std::string& project_dir) {
  json doc;
  doc["format"] = "choros-project";
  doc["schema_version"] = kProjectSchemaVersion;
  json takes = json::array();
  for (const ProjectTake& take : project.takes) {
    json t;
    t["path"] = RelativeTo(take.path, project_dir);
    if (!take.animation.empty()) t["animation"] = take.animation;
    t["pinned_boundaries"] = take.edits.pinned_boundaries;
    if (take.edits.manual_boundaries) t["manual_boundaries"] = *take.edits.manual_boundaries;
    takes.push_back(t);
  }
  doc["takes"] = takes;

  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (!spec.access.music || project.music) WriteSetting(doc, spec, project);
  }
  const SynthesisSettings& syn = project.synthesis;
  json& graph = doc["synthesis"]["graph"];
  graph["added_edges"] = EdgesToJson(syn.edits.added_edges);
  graph["removed_edges"] = EdgesToJson(syn.edits.removed_edges);
  graph["excluded_patterns"] = syn.edits.excluded_patterns;
  json pins = json::array();
  for (const WalkPin& pin : syn.walk.pins)
    pins.push_back({{"position", pin.position}, {"pattern", pin.pattern}});
  doc["synthesis"]["walk"]["pins"] = pins;
  if (project.music) doc["music"]["path"] = RelativeTo(project.music->path, project_dir);
  if (project.character) {
    json& character = doc["character"];
    character["path"] = RelativeTo(project.character->path, project_dir);
    if (project.character->joint_map) {
      JointMap pairs_only = *project.character->joint_map;
      pairs_only.unmapped_targets.clear();
      json map = json::parse(JointMapJson(pairs_only), nullptr, false);
      map.erase("unmapped_targets");
      character["joint_map"] = std::move(map);
    }
  }
  // Invalid UTF-8 cannot be written as JSON; SaveProject refuses it first, other callers (the
  // editor's snapshots) get U+FFFD instead of an exception.
  return doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

Result<Project> ParseProject(std::string_view text, const std::string& file_name,
                             const std::string& project_dir) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // nlohmann reports the byte after the offending character; point at the character itself.
    const std::size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    const auto [line, column] = LineColumn(text, byte);
    std::string what = e.what();
    const std::size_t colon = what.rfind(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    return MakeFileError(file_name, line, column, "not a valid project file: " + what);
  } catch (const json::exception&) {
    // A number beyond double's range (out_of_range.406), which nlohmann reports without a place.
    KeyPathLocator locator;
    json::sax_parse(text.begin(), text.end(), &locator);
    const auto [line, column] = LineColumn(text, locator.token_offset());
    const std::string key = locator.path();
    return MakeFileError(file_name, line, column,
                         (key.empty() ? std::string("a number") : "'" + key + "'") +
                             " is out of range: " + locator.token() +
                             " (numbers must lie within +-1.8e308)");
  }
  const auto is_project = [&] {
    if (!doc.is_object() || !doc.contains("format")) return false;
    const json& format = doc["format"];
    return format.is_string() && format.get<std::string>() == "choros-project";
  };
  if (!is_project())
    return MakeFileError(file_name, 0, 0,
                         "not a Choros project file (missing \"format\": \"choros-project\")");
  const json* version = doc.contains("schema_version") ? &doc["schema_version"] : nullptr;
  if (version == nullptr || !version->is_number_integer())
    return MakeFileError(file_name, 0, 0, "'schema_version' must be an integer");
  if (version->is_number_unsigned() &&
      version->get<std::uint64_t>() > static_cast<std::uint64_t>(kProjectSchemaVersion)) {
    return MakeFileError(file_name, 0, 0,
                         "was written by a newer Choros (project schema " +
                             std::to_string(version->get<std::uint64_t>()) +
                             "; this version reads up to " + std::to_string(kProjectSchemaVersion) +
                             ")");
  }
  if (!version->is_number_unsigned() || version->get<std::uint64_t>() < 1)
    return MakeFileError(file_name, 0, 0, "'schema_version' must be at least 1");
  Project project;
  project.schema_version = static_cast<int>(version->get<std::uint64_t>());

  Reader r(file_name);
  if (doc.contains("takes")) {
    const json& takes = doc["takes"];
    if (!takes.is_array()) return MakeFileError(file_name, 0, 0, "'takes' must be a list");
    for (size_t i = 0; i < takes.size() && r.ok(); ++i) {
      const std::string p = "takes[" + std::to_string(i) + "].";
      const json& t = takes[i];
      if (!t.is_object()) {
        r.Fail("takes[" + std::to_string(i) + "]", "must be an object");
        break;
      }
      ProjectTake take;
      r.String(t, "path", p, take.path);
      r.String(t, "animation", p, take.animation);
      r.IntList(t, "pinned_boundaries", p, take.edits.pinned_boundaries);
      if (t.contains("manual_boundaries")) {
        std::vector<int> manual;
        r.IntList(t, "manual_boundaries", p, manual);
        take.edits.manual_boundaries = manual;
      }
      if (r.ok() && take.path.empty()) r.Fail(p + "path", "must name the take's file");
      take.path = Resolve(take.path, project_dir);
      project.takes.push_back(std::move(take));
    }
  }
  if (r.ok() && doc.contains("music")) {
    if (const json* m = r.Object(doc, "music", "")) {
      project.music.emplace();
      r.String(*m, "path", "music.", project.music->path);
      project.music->path = Resolve(project.music->path, project_dir);
    }
  }
  if (r.ok() && doc.contains("character")) ReadCharacter(r, doc, file_name, project_dir, project);
  for (const SettingSpec& spec : PipelineSettingTable()) {
    if (!spec.access.music || project.music) ReadSetting(r, doc, spec, project);
  }
  if (const json* y = r.Object(doc, "synthesis", "")) ReadSynthesisEdits(r, *y, project.synthesis);
  if (!r.ok()) return r.error();
  if (Status s = project.Validate(); !s) return MakeFileError(file_name, 0, 0, s.error().message);
  return project;
}

Result<Project> LoadProject(const std::string& path) {
  Result<std::string> bytes = ReadFileBytes(path, 64ull << 20);
  if (!bytes) return bytes.error();
  const std::string dir = fs::absolute(fs::path(path)).parent_path().string();
  return ParseProject(*bytes, path, dir);
}

Status SaveProject(const std::string& path, const Project& project) {
  if (Status s = project.Validate(); !s) return MakeFileError(path, 0, 0, s.error().message);
  for (size_t t = 0; t < project.takes.size(); ++t) {
    const std::string take = "take " + std::to_string(t + 1);
    Status s = CheckUtf8(project.takes[t].path, take + ": the file name");
    if (s) s = CheckUtf8(project.takes[t].animation, take + ": the animation name");
    if (!s) return MakeFileError(path, 0, 0, s.error().message);
  }
  if (project.music) {
    if (Status s = CheckUtf8(project.music->path, "the music file name"); !s)
      return MakeFileError(path, 0, 0, s.error().message);
  }
  if (project.character) {
    Status s = CheckUtf8(project.character->path, "the character file name");
    if (s && project.character->joint_map) {
      for (const JointPair& pair : project.character->joint_map->pairs) {
        if (s) s = CheckUtf8(pair.source, "the joint map's source joint");
        if (s) s = CheckUtf8(pair.target, "the joint map's target joint");
      }
    }
    if (!s) return MakeFileError(path, 0, 0, s.error().message);
  }
  const std::string dir = fs::absolute(fs::path(path)).parent_path().string();
  return WriteFileAtomically(path, SerializeProject(project, dir));
}

std::string AutosavePath(const std::string& project_path, const std::string& recovery_dir) {
  if (project_path.empty()) return (fs::path(recovery_dir) / "untitled.choros.autosave").string();
  const fs::path p(project_path);
  return (p.parent_path() / ("." + p.filename().string() + ".autosave")).string();
}

std::vector<int> MissingTakes(const Project& project) {
  std::vector<int> missing;
  for (size_t i = 0; i < project.takes.size(); ++i) {
    std::error_code ec;
    if (!fs::is_regular_file(project.takes[i].path, ec)) missing.push_back(static_cast<int>(i));
  }
  return missing;
}

bool MissingCharacter(const Project& project) {
  if (!project.character) return false;
  std::error_code ec;
  return !fs::is_regular_file(project.character->path, ec);
}

std::string MissingCharacterMessage(const std::string& project_file, const Project& project) {
  const std::string file = project.character ? project.character->path : std::string();
  return project_file + ": the character '" + file +
         "' was not found; the project opens without it";
}

std::vector<std::string> ProjectInputFiles(const Project& project) {
  std::vector<std::string> files;
  for (const ProjectTake& take : project.takes) {
    for (std::string& file : LoadedFiles(take.path)) files.push_back(std::move(file));
  }
  if (project.music && !project.music->path.empty()) files.push_back(project.music->path);
  if (project.character) files.push_back(project.character->path);
  return files;
}

bool IsProjectPath(const std::string& path) { return FileExtension(path) == "choros"; }

}  // namespace choros
