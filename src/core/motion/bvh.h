#pragma once
// BVH (Biovision Hierarchy) motion capture files: text in, plain data out, errors as values.
//
// What is read (the format as CMU, 3ds Max, MotionBuilder and Blender write it):
//   HIERARCHY, then one or more ROOT blocks (several ROOTs are rare but allowed: each starts a
//   hierarchy of its own, and the frame lines hold their channels one after the other);
//   ROOT/JOINT <name> { OFFSET x y z  CHANNELS n <channel>...  children... }, End Site { OFFSET };
//   MOTION, "Frames: n", "Frame Time: seconds", then one line per frame holding exactly one
//   number per channel, in the order the channels appear in the hierarchy.
// Any 0..6 distinct channels on any joint, in any order. Keywords match case-insensitively
// ("End site", "ROOT"); tokens split on spaces and tabs; CRLF, CR-only and LF line ends; an
// UTF-8 byte order mark is skipped. "{" may end the ROOT/JOINT line; a joint name is the rest of
// its line (names with spaces survive).
//
// Refused, with the file name, the line and what was expected: NUL bytes (binary files), unknown
// keywords, missing braces, OFFSETs without three numbers, unknown or duplicate channels, more
// than 6 channels, frame lines with too few or too many numbers, fewer frame lines than Frames:,
// numbers that are not numbers or not finite (nan, inf, 1e999), Frame Time <= 0 or not finite,
// Frames counts beyond what the remaining text could hold (no allocation is sized from the header
// alone), more than kBvhMaxJoints joints, files over kBvhMaxBytes.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/util/result.h"

namespace skin {

constexpr size_t kBvhMaxBytes = 512ull << 20;  // 512 MiB: about 7 hours of 100-channel 120 fps capture
constexpr int kBvhMaxJoints = 10000;
// Shorter frame times than this are not capture rates (and their key times would not stay
// distinct in the float timeline); longer ones than kBvhMaxFrameTime are not either.
constexpr double kBvhMinFrameTime = 1e-6;
constexpr double kBvhMaxFrameTime = 3600.0;

enum class BvhChannel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

// "Xposition" ... as the files spell them.
const char* bvhChannelName(BvhChannel c);
inline bool isRotation(BvhChannel c) { return c >= BvhChannel::Xrotation; }
// The axis a channel moves along or turns about: 0 x, 1 y, 2 z.
inline int axisOf(BvhChannel c) { return static_cast<int>(c) % 3; }

struct BvhJoint {
  std::string name;  // End Sites: "<parent name>_End"
  int parent = -1;   // index into BvhMotion::joints, -1 for a ROOT
  glm::dvec3 offset{0.0};
  std::vector<BvhChannel> channels;  // in file order
  int firstChannel = 0;              // column of channels[0] in a frame line (the next column when none)
  bool endSite = false;
  int line = 0;  // of the ROOT/JOINT/End Site keyword
};

struct BvhMotion {
  std::vector<BvhJoint> joints;  // file order, parents first; End Sites as joints with endSite=true and no channels
  int frames = 0;
  double frameTime = 0.0;      // seconds
  std::vector<float> values;   // frames x channelCount, row-major
  int channelCount = 0;
  std::vector<std::string> warnings;  // non-fatal: lines after the last frame, repeated joint names

  float value(int frame, int column) const { return values[static_cast<size_t>(frame) * channelCount + column]; }
};

// `name` is what messages call the text ("131_01.bvh").
Result<BvhMotion> parseBvh(std::string_view text, const std::string& name);

// Reads a regular file of at most kBvhMaxBytes and parses it; messages name the file's name.
Result<BvhMotion> readBvh(const std::string& path);

}  // namespace skin
