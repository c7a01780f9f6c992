#pragma once
// Playback of one animation: play, pause, loop or hold at the end, speed, scrub. The viewer
// advances it by the frame's wall-clock time and samples the model at time().
namespace skin::app {

class AnimationPlayer {
 public:
  void setRange(float start, float end);  // the clip's first and last key times
  void play() { playing_ = true; }
  void pause() { playing_ = false; }
  void toggle() { playing_ = !playing_; }
  bool playing() const { return playing_; }
  void setLoop(bool loop) { loop_ = loop; }
  bool loop() const { return loop_; }
  void setSpeed(float speed) { speed_ = speed; }  // negative plays backwards
  float speed() const { return speed_; }
  // Jumps to t (the timeline's scrub); clamps to the range.
  void seek(float t);
  // Advances by `seconds` of wall-clock time; at an end it wraps (loop) or stops there.
  void advance(float seconds);
  float time() const { return time_; }
  float start() const { return start_; }
  float end() const { return end_; }

 private:
  float start_ = 0, end_ = 0, time_ = 0, speed_ = 1;
  bool playing_ = false, loop_ = true;
};

}  // namespace skin::app
