#include "core/project/project.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/base/file_util.h"
#include "core/base/limits.h"
#include "core/base/utf8.h"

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
    if (!v.is_number() || !std::isfinite(v.get<double>())) return Fail(path + key, "must be a finite number");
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
  void OptionalNumber(const json& obj, const char* key, const std::string& path, std::optional<T>& out) {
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

void ReadSegmentation(Reader& r, const json& s, SegmentationSettings& out) {
  const std::string p = "segmentation.";
  r.OptionalNumber(s, "periods", p, out.periods);
  r.OptionalNumber(s, "period_s", p, out.period_s);
  r.Number(s, "tolerance", p, out.tolerance);
  std::string distance = out.distance == SegmentDistance::kLag ? "lag" : "resample";
  r.String(s, "distance", p, distance);
  if (distance == "lag") {
    out.distance = SegmentDistance::kLag;
  } else if (distance == "resample") {
    out.distance = SegmentDistance::kResample;
  } else {
    r.Fail(p + "distance", "must be \"resample\" or \"lag\"");
  }
  r.Bool(s, "free_start", p, out.free_start);
  r.Number(s, "lead_in_speed", p, out.lead_in_speed);
  r.Number(s, "q_rule_tolerance", p, out.q_rule_tolerance);
  r.Number(s, "step_weight", p, out.step_weight);
  r.Number(s, "min_period_s", p, out.period.min_period_s);
  r.Number(s, "max_period_s", p, out.period.max_period_s);
  r.Bool(s, "detrend_root_orientation", p, out.signal.detrend_root_orientation);
}

void ReadSynthesis(Reader& r, const json& s, SynthesisSettings& out) {
  const std::string p = "synthesis.";
  r.Integer(s, "output_frames", p, out.output_frames);
  if (const json* g = r.Object(s, "graph", p)) {
    const std::string gp = p + "graph.";
    r.Integer(*g, "max_degree", gp, out.graph.max_degree);
    r.Integer(*g, "min_out_degree", gp, out.graph.min_out_degree);
    r.Bool(*g, "heading_invariant", gp, out.graph.heading_invariant);
    r.Integer(*g, "up_axis", gp, out.graph.up_axis);
    r.Edges(*g, "added_edges", gp, out.edits.added_edges);
    r.Edges(*g, "removed_edges", gp, out.edits.removed_edges);
    r.IntList(*g, "excluded_patterns", gp, out.edits.excluded_patterns);
  }
  if (const json* w = r.Object(s, "walk", p)) {
    const std::string wp = p + "walk.";
    r.OptionalNumber(*w, "start_pattern", wp, out.walk.start_pattern);
    r.OptionalNumber(*w, "end_pattern", wp, out.walk.end_pattern);
    r.Unsigned(*w, "seed", wp, out.walk.seed);
    std::string tie = out.walk.tie_break == TieBreak::kSeededRandom ? "seeded_random" : "cheapest";
    r.String(*w, "tie_break", wp, tie);
    if (tie == "cheapest") {
      out.walk.tie_break = TieBreak::kCheapest;
    } else if (tie == "seeded_random") {
      out.walk.tie_break = TieBreak::kSeededRandom;
    } else {
      r.Fail(wp + "tie_break", "must be \"cheapest\" or \"seeded_random\"");
    }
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
  if (const json* a = r.Object(s, "assembly", p)) r.Bool(*a, "in_place", p + "assembly.", out.assembly.in_place);
  if (const json* st = r.Object(s, "stitching", p)) {
    const std::string sp = p + "stitching.";
    r.Number(*st, "root_orientation_cutoff_hz", sp, out.stitch.root_orientation_cutoff_hz);
    r.Number(*st, "root_translation_cutoff_hz", sp, out.stitch.root_translation_cutoff_hz);
    r.Number(*st, "joint_cutoff_hz", sp, out.stitch.joint_cutoff_hz);
    // Before seam transitions, "enabled" switched the low-pass that was the stitch; old files open
    // with today's transitions and no denoising (README, "Projects").
    if (st->contains("transition")) {
      std::string name;
      r.String(*st, "transition", sp, name);
      const std::optional<SeamTransition> transition = ParseSeamTransition(name);
      if (!transition) {
        r.Fail(sp + "transition", "must be \"inertialize\", \"raised-cosine\" or \"euler-lowpass\"");
      } else {
        out.stitch.transition = *transition;
      }
    }
    r.Number(*st, "transition_s", sp, out.stitch.transition_s);
    r.Bool(*st, "denoise", sp, out.stitch.denoise);
    r.Bool(*st, "foot_lock", sp, out.stitch.foot_lock);
  }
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

Status MusicSettings::Validate() const {
  if (path.empty() && !bpm) return MakeError("music: give an audio file or a tempo (BPM)");
  if (bpm && (!std::isfinite(*bpm) || *bpm < 20.0 || *bpm > 400.0))
    return MakeError("music: tempo must be between 20 and 400 BPM");
  if (tempo_factor != 0.5 && tempo_factor != 1.0 && tempo_factor != 2.0)
    return MakeError("music: tempo factor must be 0.5, 1 or 2");
  if (beats_per_pattern && (*beats_per_pattern < 1 || *beats_per_pattern > 64))
    return MakeError("music: beats per pattern must be between 1 and 64");
  if (!std::isfinite(downbeat_s) || downbeat_s < 0.0) return MakeError("music: downbeat must be >= 0 s");
  return Status::Ok();
}

Status Project::Validate() const {
  if (schema_version > kProjectSchemaVersion || schema_version < 1)
    return MakeError("unsupported project schema version " + std::to_string(schema_version));
  if (Status s = segmentation.Validate(); !s) return s;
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
      if (pin < 0) return MakeError(where + ": pinned boundary " + std::to_string(pin) + " is negative");
    }
  }
  if (synthesis.output_frames < 0) return MakeError("output length must not be negative");
  if (Status s = CheckClipSize(synthesis.output_frames, 1, "the dance"); !s) {
    return MakeError("output length: " + s.error().message);
  }
  if (Status s = synthesis.graph.Validate(); !s) return s;
  if (Status s = ValidateWalk(synthesis.walk, synthesis.output_frames); !s) return s;
  if (Status s = synthesis.stitch.Validate(); !s) return s;
  if (music) {
    if (Status s = music->Validate(); !s) return s;
  }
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

  const SegmentationSettings& seg = project.segmentation;
  json s;
  s["periods"] = seg.periods ? json(*seg.periods) : json(nullptr);
  s["period_s"] = seg.period_s ? json(*seg.period_s) : json(nullptr);
  s["tolerance"] = seg.tolerance;
  s["distance"] = seg.distance == SegmentDistance::kLag ? "lag" : "resample";
  s["free_start"] = seg.free_start;
  s["lead_in_speed"] = seg.lead_in_speed;
  s["q_rule_tolerance"] = seg.q_rule_tolerance;
  s["step_weight"] = seg.step_weight;
  s["min_period_s"] = seg.period.min_period_s;
  s["max_period_s"] = seg.period.max_period_s;
  s["detrend_root_orientation"] = seg.signal.detrend_root_orientation;
  doc["segmentation"] = s;

  const SynthesisSettings& syn = project.synthesis;
  json y;
  y["output_frames"] = syn.output_frames;
  y["graph"] = {{"max_degree", syn.graph.max_degree},
                {"min_out_degree", syn.graph.min_out_degree},
                {"heading_invariant", syn.graph.heading_invariant},
                {"up_axis", syn.graph.up_axis},
                {"added_edges", EdgesToJson(syn.edits.added_edges)},
                {"removed_edges", EdgesToJson(syn.edits.removed_edges)},
                {"excluded_patterns", syn.edits.excluded_patterns}};
  json pins = json::array();
  for (const WalkPin& pin : syn.walk.pins) pins.push_back({{"position", pin.position}, {"pattern", pin.pattern}});
  y["walk"] = {{"start_pattern", syn.walk.start_pattern ? json(*syn.walk.start_pattern) : json(nullptr)},
               {"end_pattern", syn.walk.end_pattern ? json(*syn.walk.end_pattern) : json(nullptr)},
               {"seed", syn.walk.seed},
               {"tie_break", syn.walk.tie_break == TieBreak::kSeededRandom ? "seeded_random" : "cheapest"},
               {"pins", pins}};
  y["assembly"] = {{"in_place", syn.assembly.in_place}};
  y["stitching"] = {{"root_orientation_cutoff_hz", syn.stitch.root_orientation_cutoff_hz},
                    {"root_translation_cutoff_hz", syn.stitch.root_translation_cutoff_hz},
                    {"joint_cutoff_hz", syn.stitch.joint_cutoff_hz},
                    {"transition", SeamTransitionName(syn.stitch.transition)},
                    {"transition_s", syn.stitch.transition_s},
                    {"denoise", syn.stitch.denoise},
                    {"foot_lock", syn.stitch.foot_lock}};
  doc["synthesis"] = y;

  if (project.music) {
    const MusicSettings& m = *project.music;
    doc["music"] = {{"path", RelativeTo(m.path, project_dir)},
                    {"bpm", m.bpm ? json(*m.bpm) : json(nullptr)},
                    {"tempo_factor", m.tempo_factor},
                    {"beats_per_pattern", m.beats_per_pattern ? json(*m.beats_per_pattern) : json(nullptr)},
                    {"beat_locked", m.beat_locked},
                    {"downbeat_s", m.downbeat_s},
                    {"beat_sync", m.beat_sync}};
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
    return MakeFileError(file_name, 0, 0, "not a Choros project file (missing \"format\": \"choros-project\")");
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
  if (const json* s = r.Object(doc, "segmentation", "")) ReadSegmentation(r, *s, project.segmentation);
  if (const json* y = r.Object(doc, "synthesis", "")) ReadSynthesis(r, *y, project.synthesis);
  if (const json* m = r.Object(doc, "music", "")) {
    MusicSettings music;
    r.String(*m, "path", "music.", music.path);
    r.OptionalNumber(*m, "bpm", "music.", music.bpm);
    r.Number(*m, "tempo_factor", "music.", music.tempo_factor);
    r.OptionalNumber(*m, "beats_per_pattern", "music.", music.beats_per_pattern);
    r.Bool(*m, "beat_locked", "music.", music.beat_locked);
    r.Number(*m, "downbeat_s", "music.", music.downbeat_s);
    r.Bool(*m, "beat_sync", "music.", music.beat_sync);
    music.path = Resolve(music.path, project_dir);
    project.music = music;
  }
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

bool IsProjectPath(const std::string& path) { return FileExtension(path) == "choros"; }

}  // namespace choros
