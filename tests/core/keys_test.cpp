// Editing keys per joint and channel (core/anim/keys.h) and the undoable clip edits over them
// (core/doc/clip_edit.h).
#include <gtest/gtest.h>

#include "core/anim/keys.h"
#include "core/anim/sample.h"
#include "core/doc/clip_edit.h"
#include "core/rig/generate.h"

namespace skin {
namespace {

const float kZero[3] = {0, 0, 0};

glm::quat quatAt(const Animation& clip, int channel, float t) {
  float v[4];
  sampleValues(clip.samplers[clip.channels[channel].sampler], t, v, true);
  return glm::normalize(glm::quat(v[3], v[0], v[1], v[2]));
}

glm::vec3 vec3At(const Animation& clip, int channel, float t) {
  float v[3];
  sampleValues(clip.samplers[clip.channels[channel].sampler], t, v, false);
  return {v[0], v[1], v[2]};
}

TEST(Keys, SetAddsOrReplacesInOrderPerChannel) {
  Animation clip;
  const float a[3] = {1, 0, 0}, b[3] = {3, 0, 0}, c[3] = {2, 0, 0};
  setChannelKey(clip, 1, AnimPath::Translation, 1.0f, b);
  setChannelKey(clip, 1, AnimPath::Translation, 0.0f, a);
  setChannelKey(clip, 1, AnimPath::Translation, 0.5f, c);
  setChannelKey(clip, 1, AnimPath::Translation, 1.00005f, a);  // within the tolerance: replaces
  ASSERT_EQ(clip.channels.size(), 1u);
  EXPECT_EQ(clip.samplers[0].times, (std::vector<float>{0.0f, 0.5f, 1.0f}));
  EXPECT_FLOAT_EQ(vec3At(clip, 0, 1.0f).x, 1.0f);
  EXPECT_FLOAT_EQ(vec3At(clip, 0, 0.25f).x, 1.5f);
  EXPECT_FLOAT_EQ(clip.start, 0.0f);
  EXPECT_FLOAT_EQ(clip.end, 1.0f);
  // Another path of the same joint is its own channel.
  setChannelKey(clip, 1, AnimPath::Scale, 2.0f, a);
  EXPECT_EQ(clip.channels.size(), 2u);
  EXPECT_FLOAT_EQ(clip.end, 2.0f);
  EXPECT_EQ(findChannel(clip, 1, AnimPath::Scale), 1);
  EXPECT_EQ(findChannel(clip, 2, AnimPath::Scale), -1);
}

TEST(Keys, RotationKeysStayOnOneHemisphere) {
  Animation clip;
  const glm::quat q0 = glm::angleAxis(glm::radians(170.0f), glm::vec3(0, 0, 1));
  const glm::quat q1 = -glm::angleAxis(glm::radians(-170.0f), glm::vec3(0, 0, 1));  // the far sign
  const float v0[4] = {q0.x, q0.y, q0.z, q0.w}, v1[4] = {q1.x, q1.y, q1.z, q1.w};
  setChannelKey(clip, 0, AnimPath::Rotation, 0.0f, v0);
  setChannelKey(clip, 0, AnimPath::Rotation, 1.0f, v1);
  const auto& v = clip.samplers[0].values;
  EXPECT_GT(v[0] * v[4] + v[1] * v[5] + v[2] * v[6] + v[3] * v[7], 0.0f);
  // Halfway the short way round: 180 degrees, not 0.
  EXPECT_NEAR(glm::degrees(glm::angle(quatAt(clip, 0, 0.5f))), 180.0f, 0.5f);
}

TEST(Keys, SharedSamplersAreCopiedBeforeAnEdit) {
  Animation clip;
  AnimSampler s;
  s.width = 3;
  s.times = {0, 1};
  s.values = {0, 0, 0, 1, 1, 1};
  clip.samplers.push_back(s);
  clip.channels.push_back({0, AnimPath::Translation, 0});
  clip.channels.push_back({0, AnimPath::Scale, 0});  // the same sampler (glTF allows it)
  const float v[3] = {5, 5, 5};
  setChannelKey(clip, 0, AnimPath::Translation, 0.5f, v);
  EXPECT_EQ(clip.samplers.size(), 2u);
  EXPECT_EQ(clip.samplers[clip.channels[1].sampler].times.size(), 2u);  // scale untouched
  EXPECT_EQ(clip.samplers[clip.channels[0].sampler].times.size(), 3u);
}

TEST(Keys, CubicSplineKeepsTangentsAndNewKeysGetCatmullRom) {
  Animation clip;
  AnimSampler s;
  s.interpolation = Interpolation::CubicSpline;
  s.width = 3;
  s.times = {0, 2};
  // in, value, out per key: a curve that eases from x=0 to x=2.
  s.values = {7, 7, 7, 0, 0, 0, 0.5f, 0, 0, 0.25f, 0, 0, 2, 0, 0, 9, 9, 9};
  clip.samplers.push_back(s);
  clip.channels.push_back({0, AnimPath::Translation, 0});
  const float mid[3] = {1, 0, 0};
  setChannelKey(clip, 0, AnimPath::Translation, 1.0f, mid);
  const auto& v = clip.samplers[0].values;
  ASSERT_EQ(v.size(), 27u);
  EXPECT_FLOAT_EQ(v[0], 7);   // the first key's in-tangent kept
  EXPECT_FLOAT_EQ(v[26], 9);  // the last key's out-tangent kept
  EXPECT_FLOAT_EQ(v[9], 1.0f);   // the new key's in-tangent: (2 - 0) / (2 - 0)
  EXPECT_FLOAT_EQ(v[15], 1.0f);  // and its out-tangent
  EXPECT_FLOAT_EQ(vec3At(clip, 0, 1.0f).x, 1.0f);
  // To LINEAR the tangents go; back to CUBICSPLINE they are made anew.
  setInterpolation(clip, 0, Interpolation::Linear);
  EXPECT_EQ(clip.samplers[0].values.size(), 9u);
  EXPECT_FLOAT_EQ(vec3At(clip, 0, 0.5f).x, 0.5f);
  setInterpolation(clip, 0, Interpolation::CubicSpline);
  EXPECT_EQ(clip.samplers[0].values.size(), 27u);
  EXPECT_NEAR(vec3At(clip, 0, 0.5f).x, 0.5f, 0.1f);
}

TEST(Keys, DeleteAndMove) {
  Animation clip;
  const float v[3] = {1, 2, 3};
  setChannelKey(clip, 0, AnimPath::Translation, 0.0f, v);
  setChannelKey(clip, 0, AnimPath::Translation, 1.0f, kZero);
  setChannelKey(clip, 3, AnimPath::Scale, 0.5f, v);
  EXPECT_FALSE(moveKey(clip, 0, 0, 1.0f));  // onto the other key: refused
  ASSERT_TRUE(moveKey(clip, 0, 0, 2.0f));   // the first key becomes the last
  EXPECT_EQ(clip.samplers[0].times, (std::vector<float>{1.0f, 2.0f}));
  EXPECT_FLOAT_EQ(vec3At(clip, 0, 2.0f).y, 2.0f);
  EXPECT_FLOAT_EQ(clip.end, 2.0f);
  EXPECT_FALSE(deleteKey(clip, 0, 5));
  ASSERT_TRUE(deleteKey(clip, 1, 0));  // the scale channel's only key: the channel goes
  EXPECT_EQ(clip.channels.size(), 1u);
  EXPECT_EQ(clip.samplers.size(), 1u);
  EXPECT_EQ(clip.channels[0].sampler, 0);
}

TEST(Keys, JointKeysListTimesWithTheirChannels) {
  Model m = makeCandyWrapperRig();
  Pose p = restPose(m);
  Animation clip;
  keyJoint(clip, p, 1, 0.0f);
  keyJoint(clip, p, 1, 1.0f, ChannelMask{false, true, false});
  keyJoint(clip, p, 0, 0.5f);
  const auto rows = jointKeys(clip, 1);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FLOAT_EQ(rows[0].time, 0.0f);
  EXPECT_GE(rows[0].channel[0], 0);
  EXPECT_GE(rows[0].channel[2], 0);
  EXPECT_EQ(rows[1].channel[0], -1);  // only rotation at 1 s
  EXPECT_GE(rows[1].channel[1], 0);
  EXPECT_EQ(keyTimes(clip), (std::vector<float>{0.0f, 0.5f, 1.0f}));
}

TEST(ClipEdit, UndoAndRedoOnlyTheChannelsThatChanged) {
  Document doc;
  doc.model = makeCandyWrapperRig();
  doc.pose = restPose(doc.model);
  const Animation original = doc.model.animations[0];
  Animation edited = original;
  const float v[3] = {0, 1, 0};
  setChannelKey(edited, 0, AnimPath::Translation, 0.7f, v);  // a new channel
  const int tip = 1;
  const int c = findChannel(edited, tip, AnimPath::Rotation);
  ASSERT_GE(c, 0);
  deleteKey(edited, c, 0);  // and a key fewer on an existing one
  auto edit = ClipEdit::between("edit", 0, original, edited);
  ASSERT_TRUE(edit);
  EXPECT_FALSE(ClipEdit::between("none", 0, original, original));
  History h;
  h.perform(doc, std::move(edit));
  const Animation& now = doc.model.animations[0];
  EXPECT_GE(findChannel(now, 0, AnimPath::Translation), 0);
  EXPECT_TRUE(now.edited);
  h.undo(doc);
  const Animation& back = doc.model.animations[0];
  EXPECT_EQ(findChannel(back, 0, AnimPath::Translation), -1);
  for (float t : {0.0f, 0.3f, 1.0f, 2.0f}) {
    Pose a = restPose(doc.model), b = restPose(doc.model);
    applyAnimation(doc.model, back, t, a);
    applyAnimation(doc.model, original, t, b);
    EXPECT_NEAR(std::abs(glm::dot(a.local[tip].rotation, b.local[tip].rotation)), 1.0f, 1e-6f) << t;
  }
  h.redo(doc);
  EXPECT_GE(findChannel(doc.model.animations[0], 0, AnimPath::Translation), 0);
  // A clip added is one step too.
  const size_t clips = doc.model.animations.size();
  h.perform(doc, std::make_unique<AddClipEdit>("add", edited));
  EXPECT_EQ(doc.model.animations.size(), clips + 1);
  h.undo(doc);
  EXPECT_EQ(doc.model.animations.size(), clips);
}

}  // namespace
}  // namespace skin
