// SDL2 audio for sound events (sound_player.hpp).
#include "sound_player.hpp"

#include <algorithm>
#include <cstring>

#include "hrt/load.hpp"

namespace hrt::viewer {

SoundPlayer::~SoundPlayer() {
  if (device_ != 0) SDL_CloseAudioDevice(device_);
  if (triedDevice_) SDL_QuitSubSystem(SDL_INIT_AUDIO);
}

bool SoundPlayer::openDevice() {
  if (triedDevice_) return device_ != 0;
  triedDevice_ = true;
  if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
    message_ = std::string("no audio: ") + SDL_GetError();
    return false;
  }
  SDL_AudioSpec want{};
  want.freq = 44100;
  want.format = AUDIO_S16SYS;
  want.channels = 2;
  want.samples = 1024;
  device_ = SDL_OpenAudioDevice(nullptr, 0, &want, &spec_, 0);
  if (device_ == 0) {
    message_ = std::string("no audio device: ") + SDL_GetError();
    return false;
  }
  SDL_PauseAudioDevice(device_, 0);
  return true;
}

const std::vector<uint8_t>* SoundPlayer::decoded(const Project& project, Index sound) {
  const std::string path(project.str(project.sounds[sound].path));
  auto found = cache_.find(path);
  if (found != cache_.end()) return found->second.empty() ? nullptr : &found->second;
  std::vector<uint8_t>& out = cache_[path];   // stays empty on failure: not retried every loop
  Result<std::string> bytes = readExportFile(project, path);
  if (!bytes) {
    message_ = bytes.error().toString();
    return nullptr;
  }
  SDL_AudioSpec wav{};
  Uint8* samples = nullptr;
  Uint32 length = 0;
  SDL_RWops* rw = SDL_RWFromConstMem(bytes->data(), static_cast<int>(bytes->size()));
  if (SDL_LoadWAV_RW(rw, 1, &wav, &samples, &length) == nullptr) {
    message_ = path + ": " + SDL_GetError();
    return nullptr;
  }
  SDL_AudioCVT cvt;
  if (SDL_BuildAudioCVT(&cvt, wav.format, wav.channels, wav.freq, spec_.format, spec_.channels, spec_.freq) < 0) {
    message_ = path + ": " + SDL_GetError();
    SDL_FreeWAV(samples);
    return nullptr;
  }
  out.assign(static_cast<size_t>(length) * static_cast<size_t>(cvt.len_mult > 0 ? cvt.len_mult : 1), 0);
  std::memcpy(out.data(), samples, length);
  SDL_FreeWAV(samples);
  cvt.buf = out.data();
  cvt.len = static_cast<int>(length);
  if (cvt.needed && SDL_ConvertAudio(&cvt) != 0) {
    message_ = path + ": " + SDL_GetError();
    out.clear();
    return nullptr;
  }
  out.resize(static_cast<size_t>(cvt.needed ? cvt.len_cvt : static_cast<int>(length)));
  return &out;
}

void SoundPlayer::play(const Project& project, Index sound, double offset) {
  if (muted_ || sound >= project.sounds.size() || !openDevice()) return;
  const std::vector<uint8_t>* samples = decoded(project, sound);
  if (samples == nullptr) return;
  const size_t frameBytes = SDL_AUDIO_BITSIZE(spec_.format) / 8 * spec_.channels;
  const double skipFrames = std::max(0.0, offset) * spec_.freq;
  const size_t skip = std::min(samples->size(), static_cast<size_t>(skipFrames) * frameBytes);
  if (skip == samples->size()) return;   // started so long ago that it is over
  // Queued after whatever is still playing: short effects rarely overlap in a preview.
  if (SDL_QueueAudio(device_, samples->data() + skip, static_cast<Uint32>(samples->size() - skip)) != 0) {
    message_ = std::string("audio: ") + SDL_GetError();
    return;
  }
  ++played_;
  message_ = "played " + std::string(project.str(project.sounds[sound].name));
}

void SoundPlayer::forget() { cache_.clear(); }

}  // namespace hrt::viewer
