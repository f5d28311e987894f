#include "playback_clock.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace studio {

void PlaybackClock::setTake(double rate, int frame_count) {
  assert(rate > 0.0 && frame_count >= 0 && "a take has a positive rate");
  rate_ = rate;
  frame_count_ = frame_count;
  seek(frame_);
}

void PlaybackClock::advance(double seconds) {
  if (!playing_ || frame_count_ <= 0) return;
  time_ += seconds * speed;
  const double duration = frame_count_ / rate_;
  if (time_ >= duration) {
    if (loop) {
      time_ = std::fmod(time_, duration);
    } else {
      time_ = (frame_count_ - 1) / rate_;
      playing_ = false;
    }
  }
  // A tiny epsilon so that time = f / rate lands on frame f despite rounding.
  frame_ = std::clamp(static_cast<int>(std::floor(time_ * rate_ + 1e-9)), 0, frame_count_ - 1);
}

void PlaybackClock::seek(int frame) {
  frame_ = frame_count_ > 0 ? std::clamp(frame, 0, frame_count_ - 1) : 0;
  time_ = frame_ / rate_;
}

void PlaybackClock::step(int delta) {
  playing_ = false;
  if (frame_count_ <= 0) return;
  int target = frame_ + delta;
  if (loop) target = ((target % frame_count_) + frame_count_) % frame_count_;
  seek(target);
}

void PlaybackClock::setPlaying(bool playing) {
  playing_ = playing && frame_count_ > 0;
  // Playing from the last frame of a non-looping take starts over.
  if (playing_ && !loop && frame_ >= frame_count_ - 1) seek(0);
}

} // namespace studio
