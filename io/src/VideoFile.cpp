// OpenCV's VideoWriter behind HandView's error handling and atomic-rename convention.
#include "hv/io/VideoFile.h"

#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace hv {

struct VideoFile::Impl {
  cv::VideoWriter writer;
};

VideoFile::VideoFile(const std::string& path, int width, int height, double framesPerSecond)
    : impl_(std::make_unique<Impl>()), path_(path), width_(width), height_(height) {
  const std::string ext = FileSystem::extension(path);
  int codec = 0;
  if (ext == ".avi")
    codec = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  else if (ext == ".mp4")
    codec = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  else
    throw Error(path + ": unknown video format '" + ext + "' (use .avi or .mp4)");
  if (width <= 0 || height <= 0 || framesPerSecond <= 0) throw Error(path + ": a video needs a size and a frame rate");
  temporary_ = AtomicFile::temporaryPath(path, ".part" + ext);  // the encoder picks its container from the name
  impl_->writer.open(temporary_, cv::CAP_FFMPEG, codec, framesPerSecond, cv::Size(width, height));
  if (!impl_->writer.isOpened()) {
    std::remove(temporary_.c_str());
    throw Error(path + ": no video encoder could be opened for it");
  }
}

VideoFile::~VideoFile() {
  if (impl_->writer.isOpened()) {
    impl_->writer.release();
    std::remove(temporary_.c_str());
  }
}

void VideoFile::add(const std::uint8_t* pixels, int strideBytes) {
  const cv::Mat bgra(height_, width_, CV_8UC4, const_cast<std::uint8_t*>(pixels), static_cast<size_t>(strideBytes));
  cv::Mat bgr;
  cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);  // RGB32 words are B, G, R, A bytes on little-endian machines
  impl_->writer.write(bgr);
  ++frames_;
}

void VideoFile::close() {
  if (frames_ == 0) throw Error(path_ + ": a video needs at least one frame");
  impl_->writer.release();
  AtomicFile::commit(temporary_, path_);
}

int VideoFile::frameCount(const std::string& path) {
  cv::VideoCapture capture(path);
  if (!capture.isOpened()) throw Error(path + ": not a video OpenCV can read");
  int frames = 0;
  cv::Mat image;
  while (capture.read(image)) ++frames;
  return frames;
}

}  // namespace hv
