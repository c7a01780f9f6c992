#include "app/animation_player.h"

#include <algorithm>
#include <cmath>

namespace skin::app {

void AnimationPlayer::setRange(float start, float end) {
  start_ = start;
  end_ = std::max(start, end);
  seek(time_);
}

void AnimationPlayer::seek(float t) { time_ = std::clamp(t, start_, end_); }

void AnimationPlayer::advance(float seconds) {
  if (!playing_) return;
  const float length = end_ - start_;
  float t = time_ + seconds * speed_;
  if (length <= 0) {
    time_ = start_;
    return;
  }
  if (loop_) {
    t = start_ + std::fmod(t - start_, length);
    if (t < start_) t += length;
  } else if (t >= end_ || t <= start_) {
    t = std::clamp(t, start_, end_);
    playing_ = false;  // a clip that does not loop stops at its end
  }
  time_ = t;
}

}  // namespace skin::app
