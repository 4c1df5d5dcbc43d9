// Azure Kinect recordings (.mkv, as k4arecorder and the Sensor SDK's record API write them): the DEPTH
// track (b16g, 16-bit big-endian millimetres) with the depth camera's intrinsics from the calibration.json
// the recorder attaches, scaled to the recorded depth mode as the SDK does, and its lens distortion removed.
// Colour, IR and IMU tracks are ignored. Read with FFmpeg's libavformat and OpenCV.
#pragma once

#include "hv/io/RecordingSource.h"

#include <cstdint>
#include <memory>
#include <string>

namespace hv {

class AzureKinectRecording : public RecordingSource {
 public:
  // Reads the headers, the calibration and the position of every depth block (not the images). Throws
  // hv::Error naming the file: not Matroska, truncated, no DEPTH track, a DEPTH track that is not b16g or
  // not of a depth mode's size, a missing or unreadable calibration.json, a calibration without the depth
  // camera's Brown-Conrady intrinsics, or a depth block of the wrong size.
  explicit AzureKinectRecording(const std::string& path);
  ~AzureKinectRecording() override;
  AzureKinectRecording(const AzureKinectRecording&) = delete;
  AzureKinectRecording& operator=(const AzureKinectRecording&) = delete;

  static bool looksLikeAzureKinect(const std::string& path);  // a file named *.mkv

  std::string name() const override;
  int frameCount() const override;
  // Reads one block, undistorts it (nearest neighbour: no depth is mixed across an edge) and returns it in
  // millimetres with the pinhole intrinsics(). Safe from several threads.
  DepthFrame frame(int index) const override;
  CameraIntrinsics intrinsics() const override;

  // The frame's device timestamp in microseconds, as the SDK's playback reports it (block time plus the
  // recording's K4A_START_OFFSET_NS).
  std::int64_t timestampUs(int index) const;
  // "DEPTH track, NFOV_UNBINNED 640x576, b16g, Brown-Conrady lens undistorted" for `handview info`.
  std::string streamDescription() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hv
