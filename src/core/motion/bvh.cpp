#include "core/motion/bvh.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <unordered_set>

#include "core/gltf/safe_fs.h"
#include "core/util/text.h"

namespace skin {

namespace {

// More frames than this would not keep distinct key times in the float timeline (2^24).
constexpr long long kMaxFrames = 10'000'000;

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
bool isLineEnd(char c) { return c == '\n' || c == '\r'; }
bool isSpace(char c) { return isBlank(c) || isLineEnd(c); }

bool equalsNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = char(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = char(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

// A token as a message shows it: quoted, cut to 40 characters, control and non-ASCII bytes as \xNN.
std::string shown(std::string_view s) {
  std::string out = "'";
  const size_t n = std::min<size_t>(s.size(), 40);
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (s.size() > n) out += "...";
  return out + "'";
}

// Walks the text keeping the line number; line ends are LF, CRLF or a lone CR.
struct Cursor {
  const char* p;
  const char* end;
  int line = 1;

  bool atEnd() const { return p == end; }
  bool atLineEnd() const { return p == end || isLineEnd(*p); }
  void skipBlanks() {
    while (p < end && isBlank(*p)) ++p;
  }
  void skipLineEnd() {
    if (p < end && *p == '\r') {
      ++p;
      if (p < end && *p == '\n') ++p;
      ++line;
    } else if (p < end && *p == '\n') {
      ++p;
      ++line;
    }
  }
  void skipSpace() {
    for (;;) {
      skipBlanks();
      if (p < end && isLineEnd(*p))
        skipLineEnd();
      else
        return;
    }
  }
  // The next token on this line (empty at the line's end).
  std::string_view wordOnLine() {
    skipBlanks();
    const char* s = p;
    while (p < end && !isSpace(*p)) ++p;
    return {s, size_t(p - s)};
  }
  // The next token, on this line or a later one (empty at the end of the text).
  std::string_view word() {
    skipSpace();
    return wordOnLine();
  }
  // Whether only blanks remain on this line (then it moves past the line end).
  bool finishLine() {
    skipBlanks();
    if (!atLineEnd()) return false;
    skipLineEnd();
    return true;
  }
  void skipRestOfLine() {
    while (p < end && !isLineEnd(*p)) ++p;
    skipLineEnd();
  }
};

// Parses a whole token as a finite number that also fits a float (frame values are stored as
// floats). A leading '+' is allowed, as strtod allows it and from_chars does not.
bool parseNumber(std::string_view s, double& out) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b < e && *b == '+') ++b;
  if (b == e) return false;
  auto [ptr, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && ptr == e && std::isfinite(out) && std::abs(out) <= std::numeric_limits<float>::max();
}

struct ChannelName {
  const char* name;
  BvhChannel channel;
};
constexpr ChannelName kChannels[] = {
    {"Xposition", BvhChannel::Xposition}, {"Yposition", BvhChannel::Yposition}, {"Zposition", BvhChannel::Zposition},
    {"Xrotation", BvhChannel::Xrotation}, {"Yrotation", BvhChannel::Yrotation}, {"Zrotation", BvhChannel::Zrotation},
};

bool parseChannel(std::string_view s, BvhChannel& out) {
  for (const auto& c : kChannels)
    if (equalsNoCase(s, c.name)) {
      out = c.channel;
      return true;
    }
  return false;
}

// One open ROOT/JOINT/End Site block.
struct Open {
  int joint;
  bool sawOffset = false;
  bool sawChannels = false;
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& name) : name_(name), c_{text.data(), text.data() + text.size()} {}

  Result<BvhMotion> run() {
    if (Status s = hierarchy(); !s) return s.error();
    if (Status s = motion(); !s) return s.error();
    return std::move(m_);
  }

 private:
  Error fail(int line, const std::string& what) const { return Error{name_ + ": line " + std::to_string(line) + ": " + what}; }

  std::string describe(int joint) const {
    const BvhJoint& j = m_.joints[joint];
    if (j.endSite) return "End Site of " + m_.joints[j.parent].name + " (line " + std::to_string(j.line) + ")";
    return std::string(j.parent < 0 ? "ROOT " : "JOINT ") + j.name + " (line " + std::to_string(j.line) + ")";
  }

  // ROOT/JOINT <name> [{] or End Site [{], the keyword already read; opens the block.
  Status beginJoint(std::string_view keyword, int parent, bool endSite) {
    const int line = c_.line;
    if (int(m_.joints.size()) >= kBvhMaxJoints)
      return fail(line, "more than " + std::to_string(kBvhMaxJoints) + " joints");
    BvhJoint j;
    j.parent = parent;
    j.endSite = endSite;
    j.line = line;
    j.firstChannel = m_.channelCount;  // also for End Sites and joints without CHANNELS: where they would start
    bool braceOnLine = false;
    if (endSite) {
      std::string_view site = c_.wordOnLine();
      if (!equalsNoCase(site, "Site")) return fail(line, "expected 'End Site', found 'End' followed by " + shown(site));
      std::string_view next = c_.wordOnLine();
      if (next == "{") braceOnLine = true;
      else if (!next.empty()) return fail(line, "unexpected " + shown(next) + " after End Site (expected '{')");
      j.name = m_.joints[parent].name + "_End";
    } else {
      // The name is the rest of the line, so that names with spaces survive; a trailing '{' opens.
      for (std::string_view w = c_.wordOnLine(); !w.empty(); w = c_.wordOnLine()) {
        if (w == "{") {
          braceOnLine = true;
          if (std::string_view more = c_.wordOnLine(); !more.empty())
            return fail(line, "unexpected " + shown(more) + " after '{'");
          break;
        }
        if (!j.name.empty()) j.name += ' ';
        j.name.append(w);
      }
      if (j.name.empty()) return fail(line, std::string(keyword) + " needs a name");
      if (!names_.insert(j.name).second)
        m_.warnings.push_back(name_ + ": line " + std::to_string(line) + ": a second joint named '" + j.name + "'");
    }
    if (!braceOnLine) {
      std::string_view brace = c_.word();
      if (brace != "{")
        return fail(c_.line, "expected '{' after " + std::string(endSite ? "End Site" : keyword) + " on line " +
                                 std::to_string(line) + ", found " + (brace.empty() ? std::string("the end of the file") : shown(brace)));
    }
    if (!c_.finishLine()) return fail(c_.line, "unexpected " + shown(c_.wordOnLine()) + " after '{'");
    m_.joints.push_back(std::move(j));
    open_.push_back(Open{int(m_.joints.size()) - 1});
    return Ok{};
  }

  Status offset(Open& o) {
    const int line = c_.line;
    if (o.sawOffset) return fail(line, "a second OFFSET in " + describe(o.joint));
    double v[3];
    for (double& x : v) {
      std::string_view w = c_.wordOnLine();
      if (!parseNumber(w, x))
        return fail(line, "OFFSET needs three numbers, found " + (w.empty() ? std::string("the end of the line") : shown(w)));
    }
    if (!c_.finishLine()) return fail(line, "OFFSET has more than three numbers: " + shown(c_.wordOnLine()));
    m_.joints[o.joint].offset = glm::dvec3(v[0], v[1], v[2]);
    o.sawOffset = true;
    return Ok{};
  }

  Status channels(Open& o) {
    const int line = c_.line;
    BvhJoint& j = m_.joints[o.joint];
    if (j.endSite) return fail(line, "an End Site has no CHANNELS (in " + describe(o.joint) + ")");
    if (o.sawChannels) return fail(line, "a second CHANNELS in " + describe(o.joint));
    std::string_view countWord = c_.wordOnLine();
    int count = -1;
    if (!parseIndex(countWord, count) || count > 6)
      return fail(line, "CHANNELS needs a count from 0 to 6, found " + (countWord.empty() ? std::string("the end of the line") : shown(countWord)));
    for (int i = 0; i < count; ++i) {
      std::string_view w = c_.wordOnLine();
      if (w.empty())
        return fail(line, "CHANNELS " + std::to_string(count) + " lists only " + std::to_string(i) + " channel" + (i == 1 ? "" : "s"));
      BvhChannel ch;
      if (!parseChannel(w, ch))
        return fail(line, "unknown channel " + shown(w) + " (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)");
      if (std::find(j.channels.begin(), j.channels.end(), ch) != j.channels.end())
        return fail(line, std::string("duplicate channel ") + bvhChannelName(ch) + " in " + describe(o.joint));
      j.channels.push_back(ch);
    }
    if (!c_.finishLine())
      return fail(line, "CHANNELS " + std::to_string(count) + " lists more than " + std::to_string(count) + " channels: " +
                            shown(c_.wordOnLine()));
    j.firstChannel = m_.channelCount;
    m_.channelCount += count;
    o.sawChannels = true;
    return Ok{};
  }

  Status close(const Open& o) {
    if (!o.sawOffset) return fail(c_.line, describe(o.joint) + " has no OFFSET");
    if (!c_.finishLine()) return fail(c_.line, "unexpected " + shown(c_.wordOnLine()) + " after '}'");
    open_.pop_back();
    return Ok{};
  }

  Status hierarchy() {
    if (c_.end - c_.p >= 3 && std::memcmp(c_.p, "\xEF\xBB\xBF", 3) == 0) c_.p += 3;  // UTF-8 BOM
    if (const void* nul = std::memchr(c_.p, 0, size_t(c_.end - c_.p))) {
      const int line = 1 + int(std::count(c_.p, static_cast<const char*>(nul), '\n'));
      return fail(line, "a NUL byte: not a text file (binary data?)");
    }
    std::string_view first = c_.word();
    if (!equalsNoCase(first, "HIERARCHY"))
      return fail(c_.line, "expected HIERARCHY, found " + (first.empty() ? std::string("an empty file") : shown(first)));
    if (!c_.finishLine()) return fail(c_.line, "unexpected " + shown(c_.wordOnLine()) + " after HIERARCHY");
    for (;;) {
      std::string_view w = c_.word();
      if (open_.empty()) {
        if (equalsNoCase(w, "ROOT")) {
          if (Status s = beginJoint("ROOT", -1, false); !s) return s;
        } else if (equalsNoCase(w, "MOTION")) {
          if (m_.joints.empty()) return fail(c_.line, "MOTION before any ROOT");
          if (!c_.finishLine()) return fail(c_.line, "unexpected " + shown(c_.wordOnLine()) + " after MOTION");
          return Ok{};
        } else if (w.empty()) {
          return fail(c_.line, m_.joints.empty() ? "expected ROOT, found the end of the file" : "expected MOTION, found the end of the file");
        } else {
          return fail(c_.line, "unknown keyword " + shown(w) + (m_.joints.empty() ? " (expected ROOT)" : " (expected ROOT or MOTION; a '}' too many?)"));
        }
        continue;
      }
      Open& o = open_.back();
      const bool endSite = m_.joints[o.joint].endSite;
      if (w == "}") {
        if (Status s = close(o); !s) return s;
      } else if (equalsNoCase(w, "OFFSET")) {
        if (Status s = offset(o); !s) return s;
      } else if (equalsNoCase(w, "CHANNELS")) {
        if (Status s = channels(o); !s) return s;
      } else if (!endSite && equalsNoCase(w, "JOINT")) {
        if (Status s = beginJoint("JOINT", o.joint, false); !s) return s;
      } else if (!endSite && equalsNoCase(w, "End")) {
        if (Status s = beginJoint("End", o.joint, true); !s) return s;
      } else if (w.empty()) {
        return fail(c_.line, "the file ends inside " + describe(o.joint) + ": missing '}'");
      } else if (equalsNoCase(w, "MOTION") || equalsNoCase(w, "ROOT")) {
        return fail(c_.line, "found " + shown(w) + " inside " + describe(o.joint) + ": missing '}'");
      } else {
        return fail(c_.line, "unknown keyword " + shown(w) + " in " + describe(o.joint) +
                                 (endSite ? " (expected OFFSET or '}')" : " (expected OFFSET, CHANNELS, JOINT, End Site or '}')"));
      }
    }
  }

  Status motion() {
    // Frames: n
    std::string_view w = c_.word();
    const int framesLine = c_.line;
    if (!equalsNoCase(w, "Frames:"))
      return fail(framesLine, "expected 'Frames:', found " + (w.empty() ? std::string("the end of the file") : shown(w)));
    std::string_view n = c_.wordOnLine();
    long long frames = -1;
    {
      auto [ptr, ec] = std::from_chars(n.data(), n.data() + n.size(), frames);
      if (n.empty() || ec != std::errc() || ptr != n.data() + n.size() || frames < 0)
        return fail(framesLine, "Frames: needs a frame count (a whole number >= 0), found " +
                                    (n.empty() ? std::string("the end of the line") : shown(n)));
    }
    if (frames > kMaxFrames)
      return fail(framesLine, "Frames: " + std::string(n) + " is more than " + std::to_string(kMaxFrames) + " frames");
    if (!c_.finishLine()) return fail(framesLine, "unexpected " + shown(c_.wordOnLine()) + " after the frame count");
    m_.frames = int(frames);

    // Frame Time: seconds
    w = c_.word();
    const int timeLine = c_.line;
    std::string_view time = c_.wordOnLine();
    if (!equalsNoCase(w, "Frame") || !equalsNoCase(time, "Time:"))
      return fail(timeLine, "expected 'Frame Time:', found " + (w.empty() ? std::string("the end of the file") : shown(w)));
    std::string_view t = c_.wordOnLine();
    double frameTime = 0;
    if (!parseNumber(t, frameTime))
      return fail(timeLine, "Frame Time: needs a number of seconds, found " + (t.empty() ? std::string("the end of the line") : shown(t)));
    if (!(frameTime >= kBvhMinFrameTime && frameTime <= kBvhMaxFrameTime))
      return fail(timeLine, "Frame Time: " + std::string(t) + " is not a frame time (expected seconds from " +
                                formatG9(kBvhMinFrameTime) + " to " + formatG9(kBvhMaxFrameTime) + ", e.g. 0.0083333 for 120 fps)");
    if (!c_.finishLine()) return fail(timeLine, "unexpected " + shown(c_.wordOnLine()) + " after the frame time");
    m_.frameTime = frameTime;

    if (m_.channelCount > 0) {
      if (Status s = frameLines(framesLine); !s) return s;
    }
    // Anything after the last frame (some exporters append blank lines or notes) is ignored.
    int extra = 0, firstExtra = 0;
    while (!c_.atEnd()) {
      c_.skipBlanks();
      if (!c_.atLineEnd()) {
        if (!extra) firstExtra = c_.line;
        ++extra;
      }
      c_.skipRestOfLine();
    }
    if (extra)
      m_.warnings.push_back(name_ + ": ignored " + std::to_string(extra) + " line" + (extra == 1 ? "" : "s") +
                            " after the last frame (from line " + std::to_string(firstExtra) + ")");
    return Ok{};
  }

  // The channel a column of a frame line belongs to, for messages: "JOINT Hips (line 3) Zrotation".
  std::string columnName(int column) const {
    for (size_t j = 0; j < m_.joints.size(); ++j) {
      const BvhJoint& joint = m_.joints[j];
      if (column >= joint.firstChannel && column < joint.firstChannel + int(joint.channels.size()))
        return describe(int(j)) + " " + bvhChannelName(joint.channels[column - joint.firstChannel]);
    }
    return "column " + std::to_string(column + 1);
  }

  Status frameLines(int framesLine) {
    const size_t count = size_t(m_.channelCount);
    // Each number takes at least two bytes (a digit and a separator): a Frames count beyond what
    // the rest of the text could hold is not believed when sizing the array.
    const size_t possible = size_t(c_.end - c_.p) / (2 * count) + 1;
    m_.values.reserve(std::min<size_t>(size_t(m_.frames), possible) * count);
    for (int f = 0; f < m_.frames; ++f) {
      c_.skipSpace();
      if (c_.atEnd())
        return fail(c_.line, "the file ends after " + std::to_string(f) + " of " + std::to_string(m_.frames) +
                                 " frames (Frames: on line " + std::to_string(framesLine) + ")");
      const int line = c_.line;
      for (size_t k = 0; k < count; ++k) {
        std::string_view w = c_.wordOnLine();
        if (w.empty())
          return fail(line, "frame " + std::to_string(f + 1) + " has " + std::to_string(k) + " numbers, expected " +
                                std::to_string(count) + " (one per channel)");
        double v;
        if (!parseNumber(w, v))
          return fail(line, shown(w) + " is not a finite number (frame " + std::to_string(f + 1) + ", " + columnName(int(k)) + ")");
        m_.values.push_back(float(v));
      }
      if (!c_.finishLine())
        return fail(line, "frame " + std::to_string(f + 1) + " has more than " + std::to_string(count) +
                              " numbers (one per channel): " + shown(c_.wordOnLine()));
    }
    return Ok{};
  }

  std::string name_;
  Cursor c_;
  BvhMotion m_;
  std::vector<Open> open_;
  std::unordered_set<std::string> names_;
};

}  // namespace

const char* bvhChannelName(BvhChannel c) {
  for (const auto& n : kChannels)
    if (n.channel == c) return n.name;
  return "?";
}

Result<BvhMotion> parseBvh(std::string_view text, const std::string& name) {
  if (text.size() > kBvhMaxBytes)
    return Error{name + ": " + std::to_string(text.size()) + " bytes, more than a BVH file may have (" +
                 std::to_string(kBvhMaxBytes >> 20) + " MiB)"};
  return Parser(text, name).run();
}

Result<BvhMotion> readBvh(const std::string& path) {
  const std::string name = fileNameOf(path);
  // The size is checked before reading: a huge file is refused without being read.
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    const uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kBvhMaxBytes)
      return Error{name + ": " + std::to_string(size) + " bytes, more than a BVH file may have (" +
                   std::to_string(kBvhMaxBytes >> 20) + " MiB)"};
  }
  std::vector<unsigned char> bytes;
  if (std::string why = readWholeFile(path, bytes); !why.empty()) return Error{name + ": " + why};
  return parseBvh(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), name);
}

}  // namespace skin
