// Plays a clip's sound events (stage.xml <sound>, WAV files in the export's audio/ folder) through
// SDL2 audio. Each file is read from the export (folder or .tbg), decoded and converted to the
// device format once; playing queues it. Without an audio device it stays silent and says why.
#pragma once

#include <SDL.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hrt/project.hpp"

namespace hrt::viewer {

class SoundPlayer {
 public:
  SoundPlayer() = default;
  ~SoundPlayer();
  SoundPlayer(const SoundPlayer&) = delete;
  SoundPlayer& operator=(const SoundPlayer&) = delete;

  // Plays Project::sounds[sound] from `offset` seconds into the file (a sound that should have
  // started before the clip did). Problems are kept in lastMessage(), never thrown.
  void play(const Project& project, Index sound, double offset = 0);
  void forget();   // drops decoded sounds (after a reload)
  void setMuted(bool muted) { muted_ = muted; }
  bool muted() const { return muted_; }
  const std::string& lastMessage() const { return message_; }
  int played() const { return played_; }

 private:
  bool openDevice();
  const std::vector<uint8_t>* decoded(const Project& project, Index sound);

  SDL_AudioDeviceID device_ = 0;
  SDL_AudioSpec spec_{};
  bool triedDevice_ = false;
  bool muted_ = false;
  int played_ = 0;
  std::map<std::string, std::vector<uint8_t>> cache_;   // by path within the export
  std::string message_;
};

}  // namespace hrt::viewer
