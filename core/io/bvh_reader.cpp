#include "core/io/bvh_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>

#include "core/base/file_util.h"
#include "core/base/limits.h"

namespace choros {
namespace {

constexpr int kMaxChannelsPerJoint = 9;
constexpr int kRowsPerProgressReport = 4096;

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
bool IsNewline(char c) { return c == '\n' || c == '\r'; }
bool IsSpace(char c) { return IsBlank(c) || IsNewline(c); }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// Asks for transparent huge pages on [data, data + bytes) before it is first touched. Page faults
// dominate reading and filling tens of megabytes (especially under virtualisation); this is a hint
// only and harmless where unsupported.
void AdviseHugePages(void* data, size_t bytes) {
  constexpr uintptr_t kHuge = uintptr_t{2} << 20;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

char Lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool EqualsIgnoreCase(std::string_view a, std::string_view lower_b) {
  if (a.size() != lower_b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (Lower(a[i]) != lower_b[i]) return false;
  }
  return true;
}

// A token as shown in a message: control bytes replaced, long tokens shortened.
std::string Display(std::string_view token) {
  constexpr size_t kMaxShown = 32;
  std::string out;
  for (size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const auto u = static_cast<unsigned char>(token[i]);
    out += (u < 0x20 || u >= 0x7f) ? '?' : token[i];
  }
  if (token.size() > kMaxShown) out += "...";
  return "'" + out + "'";
}

enum class NumberParse { kOk, kNoDigits, kInvalid, kOutOfRange, kNotFinite };

// Parses one whole number token [begin, end). A leading '+' is accepted; NaN and Inf are not.
NumberParse ParseNumber(const char* begin, const char* end, double* out) {
  const char* first = begin;
  if (end - first >= 2 && *first == '+' && first[1] != '-' && first[1] != '+') ++first;
  const std::from_chars_result r = std::from_chars(first, end, *out, std::chars_format::general);
  if (r.ec == std::errc() && r.ptr == end) {
    return std::isfinite(*out) ? NumberParse::kOk : NumberParse::kNotFinite;
  }
  if (r.ec == std::errc::result_out_of_range && r.ptr == end) return NumberParse::kOutOfRange;
  bool has_digit = false;
  for (const char* q = begin; q < end; ++q) has_digit = has_digit || IsDigit(*q);
  return has_digit ? NumberParse::kInvalid : NumberParse::kNoDigits;
}

std::string NumberMessage(NumberParse status, std::string_view token, std::string_view what) {
  switch (status) {
    case NumberParse::kNoDigits:
      return "expected " + std::string(what) + ", found " + Display(token);
    case NumberParse::kInvalid:
      return "invalid number " + Display(token);
    case NumberParse::kOutOfRange:
      return "number " + Display(token) + " is out of range";
    case NumberParse::kNotFinite:
      return "number " + Display(token) + " is not finite";
    case NumberParse::kOk:
      break;
  }
  return {};
}

struct Token {
  std::string_view text;  // empty at the end of the file
  int line = 1;
  int column = 1;
  [[nodiscard]] bool eof() const { return text.empty(); }
  [[nodiscard]] bool Is(std::string_view lower) const { return EqualsIgnoreCase(text, lower); }
};

class BvhParser {
 public:
  BvhParser(std::string_view bytes, const std::string& file_name, const TaskContext& task)
      : begin_(bytes.data()),
        p_(bytes.data()),
        end_(bytes.data() + bytes.size()),
        line_start_(bytes.data()),
        file_(file_name),
        task_(task) {}

  Result<BvhReadResult> Parse();

 private:
  // --- positions and errors ---
  [[nodiscard]] int Column(const char* at) const { return static_cast<int>(at - line_start_) + 1; }
  Error ErrorAt(const Token& t, std::string message) const {
    return MakeFileError(file_, t.line, t.column, std::move(message));
  }
  Error ErrorHere(std::string message) const {
    return MakeFileError(file_, line_, Column(p_), std::move(message));
  }

  // Consumes one line end (\n, \r or \r\n) at p_.
  void ConsumeNewline() {
    if (*p_ == '\r' && p_ + 1 < end_ && p_[1] == '\n') ++p_;
    ++p_;
    ++line_;
    line_start_ = p_;
  }
  void SkipSpace() {
    while (p_ < end_ && IsSpace(*p_)) {
      if (IsNewline(*p_)) {
        ConsumeNewline();
      } else {
        ++p_;
      }
    }
  }
  void SkipBlanks() {
    while (p_ < end_ && IsBlank(*p_)) ++p_;
  }

  // Next whitespace-separated token; '{' and '}' are always tokens of their own.
  Token Next() {
    SkipSpace();
    Token t{{}, line_, Column(p_)};
    if (p_ >= end_) return t;
    const char* start = p_;
    if (*p_ == '{' || *p_ == '}') {
      ++p_;
    } else {
      while (p_ < end_ && !IsSpace(*p_) && *p_ != '{' && *p_ != '}') ++p_;
    }
    t.text = std::string_view(start, static_cast<size_t>(p_ - start));
    return t;
  }

  // The rest of the current line up to a '{' (not consumed), trimmed: a joint name.
  Token RestOfLineName() {
    SkipBlanks();
    Token t{{}, line_, Column(p_)};
    const char* start = p_;
    while (p_ < end_ && !IsNewline(*p_) && *p_ != '{') ++p_;
    const char* stop = p_;
    while (stop > start && IsBlank(stop[-1])) --stop;
    t.text = std::string_view(start, static_cast<size_t>(stop - start));
    return t;
  }

  Result<double> ReadNumber(std::string_view what) {
    const Token t = Next();
    if (t.eof()) return ErrorAt(t, "unexpected end of file: expected " + std::string(what));
    double value = 0.0;
    const NumberParse status = ParseNumber(t.text.data(), t.text.data() + t.text.size(), &value);
    if (status != NumberParse::kOk) return ErrorAt(t, NumberMessage(status, t.text, what));
    return value;
  }

  Status ExpectOpenBrace(const std::string& what) {
    const Token t = Next();
    if (t.text == "{") return Status::Ok();
    if (t.eof()) return ErrorAt(t, "unexpected end of file: expected '{' after " + what);
    return ErrorAt(t, "expected '{' after " + what + ", found " + Display(t.text));
  }

  Status ParseHierarchy();
  Status ParseJointBody(int joint, int depth);
  Status ParseChannels(int joint);
  Status ParseEndSite(int parent, const Token& keyword);
  Status ParseMotionHeader();
  Status ParseRows();

  const char* begin_;
  const char* p_;
  const char* end_;
  const char* line_start_;
  int line_ = 1;
  const std::string& file_;
  const TaskContext& task_;

  Skeleton skeleton_;
  int channel_count_ = 0;
  Token frames_token_;
  long long declared_frames_ = 0;
  double frame_time_s_ = 0.0;
  Eigen::MatrixXd values_;
  std::vector<Error> warnings_;
};

Status BvhParser::ParseHierarchy() {
  if (begin_ == end_) return MakeFileError(file_, 1, 1, "file is empty (expected HIERARCHY)");
  if (end_ - p_ >= 3 && static_cast<unsigned char>(p_[0]) == 0xEF &&
      static_cast<unsigned char>(p_[1]) == 0xBB && static_cast<unsigned char>(p_[2]) == 0xBF) {
    p_ += 3;  // UTF-8 byte order mark
    line_start_ = p_;
  }
  const Token first = Next();
  if (first.eof()) return ErrorAt(first, "unexpected end of file: expected HIERARCHY");
  if (!first.Is("hierarchy")) {
    return ErrorAt(first,
                   "expected HIERARCHY at the start of a BVH file, found " + Display(first.text));
  }
  const Token root = Next();
  if (root.eof()) return ErrorAt(root, "unexpected end of file: expected ROOT");
  if (!root.Is("root")) return ErrorAt(root, "expected ROOT, found " + Display(root.text));
  const Token name = RestOfLineName();
  if (name.text.empty()) return ErrorAt(root, "ROOT needs a name");
  Joint joint;
  joint.name = std::string(name.text);
  skeleton_.joints.push_back(std::move(joint));
  if (Status s = ExpectOpenBrace("ROOT '" + skeleton_.joints[0].name + "'"); !s) return s;
  if (Status s = ParseJointBody(0, 1); !s) return s;

  const Token after = Next();
  if (after.Is("motion")) return Status::Ok();
  if (after.eof())
    return ErrorAt(after, "unexpected end of file: expected MOTION after the hierarchy");
  if (after.Is("root")) {
    return ErrorAt(after, "a second ROOT is not supported: Choros reads one skeleton per file");
  }
  if (after.text == "}") return ErrorAt(after, "unexpected '}' after the ROOT joint was closed");
  return ErrorAt(after, "expected MOTION after the hierarchy, found " + Display(after.text));
}

// Parses a joint's body after its '{' up to and including its '}'. Recursion depth is bounded by
// kMaxBvhDepth, checked before every descent.
Status BvhParser::ParseJointBody(int joint, int depth) {
  bool has_offset = false;
  bool has_channels = false;
  bool has_children = false;
  const auto name = [&] { return "'" + skeleton_.joints[static_cast<size_t>(joint)].name + "'"; };
  for (;;) {
    const Token t = Next();
    if (t.eof()) {
      return ErrorAt(t, "unexpected end of file: joint " + name() + " is not closed (missing '}')");
    }
    if (t.text == "}") {
      if (!has_offset) return ErrorAt(t, "joint " + name() + " has no OFFSET");
      return Status::Ok();
    }
    if (t.Is("offset")) {
      if (has_offset) return ErrorAt(t, "joint " + name() + " has a second OFFSET");
      has_offset = true;
      for (int axis = 0; axis < 3; ++axis) {
        Result<double> v = ReadNumber("an OFFSET coordinate");
        if (!v.ok()) return v.error();
        skeleton_.joints[static_cast<size_t>(joint)].offset[axis] = *v;
      }
    } else if (t.Is("channels")) {
      if (has_channels) return ErrorAt(t, "joint " + name() + " has a second CHANNELS line");
      if (has_children) {
        return ErrorAt(t, "CHANNELS of joint " + name() + " must come before its child joints");
      }
      has_channels = true;
      if (Status s = ParseChannels(joint); !s) return s;
    } else if (t.Is("joint")) {
      if (depth >= kMaxBvhDepth) {
        return ErrorAt(
            t, "joints are nested more than " + std::to_string(kMaxBvhDepth) + " levels deep");
      }
      has_children = true;
      const Token child_name = RestOfLineName();
      if (child_name.text.empty()) return ErrorAt(t, "JOINT needs a name");
      Joint child;
      child.name = std::string(child_name.text);
      child.parent = joint;
      child.first_channel = channel_count_;
      skeleton_.joints.push_back(std::move(child));
      const int index = skeleton_.joint_count() - 1;
      if (Status s = ExpectOpenBrace("JOINT '" + skeleton_.joints.back().name + "'"); !s) return s;
      if (Status s = ParseJointBody(index, depth + 1); !s) return s;
    } else if (t.Is("end") || t.Is("endsite")) {
      has_children = true;
      if (Status s = ParseEndSite(joint, t); !s) return s;
    } else if (t.Is("motion")) {
      return ErrorAt(t, "expected '}' to close joint " + name() + " before MOTION");
    } else if (t.Is("root")) {
      return ErrorAt(t, "unexpected ROOT inside joint " + name());
    } else if (ParseChannel(t.text)) {
      return ErrorAt(t, "CHANNELS of joint " + name() + " lists more channels than it declares (" +
                            Display(t.text) + ")");
    } else {
      return ErrorAt(t, "unexpected " + Display(t.text) + " in joint " + name() +
                            " (expected OFFSET, CHANNELS, JOINT, End Site or '}')");
    }
  }
}

Status BvhParser::ParseChannels(int joint) {
  const Token count_token = Next();
  if (count_token.eof())
    return ErrorAt(count_token, "unexpected end of file: expected a channel count");
  int count = -1;
  const char* b = count_token.text.data();
  const char* e = b + count_token.text.size();
  const std::from_chars_result r = std::from_chars(b, e, count);
  if (r.ec != std::errc() || r.ptr != e || count < 0 || count > kMaxChannelsPerJoint) {
    return ErrorAt(count_token, "CHANNELS count must be a whole number from 0 to 9, found " +
                                    Display(count_token.text));
  }
  Joint& j = skeleton_.joints[static_cast<size_t>(joint)];
  j.first_channel = channel_count_;
  for (int i = 0; i < count; ++i) {
    const Token t = Next();
    const std::optional<Channel> channel = t.eof() ? std::nullopt : ParseChannel(t.text);
    if (!channel) {
      const bool structural = t.eof() || t.text == "{" || t.text == "}" || t.Is("joint") ||
                              t.Is("end") || t.Is("offset") || t.Is("channels") || t.Is("motion");
      if (structural) {
        return ErrorAt(t, "CHANNELS declares " + std::to_string(count) + " channels but lists " +
                              std::to_string(i));
      }
      return ErrorAt(t, "unknown channel " + Display(t.text) +
                            " (expected Xposition, Yposition, Zposition, Xrotation, Yrotation, "
                            "Zrotation, Xscale, Yscale or Zscale)");
    }
    for (Channel existing : j.channels) {
      if (existing == *channel) {
        return ErrorAt(t, "channel " + std::string(ChannelName(*channel)) +
                              " appears twice in joint '" + j.name + "'");
      }
    }
    j.channels.push_back(*channel);
  }
  channel_count_ += count;
  return Status::Ok();
}

Status BvhParser::ParseEndSite(int parent, const Token& keyword) {
  if (keyword.Is("end")) {
    const Token site = Next();
    if (!site.Is("site")) {
      return ErrorAt(site, site.eof() ? "unexpected end of file: expected 'Site' after 'End'"
                                      : "expected 'Site' after 'End', found " + Display(site.text));
    }
  }
  Joint end_site;
  end_site.name = skeleton_.joints[static_cast<size_t>(parent)].name + "_end";
  end_site.parent = parent;
  end_site.end_site = true;
  end_site.first_channel = channel_count_;
  const std::string what =
      "End Site of joint '" + skeleton_.joints[static_cast<size_t>(parent)].name + "'";
  if (Status s = ExpectOpenBrace(what); !s) return s;
  const Token offset = Next();
  if (!offset.Is("offset")) {
    return ErrorAt(offset, offset.eof()
                               ? "unexpected end of file: expected OFFSET in " + what
                               : "expected OFFSET in " + what + ", found " + Display(offset.text));
  }
  for (int axis = 0; axis < 3; ++axis) {
    Result<double> v = ReadNumber("an OFFSET coordinate");
    if (!v.ok()) return v.error();
    end_site.offset[axis] = *v;
  }
  const Token close = Next();
  if (close.text != "}") {
    return ErrorAt(close, close.eof()
                              ? "unexpected end of file: " + what + " is not closed (missing '}')"
                              : "expected '}' to close " + what + ", found " + Display(close.text));
  }
  skeleton_.joints.push_back(std::move(end_site));
  return Status::Ok();
}

Status BvhParser::ParseMotionHeader() {
  // "Frames:" or "Frames :".
  Token t = Next();
  if (t.Is("frames")) {
    const Token colon = Next();
    if (colon.text != ":") return ErrorAt(colon, "expected ':' after 'Frames'");
  } else if (!t.Is("frames:")) {
    return ErrorAt(t, t.eof() ? "unexpected end of file: expected 'Frames:' after MOTION"
                              : "expected 'Frames:' after MOTION, found " + Display(t.text));
  }
  frames_token_ = Next();
  if (frames_token_.eof())
    return ErrorAt(frames_token_, "unexpected end of file: expected the number of frames");
  {
    const char* b = frames_token_.text.data();
    const char* e = b + frames_token_.text.size();
    const std::from_chars_result r = std::from_chars(b, e, declared_frames_);
    if (r.ec == std::errc::result_out_of_range && r.ptr == e) {
      return ErrorAt(frames_token_,
                     "Frames: count " + Display(frames_token_.text) + " is out of range");
    }
    if (r.ec != std::errc() || r.ptr != e || declared_frames_ < 0) {
      return ErrorAt(frames_token_, "Frames: must be a whole number of frames, found " +
                                        Display(frames_token_.text));
    }
    if (declared_frames_ == 0)
      return ErrorAt(frames_token_, "Frames: is 0; a clip needs at least one frame");
  }
  // "Frame Time:", "Frame Time :", "FrameTime:".
  t = Next();
  bool ok = false;
  if (t.Is("frame")) {
    const Token time = Next();
    if (time.Is("time:")) {
      ok = true;
    } else if (time.Is("time")) {
      ok = Next().text == ":";
    }
  } else {
    ok = t.Is("frametime:");
  }
  if (!ok)
    return ErrorAt(t, "missing 'Frame Time:' after 'Frames:' (the frame rate is never guessed)");
  const Token dt = Next();
  if (dt.eof()) return ErrorAt(dt, "unexpected end of file: expected the Frame Time in seconds");
  const NumberParse status =
      ParseNumber(dt.text.data(), dt.text.data() + dt.text.size(), &frame_time_s_);
  if (status != NumberParse::kOk)
    return ErrorAt(dt, NumberMessage(status, dt.text, "the Frame Time in seconds"));
  if (frame_time_s_ <= 0.0) {
    return ErrorAt(dt,
                   "Frame Time must be a positive number of seconds, found " + Display(dt.text));
  }
  SkipBlanks();
  if (p_ < end_ && !IsNewline(*p_)) {
    const Token extra = Next();
    return ErrorAt(extra, "unexpected " + Display(extra.text) + " after the Frame Time");
  }
  if (channel_count_ == 0)
    return ErrorAt(dt, "the hierarchy declares no channels, so there is no motion");
  // Every value needs at least one digit and one separator: refuse counts the bytes cannot hold
  // before allocating anything.
  const long long remaining = static_cast<long long>(end_ - p_);
  const long long max_rows = (remaining + 1) / (2LL * channel_count_);
  if (declared_frames_ > max_rows) {
    return ErrorAt(frames_token_, "Frames: " + std::to_string(declared_frames_) +
                                      " cannot fit in the remaining " + std::to_string(remaining) +
                                      " bytes (at most " + std::to_string(max_rows) + " rows of " +
                                      std::to_string(channel_count_) +
                                      " values); the file is truncated or the count is wrong");
  }
  if (Status s = CheckClipSize(static_cast<double>(declared_frames_), channel_count_, "the take");
      !s) {
    return ErrorAt(frames_token_, s.error().message);
  }
  return Status::Ok();
}

Status BvhParser::ParseRows() {
  const Eigen::Index rows = static_cast<Eigen::Index>(declared_frames_);
  const int channels = channel_count_;
  values_.resize(rows, channels);
  AdviseHugePages(values_.data(), static_cast<size_t>(values_.size()) * sizeof(double));
  // Rows are parsed into a small row-major chunk, then copied into the column-major matrix a
  // chunk at a time: storing each value straight into its column touches one page per channel
  // per row, which cost more than the number parsing itself.
  constexpr Eigen::Index kChunkRows = 64;
  std::vector<double> chunk(static_cast<size_t>(kChunkRows * channels));
  Eigen::Index chunk_begin = 0;
  const auto flush = [&](Eigen::Index end_row) {
    double* column = values_.data();
    for (int c = 0; c < channels; ++c, column += rows) {
      const double* in = chunk.data() + c;
      for (Eigen::Index r = chunk_begin; r < end_row; ++r, in += channels) column[r] = *in;
    }
    chunk_begin = end_row;
  };
  const std::string row_label = "motion row ";
  Eigen::Index row = 0;
  for (; row < rows; ++row) {
    if ((row % kRowsPerProgressReport) == 0 && row > 0) {
      if (task_.Cancelled()) return CancelledError();
      // By bytes consumed: monotonic, and right also when Frames: overstates the rows present.
      task_.Report(static_cast<double>(p_ - begin_) / static_cast<double>(end_ - begin_));
    }
    // Skip blank lines before the row.
    for (;;) {
      SkipBlanks();
      if (p_ < end_ && IsNewline(*p_)) {
        ConsumeNewline();
      } else {
        break;
      }
    }
    if (p_ >= end_) break;  // fewer rows than declared: a warning below
    for (int c = 0; c < channels; ++c) {
      SkipBlanks();
      if (p_ >= end_ || IsNewline(*p_)) {
        const std::string where =
            row_label + std::to_string(row + 1) + " of " + std::to_string(rows);
        if (p_ >= end_) {
          return ErrorHere("unexpected end of file in " + where + ": it has " + std::to_string(c) +
                           " of " + std::to_string(channels) + " values (the file is truncated)");
        }
        return ErrorHere(where + " has " + std::to_string(c) + " values, expected " +
                         std::to_string(channels));
      }
      double* out = chunk.data() + (row - chunk_begin) * channels + c;
      const char* start = p_;
      const char* first = (*p_ == '+') ? p_ + 1 : p_;
      const std::from_chars_result r =
          std::from_chars(first, end_, *out, std::chars_format::general);
      if (r.ec == std::errc() && (r.ptr == end_ || IsSpace(*r.ptr)) && std::isfinite(*out) &&
          (first == p_ || (first < end_ && *first != '-' && *first != '+'))) {
        p_ = r.ptr;
        continue;
      }
      // Slow path: classify the whole token for the message.
      const char* stop = start;
      while (stop < end_ && !IsSpace(*stop)) ++stop;
      const NumberParse status = ParseNumber(start, stop, out);
      const std::string_view token(start, static_cast<size_t>(stop - start));
      const int column = Column(start);
      if (status == NumberParse::kOk) {  // only reachable through unusual '+' forms; accept
        p_ = stop;
        continue;
      }
      return MakeFileError(file_, line_, column, NumberMessage(status, token, "a number"));
    }
    SkipBlanks();
    if (p_ < end_ && !IsNewline(*p_)) {
      return ErrorHere(row_label + std::to_string(row + 1) + " of " + std::to_string(rows) +
                       " has more than " + std::to_string(channels) + " values");
    }
    if (row + 1 - chunk_begin == kChunkRows) flush(row + 1);
  }
  flush(row);
  if (row < rows) {
    if (row == 0) {
      return ErrorAt(frames_token_, "Frames: declares " + std::to_string(rows) +
                                        " frames but the file has no motion rows");
    }
    warnings_.push_back(ErrorAt(
        frames_token_, "Frames: declares " + std::to_string(rows) + " frames but the file has " +
                           std::to_string(row) + " rows; using " + std::to_string(row)));
    Eigen::MatrixXd kept = values_.topRows(row);
    values_ = std::move(kept);
    return Status::Ok();
  }
  SkipSpace();
  if (p_ < end_) {
    return ErrorHere("trailing data after the " + std::to_string(rows) +
                     " frames declared by 'Frames:'");
  }
  return Status::Ok();
}

Result<BvhReadResult> BvhParser::Parse() {
  if (Status s = ParseHierarchy(); !s) return s.error();
  if (Status s = ParseMotionHeader(); !s) return s.error();
  if (Status s = ParseRows(); !s) return s.error();
  BvhReadResult result;
  result.clip.skeleton = std::move(skeleton_);
  result.clip.values = std::move(values_);
  result.clip.frame_rate_hz = 1.0 / frame_time_s_;
  if (!std::isfinite(result.clip.frame_rate_hz)) {
    return ErrorAt(frames_token_, "Frame Time is too small to give a finite frame rate");
  }
  if (Status s = result.clip.Validate(); !s) return MakeFileError(file_, 0, 0, s.error().message);
  result.warnings = std::move(warnings_);
  task_.Report(1.0);
  return result;
}

}  // namespace

Result<BvhReadResult> ParseBvh(std::string_view bytes, const std::string& file_name,
                               const TaskContext& task) {
  BvhParser parser(bytes, file_name, task);
  return parser.Parse();
}

namespace {

// A whole regular file read into anonymous memory (not zero-filled first, huge pages advised).
// Reading, not mapping the file: a mapped file truncated by another process would raise SIGBUS.
class FileBuffer {
 public:
  FileBuffer() = default;
  FileBuffer(const FileBuffer&) = delete;
  FileBuffer& operator=(const FileBuffer&) = delete;
  ~FileBuffer() {
    if (data_ != nullptr) ::munmap(data_, capacity_);
  }
  // False when this fast path does not apply; ReadFileBytes then reads the file or explains why
  // not.
  bool Read(const std::string& path) {
    constexpr off_t kMaxBytes = off_t{2} << 30;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    struct stat info {};
    bool ok = ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_size > 0 &&
              info.st_size <= kMaxBytes;
    if (ok) {
      capacity_ = static_cast<size_t>(info.st_size);
      void* memory =
          ::mmap(nullptr, capacity_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      ok = memory != MAP_FAILED;
      if (ok) {
        data_ = static_cast<char*>(memory);
        AdviseHugePages(data_, capacity_);
      }
    }
    while (ok && size_ < capacity_) {
      const ssize_t n = ::read(fd, data_ + size_, capacity_ - size_);
      if (n < 0 && errno == EINTR) continue;
      ok = n > 0;  // 0: the file shrank meanwhile; let the slow path report what is there
      if (ok) size_ += static_cast<size_t>(n);
    }
    ::close(fd);
    return ok;
  }
  [[nodiscard]] std::string_view bytes() const { return {data_, size_}; }

 private:
  char* data_ = nullptr;
  size_t capacity_ = 0;
  size_t size_ = 0;
};

}  // namespace

Result<BvhReadResult> ReadBvhFile(const std::string& path, const TaskContext& task) {
  if (Status s = CheckRegularFile(path); !s) return s.error();  // a FIFO would block the open
  FileBuffer buffer;
  std::string fallback;
  std::string_view bytes;
  if (buffer.Read(path)) {
    bytes = buffer.bytes();
  } else {
    Result<std::string> read = ReadFileBytes(path);
    if (!read.ok()) return read.error();
    fallback = std::move(read).value();
    bytes = fallback;
  }
  if (task.Cancelled()) return CancelledError();
  Result<BvhReadResult> read = ParseBvh(bytes, path, task);
  if (!read.ok()) return read.error();
  read->clip.name = std::filesystem::path(path).stem().string();
  return read;
}

}  // namespace choros
