#include "core/anim/sample.h"

#include <algorithm>
#include <cmath>

namespace skin {

namespace {
// Spherical interpolation along the shorter arc, falling back to nlerp when nearly parallel.
void slerp4(const float* a, const float* b, float u, float* out) {
  float dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  float sign = dot < 0 ? -1.0f : 1.0f;
  dot *= sign;
  float wa, wb;
  if (dot > 0.9995f) {
    wa = 1 - u;
    wb = u;
  } else {
    float theta = std::acos(std::min(dot, 1.0f));
    float s = std::sin(theta);
    wa = std::sin((1 - u) * theta) / s;
    wb = std::sin(u * theta) / s;
  }
  for (int i = 0; i < 4; ++i) out[i] = wa * a[i] + sign * wb * b[i];
}
}  // namespace

void sampleValues(const AnimSampler& s, float t, float* out, bool isRotation) {
  const int w = s.width;
  const size_t n = s.times.size();
  const bool cubic = s.interpolation == Interpolation::CubicSpline;
  // In CUBICSPLINE each key stores in-tangent, value, out-tangent.
  auto value = [&](size_t k) { return &s.values[(cubic ? 3 * k + 1 : k) * w]; };
  if (n == 0 || w == 0) return;
  if (n == 1 || !(t > s.times.front())) {
    std::copy_n(value(0), w, out);
    return;
  }
  if (t >= s.times.back()) {
    std::copy_n(value(n - 1), w, out);
    return;
  }
  size_t k = static_cast<size_t>(std::upper_bound(s.times.begin(), s.times.end(), t) - s.times.begin()) - 1;
  const float t0 = s.times[k], t1 = s.times[k + 1];
  const float dt = t1 - t0;
  const float u = dt > 0 ? (t - t0) / dt : 0.0f;
  switch (s.interpolation) {
    case Interpolation::Step: std::copy_n(value(k), w, out); return;
    case Interpolation::Linear:
      if (isRotation && w == 4) {
        slerp4(value(k), value(k + 1), u, out);
      } else {
        const float* a = value(k);
        const float* b = value(k + 1);
        for (int i = 0; i < w; ++i) out[i] = a[i] + (b[i] - a[i]) * u;
      }
      return;
    case Interpolation::CubicSpline: {
      const float* p0 = value(k);
      const float* m0 = &s.values[(3 * k + 2) * w];  // out-tangent of key k
      const float* p1 = value(k + 1);
      const float* m1 = &s.values[(3 * (k + 1)) * w];  // in-tangent of key k+1
      const float u2 = u * u, u3 = u2 * u;
      const float h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
      for (int i = 0; i < w; ++i) out[i] = h00 * p0[i] + h10 * dt * m0[i] + h01 * p1[i] + h11 * dt * m1[i];
      return;
    }
  }
}

void applyAnimation(const Model& model, const Animation& a, float t, Pose& pose) {
  std::vector<float> buf;
  for (const auto& c : a.channels) {
    const AnimSampler& s = a.samplers[c.sampler];
    buf.assign(static_cast<size_t>(s.width), 0.0f);
    sampleValues(s, t, buf.data(), c.path == AnimPath::Rotation);
    Trs& trs = pose.local[c.node];
    switch (c.path) {
      case AnimPath::Translation: trs.translation = glm::vec3(buf[0], buf[1], buf[2]); break;
      case AnimPath::Scale: trs.scale = glm::vec3(buf[0], buf[1], buf[2]); break;
      case AnimPath::Rotation: trs.rotation = safeNormalize(glm::quat(buf[3], buf[0], buf[1], buf[2])); break;
      case AnimPath::Weights: {
        auto& mw = pose.morphWeights[c.node];
        for (size_t i = 0; i < mw.size() && i < buf.size(); ++i) mw[i] = buf[i];
        break;
      }
    }
  }
  (void)model;
}

}  // namespace skin
