// A video of studio frames (playback export): MJPG in .avi or MPEG-4 in .mp4, through OpenCV's videoio.
// Written to a temporary file and renamed when closed, so a cancelled or failed export leaves nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace hv {

class VideoFile {
 public:
  // hv::Error naming `path` for an unknown extension or when no encoder opens.
  VideoFile(const std::string& path, int width, int height, double framesPerSecond);
  ~VideoFile();  // without close(): the temporary file is removed
  VideoFile(const VideoFile&) = delete;
  VideoFile& operator=(const VideoFile&) = delete;

  // One frame of 32-bit pixels (0xAARRGGBB words, Qt's RGB32), `width` x `height`, rows `strideBytes` apart.
  void add(const std::uint8_t* pixels, int strideBytes);
  // Finishes the file and moves it to `path`.
  void close();
  int framesWritten() const { return frames_; }

  // How many frames a video file holds (what OpenCV decodes), for checks; hv::Error when it cannot be opened.
  static int frameCount(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_, temporary_;
  int width_, height_, frames_ = 0;
};

}  // namespace hv
