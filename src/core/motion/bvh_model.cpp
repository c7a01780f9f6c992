#include "core/motion/bvh_model.h"

#include <cmath>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/math/transform.h"
#include "core/util/text.h"

namespace skin {

namespace {

constexpr double kMaxScale = 1e6;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

// The Euler convention, as three.js's BVHLoader (examples/jsm/loaders/BVHLoader.js, readFrameData:
// keyframe.rotation.multiply(quat) per rotation channel in file order) and yuki-koyama/bvh11
// (BvhObject::GetTransformationRelativeToParent: transform *= AngleAxis per channel in file order)
// both read it: each rotation channel post-multiplies, so the first channel listed is the
// outermost. For CMU's "Zrotation Yrotation Xrotation" that is R = Rz * Ry * Rx: a vector turns
// about x first. Blender's importer agrees (it maps the channel order to the reversed Euler order
// name: ZYX channels are its 'XYZ' Euler, also Rz * Ry * Rx).
glm::dquat bvhLocalRotation(const BvhMotion& motion, const BvhJoint& joint, int frame) {
  static const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  glm::dquat q(1, 0, 0, 0);
  for (size_t c = 0; c < joint.channels.size(); ++c) {
    if (!isRotation(joint.channels[c])) continue;
    const double degrees = motion.value(frame, joint.firstChannel + int(c));
    q = q * glm::angleAxis(glm::radians(degrees), axes[axisOf(joint.channels[c])]);
  }
  return q;
}

// Position channels: three.js (positions.push(frame.position.x + bone.offset.x), "we have to add
// the joint offset to all values"), bvh11 (Translation(offset) then the position channels) and
// Blender (rest_head_local + the channel location) all add the channels to the OFFSET rather than
// replace it. CMU's ROOT OFFSET is 0, so there both readings agree.
glm::dvec3 bvhLocalTranslation(const BvhMotion& motion, const BvhJoint& joint, int frame) {
  glm::dvec3 t = joint.offset;
  for (size_t c = 0; c < joint.channels.size(); ++c)
    if (!isRotation(joint.channels[c])) t[axisOf(joint.channels[c])] += motion.value(frame, joint.firstChannel + int(c));
  return t;
}

Result<BvhImport> bvhToModel(const BvhMotion& motion, const std::string& path, double scale, Warnings& warnings) {
  const std::string file = fileNameOf(path);
  const std::string stem = std::filesystem::path(path).stem().string();
  if (motion.joints.empty()) return Error{file + ": no joints"};
  if (!std::isfinite(scale) || scale < 0 || scale > kMaxScale)
    return Error{file + ": scale " + formatG9(scale) + " is not a length in metres per file unit (0 < scale <= 1e6, or 0 to detect it)"};
  if (motion.channelCount < 0 || motion.frames < 0 ||
      motion.values.size() != size_t(motion.frames) * size_t(motion.channelCount))
    return Error{file + ": the frame values do not match the channels"};

  BvhImport out;
  out.units = scale == 0 ? detectUnits(motion) : givenUnits(motion, scale);
  if (scale == 0) warnings.add(file + ": lengths taken as " + out.units.assumed);
  out.frames = motion.frames;
  out.frameTime = motion.frameTime;
  const double s = out.units.scale;

  Model& m = out.model;
  m.path = path;
  const int n = int(motion.joints.size());
  m.nodes.resize(n);
  Scene scene;
  scene.name = stem;
  for (int i = 0; i < n; ++i) {
    const BvhJoint& j = motion.joints[i];
    if (j.parent >= i || j.parent < -1) return Error{file + ": joint " + j.name + " does not come after its parent"};
    if (j.firstChannel < 0 || j.channels.size() > 6 || j.firstChannel + int(j.channels.size()) > motion.channelCount)
      return Error{file + ": the channels of " + j.name + " lie outside the frame lines"};
    Node& node = m.nodes[i];
    node.name = j.name;
    node.parent = j.parent;
    node.rest.translation = glm::vec3(j.offset * s);
    if (!finite(node.rest.translation)) return Error{file + ": line " + std::to_string(j.line) + ": OFFSET x scale is not finite"};
    node.restMatrix = toMatrix(node.rest);
    if (j.parent >= 0)
      m.nodes[j.parent].children.push_back(i);
    else
      scene.roots.push_back(i);
    m.nodeOrder.push_back(i);
  }
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  Skin skin;
  skin.name = stem;
  skin.skeleton = 0;
  skin.root = 0;
  std::vector<glm::dmat4> world(n);
  for (int i = 0; i < n; ++i) {
    const glm::dmat4 local = glm::translate(glm::dmat4(1), motion.joints[i].offset * s);
    world[i] = motion.joints[i].parent >= 0 ? world[motion.joints[i].parent] * local : local;
    skin.joints.push_back(i);
    skin.inverseBind.push_back(glm::mat4(glm::inverse(world[i])));
  }
  m.skins.push_back(std::move(skin));

  if (motion.frames == 0) {
    warnings.add(file + ": no frames: the skeleton loads at rest, without an animation");
    return out;
  }
  if (motion.channelCount == 0) {
    warnings.add(file + ": no channels: the skeleton loads at rest, without an animation");
    return out;
  }

  Animation anim;
  anim.name = stem;
  anim.fileIndex = -1;
  anim.edited = false;
  std::vector<float> times(motion.frames);
  for (int f = 0; f < motion.frames; ++f) {
    times[f] = float(double(f) * motion.frameTime);
    if (!std::isfinite(times[f]) || (f > 0 && !(times[f] > times[f - 1])))
      return Error{file + ": frame " + std::to_string(f + 1) + " has no distinct time in seconds (Frame Time " +
                   formatG9(motion.frameTime) + ")"};
  }
  anim.start = 0.0f;
  anim.end = times.back();

  for (int i = 0; i < n; ++i) {
    const BvhJoint& j = motion.joints[i];
    bool hasRotation = false, hasPosition = false;
    for (BvhChannel c : j.channels) (isRotation(c) ? hasRotation : hasPosition) = true;
    if (hasRotation) {
      AnimSampler r;
      r.interpolation = Interpolation::Linear;
      r.times = times;
      r.width = 4;
      r.values.reserve(size_t(motion.frames) * 4);
      glm::quat previous(1, 0, 0, 0);
      for (int f = 0; f < motion.frames; ++f) {
        glm::quat q = safeNormalize(glm::quat(bvhLocalRotation(motion, j, f)));
        // One hemisphere from key to key, so that LINEAR (slerp or nlerp) takes the short way.
        if (f > 0 && glm::dot(q, previous) < 0) q = -q;
        previous = q;
        r.values.insert(r.values.end(), {q.x, q.y, q.z, q.w});
      }
      anim.channels.push_back({i, AnimPath::Rotation, int(anim.samplers.size())});
      anim.samplers.push_back(std::move(r));
    }
    if (hasPosition) {
      AnimSampler t;
      t.interpolation = Interpolation::Linear;
      t.times = times;
      t.width = 3;
      t.values.reserve(size_t(motion.frames) * 3);
      for (int f = 0; f < motion.frames; ++f) {
        const glm::vec3 p(bvhLocalTranslation(motion, j, f) * s);
        if (!finite(p))
          return Error{file + ": frame " + std::to_string(f + 1) + ": the position of " + j.name + " x scale is not finite"};
        t.values.insert(t.values.end(), {p.x, p.y, p.z});
      }
      anim.channels.push_back({i, AnimPath::Translation, int(anim.samplers.size())});
      anim.samplers.push_back(std::move(t));
    }
  }
  m.animations.push_back(std::move(anim));
  return out;
}

Result<BvhImport> bvhToModel(const BvhMotion& motion, const std::string& path, double scale) {
  Warnings ignored;
  return bvhToModel(motion, path, scale, ignored);
}

Result<BvhImport> importBvh(const std::string& path, double scale, Warnings& warnings) {
  auto motion = readBvh(path);
  if (!motion) return motion.error();
  for (const std::string& w : motion->warnings) warnings.add(w);
  return bvhToModel(*motion, path, scale, warnings);
}

}  // namespace skin
