#pragma once
// PlaybackClock: plays a take at its own frame rate. Time comes from outside (the loop passes each frame's seconds),
// so tests drive it with an exact, injected clock.
namespace studio {

class PlaybackClock {
public:
  // Sets the take being played; keeps the current frame if it still exists.
  // @param[in] rate         frames per second, > 0
  // @param[in] frame_count  >= 0
  void setTake(double rate, int frame_count);
  // Advances by `seconds` of wall time if playing: frame = floor(time * rate), time += seconds * speed; at the end
  // it wraps (loop) or stops on the last frame.
  void advance(double seconds);
  // Jumps to a frame (clamped) and keeps playing or not as before.
  void seek(int frame);
  // Steps by `delta` frames (clamped, or wrapped when looping) and pauses.
  void step(int delta);
  void setPlaying(bool playing);
  void togglePlaying() { setPlaying(!playing_); }

  int frame() const { return frame_; }
  int frameCount() const { return frame_count_; }
  double rate() const { return rate_; }
  double time() const { return time_; }
  bool playing() const { return playing_; }

  bool loop = true;
  double speed = 1.0; // playback speed factor, > 0

private:
  double rate_ = 30.0;
  int frame_count_ = 0;
  double time_ = 0.0; // seconds since frame 0
  int frame_ = 0;
  bool playing_ = false;
};

} // namespace studio
