// Writes Matroska files in the Azure Kinect recorder's layout with libavformat, for the reader's tests, its
// benchmark and its fuzz seeds: a DEPTH track of b16g images (V_MS/VFW/FOURCC), the K4A_* tags and the
// calibration.json attachment. libavformat's muxer keeps millisecond timecodes (the recorder's are in
// microseconds), so timestamps round trip to the millisecond.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hv::test {

// The depth camera's entry as the recorder attaches it: unitized, 0-cornered parameters of the
// 1024 x 1024 sensor, in the order cx cy fx fy k1..k6 codx cody p2 p1.
struct AzureKinectLens {
  double cx = 0.5, cy = 0.5, fx = 0.49, fy = 0.49;
  std::array<double, 6> k{};
  double p1 = 0, p2 = 0;
  double metricRadius = 1.74;
  std::string model = "CALIBRATION_LensDistortionModelBrownConrady";
  std::string location = "CALIBRATION_CameraLocationD0";
};

inline std::string azureKinectCalibrationJson(const AzureKinectLens& lens) {
  std::ostringstream s;
  s.precision(17);
  s << R"({"CalibrationInformation":{"Cameras":[{"Intrinsics":{"ModelParameterCount":14,"ModelParameters":[)" << lens.cx
    << "," << lens.cy << "," << lens.fx << "," << lens.fy;
  for (double k : lens.k) s << "," << k;
  s << ",0,0," << lens.p2 << "," << lens.p1 << R"(],"ModelType":")" << lens.model << R"("},"Location":")"
    << lens.location << R"(","Purpose":"CALIBRATION_CameraPurposeDepth","MetricRadius":)" << lens.metricRadius
    << R"(,"Rt":{"Rotation":[1,0,0,0,1,0,0,0,1],"Translation":[0,0,0]},"SensorHeight":1024,"SensorWidth":1024},)"
    << R"({"Intrinsics":{"ModelParameterCount":14,"ModelParameters":[0.5,0.5,0.47,0.63,0,0,0,0,0,0,0,0,0,0],)"
    << R"("ModelType":"CALIBRATION_LensDistortionModelBrownConrady"},"Location":"CALIBRATION_CameraLocationPV0",)"
    << R"("Purpose":"CALIBRATION_CameraPurposePhotoVideo","MetricRadius":0,"SensorHeight":3072,"SensorWidth":4096}]}})";
  return s.str();
}

struct AzureKinectTestFile {
  int width = 640, height = 576;
  std::string depthMode = "NFOV_UNBINNED";
  std::string depthTrackName = "DEPTH";
  std::uint32_t depthFourcc = MKTAG('b', '1', '6', 'g');
  bool colourTrack = false;  // a COLOR track of BGRA images before the depth, as the recorder writes
  std::optional<std::string> calibrationJson = azureKinectCalibrationJson(AzureKinectLens{});
  std::int64_t startOffsetNs = 200011000;
  std::int64_t frameIntervalUs = 33333;

  // Frame i's depth (width * height, mm) from `depthOfFrame(i)`.
  void write(const std::string& path, int frames,
             const std::function<std::vector<std::uint16_t>(int)>& depthOfFrame) const {
    AVFormatContext* out = nullptr;
    if (avformat_alloc_output_context2(&out, nullptr, "matroska", path.c_str()) < 0) fail(path, "no matroska muxer");
    // b16g is no tag of libavformat's tables: keep it anyway, as the recorder does.
    out->strict_std_compliance = FF_COMPLIANCE_UNOFFICIAL;
    av_dict_set(&out->metadata, "title", "Azure Kinect", 0);
    av_dict_set(&out->metadata, "K4A_START_OFFSET_NS", std::to_string(startOffsetNs).c_str(), 0);
    av_dict_set(&out->metadata, "K4A_DEPTH_DELAY_NS", "0", 0);
    AVStream* colour = nullptr;
    if (colourTrack) {
      colour = videoStream(out, MKTAG('B', 'G', 'R', 'A'), 64, 36, "COLOR");
      av_dict_set(&colour->metadata, "K4A_COLOR_MODE", "BGRA_720P", 0);
    }
    AVStream* depth = videoStream(out, depthFourcc, width, height, depthTrackName);
    av_dict_set(&depth->metadata, ("K4A_" + depthTrackName + "_TRACK").c_str(), "714354825252198240", 0);
    av_dict_set(&depth->metadata, "K4A_DEPTH_MODE", depthMode.c_str(), 0);
    if (calibrationJson) {
      AVStream* attachment = avformat_new_stream(out, nullptr);
      attachment->codecpar->codec_type = AVMEDIA_TYPE_ATTACHMENT;
      attachment->codecpar->codec_id = AV_CODEC_ID_TEXT;
      attachment->codecpar->extradata =
          static_cast<std::uint8_t*>(av_mallocz(calibrationJson->size() + AV_INPUT_BUFFER_PADDING_SIZE));
      std::memcpy(attachment->codecpar->extradata, calibrationJson->data(), calibrationJson->size());
      attachment->codecpar->extradata_size = static_cast<int>(calibrationJson->size());
      av_dict_set(&attachment->metadata, "filename", "calibration.json", 0);
      av_dict_set(&attachment->metadata, "mimetype", "application/octet-stream", 0);
      av_dict_set(&attachment->metadata, "K4A_CALIBRATION_FILE", "calibration.json", 0);
    }
    if (avio_open(&out->pb, path.c_str(), AVIO_FLAG_WRITE) < 0) fail(path, "cannot be written");
    AVDictionary* options = nullptr;
    av_dict_set(&options, "allow_raw_vfw", "1", 0);
    const int header = avformat_write_header(out, &options);
    av_dict_free(&options);
    if (header < 0) fail(path, "header not written");
    const AVRational microseconds{1, 1000000};
    for (int i = 0; i < frames; ++i) {
      const std::int64_t timeUs = i * frameIntervalUs;
      if (colour) {
        std::vector<std::uint8_t> bgra(64 * 36 * 4, static_cast<std::uint8_t>(i));
        writePacket(out, colour, bgra, timeUs, microseconds, path);
      }
      const std::vector<std::uint16_t> mm = depthOfFrame(i);
      if (mm.size() != static_cast<size_t>(width) * height) fail(path, "a frame of the wrong size");
      std::vector<std::uint8_t> bigEndian(mm.size() * 2);
      for (size_t k = 0; k < mm.size(); ++k) {
        bigEndian[2 * k] = static_cast<std::uint8_t>(mm[k] >> 8);
        bigEndian[2 * k + 1] = static_cast<std::uint8_t>(mm[k] & 0xFF);
      }
      writePacket(out, depth, bigEndian, timeUs, microseconds, path);
    }
    av_write_trailer(out);
    avio_closep(&out->pb);
    avformat_free_context(out);
  }

 private:
  static AVStream* videoStream(AVFormatContext* out, std::uint32_t fourcc, int w, int h, const std::string& title) {
    AVStream* s = avformat_new_stream(out, nullptr);
    s->codecpar->codec_type = AVMEDIA_TYPE_VIDEO;
    s->codecpar->codec_id = AV_CODEC_ID_RAWVIDEO;
    s->codecpar->codec_tag = fourcc;
    s->codecpar->width = w;
    s->codecpar->height = h;
    s->time_base = AVRational{1, 1000000};
    av_dict_set(&s->metadata, "title", title.c_str(), 0);
    return s;
  }
  static void writePacket(AVFormatContext* out, AVStream* stream, const std::vector<std::uint8_t>& data,
                          std::int64_t timeUs, AVRational microseconds, const std::string& path) {
    AVPacket* packet = av_packet_alloc();
    if (av_new_packet(packet, static_cast<int>(data.size())) < 0) fail(path, "out of memory");
    std::memcpy(packet->data, data.data(), data.size());
    packet->stream_index = stream->index;
    packet->pts = packet->dts = av_rescale_q(timeUs, microseconds, stream->time_base);
    packet->flags |= AV_PKT_FLAG_KEY;
    const int written = av_interleaved_write_frame(out, packet);
    av_packet_free(&packet);
    if (written < 0) fail(path, "a frame not written");
  }
  [[noreturn]] static void fail(const std::string& path, const std::string& what) {
    throw std::runtime_error(path + ": " + what);
  }
};

}  // namespace hv::test
