// Azure Kinect .mkv recordings: libavformat reads the tracks' codecs, the tags and the calibration
// attachment; a walk over the Matroska element headers finds every depth block without reading the images,
// so that a frame is one read at a known offset.
#include "hv/io/AzureKinectRecording.h"

#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/Json.h"
#include "hv/core/Log.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
#include <libavutil/log.h>
}

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <fstream>
#include <limits>
#include <mutex>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace hv {

namespace {

constexpr std::uint32_t kFourccB16g = MKTAG('b', '1', '6', 'g');

// Matroska element IDs (with their length marker, as the specification writes them).
constexpr std::uint32_t kEbmlHeader = 0x1A45DFA3, kSegment = 0x18538067, kInfo = 0x1549A966, kTimecodeScale = 0x2AD7B1,
                        kTracks = 0x1654AE6B, kTrackEntry = 0xAE, kTrackNumber = 0xD7, kTrackName = 0x536E,
                        kCluster = 0x1F43B675, kClusterTimecode = 0xE7, kSimpleBlock = 0xA3, kBlockGroup = 0xA0,
                        kBlock = 0xA1;
bool isTopLevel(std::uint32_t id) {
  switch (id) {
    case kCluster:
    case 0x1C53BB6B:  // Cues
    case 0x1254C367:  // Tags
    case 0x1941A469:  // Attachments
    case 0x1043A770:  // Chapters
    case 0x114D9B74:  // SeekHead
    case kInfo:
    case kTracks:
      return true;
    default:
      return false;
  }
}

// The depth modes' image sizes and how the SDK maps the 1024 x 1024 calibration onto them
// (transformation_get_mode_specific_depth_camera_calibration): scaled to the binned size, then cropped.
struct DepthMode {
  const char* name;
  int width, height;
  int binned, cropX, cropY;
};
constexpr std::array<DepthMode, 4> kDepthModes = {{
    {"NFOV_2X2BINNED", 320, 288, 512, 96, 90},
    {"NFOV_UNBINNED", 640, 576, 1024, 192, 180},
    {"WFOV_2X2BINNED", 512, 512, 512, 0, 0},
    {"WFOV_UNBINNED", 1024, 1024, 1024, 0, 0},
}};

// Times past this (some 31 years) are damage, and keep every sum of two times within 64 bits.
constexpr std::int64_t kLatestNs = 1000000000000000000;

struct DepthBlock {
  std::uint64_t offset = 0;  // of the image in the file
  std::uint64_t bytes = 0;
  std::int64_t timestampNs = 0;  // from the start of the recording
};

class PosixFile {
 public:
  explicit PosixFile(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw Error(path + ": cannot be opened");
    struct stat st {};
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
      ::close(fd_);
      throw Error(path + ": not a readable file");
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
  }
  ~PosixFile() { ::close(fd_); }
  PosixFile(const PosixFile&) = delete;
  PosixFile& operator=(const PosixFile&) = delete;
  std::uint64_t size() const { return size_; }
  // Up to `bytes` from `offset`; pread keeps no file position, so threads may read at once.
  size_t read(std::uint64_t offset, void* data, size_t bytes) const {
    size_t done = 0;
    while (done < bytes) {
      const ssize_t n = ::pread(fd_, static_cast<char*>(data) + done, bytes - done, static_cast<off_t>(offset + done));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      done += static_cast<size_t>(n);
    }
    return done;
  }

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

// One element header: where its data starts and ends (`end` is the parent's end for an unknown size).
struct Element {
  std::uint32_t id = 0;
  std::uint64_t dataStart = 0, end = 0;
  bool unknownSize = false;
};

// The element headers of the file, read a few bytes at a time; every problem is an hv::Error naming it.
class MatroskaWalk {
 public:
  MatroskaWalk(const PosixFile& file, const std::string& path) : file_(file), path_(path) {}

  Element header(std::uint64_t at, std::uint64_t parentEnd) const {
    unsigned char b[12] = {};
    const size_t got = file_.read(at, b, sizeof b);
    Element e;
    const int idBytes = vintLength(got ? b[0] : 0);
    if (idBytes == 0 || idBytes > 4 || static_cast<size_t>(idBytes) >= got) truncatedOrDamaged(at, parentEnd);
    for (int i = 0; i < idBytes; ++i) e.id = (e.id << 8) | b[i];
    const int sizeBytes = vintLength(b[idBytes]);
    if (sizeBytes == 0 || static_cast<size_t>(idBytes + sizeBytes) > got) truncatedOrDamaged(at, parentEnd);
    std::uint64_t size = b[idBytes] & (0xFFu >> sizeBytes);
    bool allOnes = size == (0xFFu >> sizeBytes);
    for (int i = 1; i < sizeBytes; ++i) {
      size = (size << 8) | b[idBytes + i];
      allOnes = allOnes && b[idBytes + i] == 0xFF;
    }
    e.dataStart = at + idBytes + sizeBytes;
    e.unknownSize = allOnes;
    if (e.unknownSize) {
      e.end = parentEnd;
    } else {
      if (size > file_.size() - e.dataStart)
        throw Error(path_ + ": truncated (an element ends past the end of the file)");
      if (e.dataStart + size > parentEnd) throw Error(path_ + ": damaged (an element ends past the one holding it)");
      e.end = e.dataStart + size;
    }
    return e;
  }

  std::uint64_t unsignedValue(const Element& e) const {
    const std::uint64_t bytes = e.end - e.dataStart;
    if (bytes > 8) throw Error(path_ + ": damaged (an integer of " + std::to_string(bytes) + " bytes)");
    unsigned char b[8] = {};
    if (file_.read(e.dataStart, b, bytes) != bytes) throw Error(path_ + ": truncated");
    std::uint64_t v = 0;
    for (std::uint64_t i = 0; i < bytes; ++i) v = (v << 8) | b[i];
    return v;
  }

  std::string stringValue(const Element& e) const {
    const std::uint64_t bytes = e.end - e.dataStart;
    if (bytes > 4096) return {};
    std::string s(bytes, '\0');
    if (file_.read(e.dataStart, s.data(), bytes) != bytes) throw Error(path_ + ": truncated");
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }

  const PosixFile& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  static int vintLength(unsigned char first) {
    for (int n = 1; n <= 8; ++n)
      if (first & (0x80u >> (n - 1))) return n;
    return 0;
  }
  [[noreturn]] void truncatedOrDamaged(std::uint64_t at, std::uint64_t parentEnd) const {
    if (at + 12 > file_.size() || parentEnd > file_.size())
      throw Error(path_ + ": truncated (it ends inside an element)");
    throw Error(path_ + ": damaged (an element header at byte " + std::to_string(at) + " is malformed)");
  }
  const PosixFile& file_;
  std::string path_;
};

// Every block of track `trackName`'s track, in file order, with the file's timecode scale.
struct TrackBlocks {
  std::vector<DepthBlock> blocks;
  bool trackFound = false;
};

TrackBlocks findBlocks(const MatroskaWalk& walk, const std::string& trackName) {
  const std::string& path = walk.path();
  const std::uint64_t fileSize = walk.file().size();
  const Element head = walk.header(0, fileSize);
  if (head.id != kEbmlHeader) throw Error(path + ": not a Matroska file");
  const Element segment = walk.header(head.end, fileSize);
  if (segment.id != kSegment) throw Error(path + ": not a Matroska file (no segment)");

  TrackBlocks result;
  std::uint64_t timecodeScaleNs = 1000000;
  std::uint64_t trackNumber = 0;
  bool tracksSeen = false;
  auto addBlock = [&](const Element& block, std::int64_t clusterTimecode) {
    unsigned char b[12] = {};
    const size_t got =
        walk.file().read(block.dataStart, b, std::min<std::uint64_t>(sizeof b, block.end - block.dataStart));
    int n = 0;
    for (int i = 1; i <= 8 && !n; ++i)
      if (b[0] & (0x80u >> (i - 1))) n = i;
    if (n == 0 || static_cast<size_t>(n + 3) > got) throw Error(path + ": damaged (a block header is malformed)");
    std::uint64_t track = b[0] & (0xFFu >> n);
    for (int i = 1; i < n; ++i) track = (track << 8) | b[i];
    if (track != trackNumber) return;
    const auto relative = static_cast<std::int16_t>((b[n] << 8) | b[n + 1]);
    if ((b[n + 2] & 0x06) != 0) throw Error(path + ": the " + trackName + " track's blocks are laced (unsupported)");
    DepthBlock d;
    d.offset = block.dataStart + n + 3;
    d.bytes = block.end - d.offset;
    const std::int64_t ticks = clusterTimecode + relative;
    if (ticks < 0 || __builtin_mul_overflow(ticks, static_cast<std::int64_t>(timecodeScaleNs), &d.timestampNs) ||
        d.timestampNs > kLatestNs)
      throw Error(path + ": damaged (a block's time is out of range)");
    result.blocks.push_back(d);
  };

  std::uint64_t at = segment.dataStart;
  while (at < segment.end) {
    const Element e = walk.header(at, segment.end);
    if (e.unknownSize && e.id != kCluster) throw Error(path + ": unfinished (an element of unknown size)");
    if (e.id == kInfo) {
      for (std::uint64_t c = e.dataStart; c < e.end;) {
        const Element child = walk.header(c, e.end);
        if (child.id == kTimecodeScale) timecodeScaleNs = walk.unsignedValue(child);
        c = child.end;
      }
      if (timecodeScaleNs == 0 || timecodeScaleNs > 1000000000) throw Error(path + ": damaged (timecode scale)");
    } else if (e.id == kTracks) {
      tracksSeen = true;
      for (std::uint64_t t = e.dataStart; t < e.end;) {
        const Element entry = walk.header(t, e.end);
        if (entry.id == kTrackEntry) {
          std::uint64_t number = 0;
          std::string name;
          for (std::uint64_t c = entry.dataStart; c < entry.end;) {
            const Element child = walk.header(c, entry.end);
            if (child.id == kTrackNumber) number = walk.unsignedValue(child);
            if (child.id == kTrackName) name = walk.stringValue(child);
            c = child.end;
          }
          if (name == trackName && !result.trackFound) {
            result.trackFound = true;
            trackNumber = number;
          }
        }
        t = entry.end;
      }
      if (!result.trackFound) return result;
    } else if (e.id == kCluster) {
      if (!tracksSeen) throw Error(path + ": damaged (frames before the track list)");
      std::int64_t clusterTimecode = 0;
      std::uint64_t c = e.dataStart;
      while (c < e.end) {
        const Element child = walk.header(c, e.end);
        if (e.unknownSize && isTopLevel(child.id)) break;  // an unknown-size cluster ends where the next begins
        if (child.unknownSize) throw Error(path + ": damaged (a block of unknown size)");
        if (child.id == kClusterTimecode) {
          const std::uint64_t timecode = walk.unsignedValue(child);
          if (timecode > static_cast<std::uint64_t>(kLatestNs)) throw Error(path + ": damaged (a cluster's time)");
          clusterTimecode = static_cast<std::int64_t>(timecode);
        } else if (child.id == kSimpleBlock) {
          addBlock(child, clusterTimecode);
        } else if (child.id == kBlockGroup) {
          for (std::uint64_t g = child.dataStart; g < child.end;) {
            const Element inner = walk.header(g, child.end);
            if (inner.id == kBlock) addBlock(inner, clusterTimecode);
            g = inner.end;
          }
        }
        c = child.end;
      }
      at = c;
      continue;
    }
    at = e.end;
  }
  return result;
}

std::string metadata(const AVDictionary* dictionary, const char* key) {
  const AVDictionaryEntry* entry = av_dict_get(dictionary, key, nullptr, 0);
  return entry ? std::string(entry->value) : std::string();
}

std::string fourccText(std::uint32_t tag) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((tag >> (8 * i)) & 0xFF);
    s += (c >= 32 && c < 127) ? c : '?';
  }
  return s;
}

struct DepthCalibration {
  double cx = 0, cy = 0, fx = 0, fy = 0;     // unitized, 0-cornered, of the 1024 x 1024 sensor
  std::array<double, 8> openCvDistortion{};  // k1 k2 p1 p2 k3 k4 k5 k6
  double metricRadius = 0;
};

DepthCalibration parseCalibration(const std::string& text, const std::string& path) {
  const std::string what = path + ": calibration.json";
  const Json json = parseJson(text, what);
  return readJson(what, [&] {
    const Json& cameras = json.at("CalibrationInformation").at("Cameras");
    if (!cameras.is_array()) throw Error(what + ": Cameras is not a list");
    for (const Json& camera : cameras) {
      if (!camera.is_object() || jsonField<std::string>(camera, "Location", "") != "CALIBRATION_CameraLocationD0")
        continue;
      const Json& intrinsics = camera.at("Intrinsics");
      const std::string model = jsonField<std::string>(intrinsics, "ModelType");
      if (model != "CALIBRATION_LensDistortionModelBrownConrady")
        throw Error(what + ": the depth camera's lens model is " + model + ", not Brown-Conrady");
      const std::vector<double> p = jsonField<std::vector<double>>(intrinsics, "ModelParameters");
      if (p.size() < 14)
        throw Error(what + ": the depth camera has " + std::to_string(p.size()) + " lens parameters, not 14");
      for (double v : p)
        if (!std::isfinite(v)) throw Error(what + ": a lens parameter is not finite");
      if (jsonField<int>(camera, "SensorWidth") != 1024 || jsonField<int>(camera, "SensorHeight") != 1024)
        throw Error(what + ": the depth sensor is not 1024 x 1024");
      DepthCalibration c;
      // ModelParameters: cx cy fx fy k1 k2 k3 k4 k5 k6 codx cody p2 p1.
      c.cx = p[0], c.cy = p[1], c.fx = p[2], c.fy = p[3];
      c.openCvDistortion = {p[4], p[5], p[13], p[12], p[6], p[7], p[8], p[9]};
      if (!(c.fx > 0) || !(c.fy > 0)) throw Error(what + ": the depth camera's focal length is not positive");
      // The SDK takes a radius this small as a failed estimate and uses 1.7 (about 120 degrees) instead.
      c.metricRadius = jsonField<double>(camera, "MetricRadius", 0.0);
      if (!(c.metricRadius > 0.0001)) c.metricRadius = 1.7;
      return c;
    }
    throw Error(what + ": holds no depth camera (CALIBRATION_CameraLocationD0)");
  });
}

// libavformat's warnings about a damaged file go where the libraries' messages go (hv::Log), not to
// stderr; the process has one log callback, so OpenCV's video export reports there too.
void forwardLibavLog(void* context, int level, const char* format, va_list arguments) {
  if (level > AV_LOG_WARNING || level > av_log_get_level()) return;
  char line[1024];
  int prefix = 1;
  av_log_format_line2(context, level, format, arguments, line, sizeof line, &prefix);
  std::string message(line);
  while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
  if (!message.empty()) Log::warning(message);
}

struct FormatContext {
  AVFormatContext* context = nullptr;
  ~FormatContext() { avformat_close_input(&context); }
};

}  // namespace

struct AzureKinectRecording::Impl {
  std::string path;
  std::unique_ptr<PosixFile> file;
  std::vector<DepthBlock> blocks;
  std::int64_t startOffsetNs = 0;
  std::string depthMode;
  CameraIntrinsics camera;
  cv::Mat undistortMap;  // CV_16SC2: for each undistorted pixel, the recorded pixel it shows
};

AzureKinectRecording::AzureKinectRecording(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.path = path;
  d.file = std::make_unique<PosixFile>(path);

  static std::once_flag logToHv;
  std::call_once(logToHv, [] { av_log_set_callback(forwardLibavLog); });
  FormatContext format;
  if (avformat_open_input(&format.context, path.c_str(), av_find_input_format("matroska"), nullptr) < 0)
    throw Error(path + ": not a Matroska file libavformat can read");
  const AVStream* depth = nullptr;
  const AVStream* calibration = nullptr;
  for (unsigned i = 0; i < format.context->nb_streams; ++i) {
    const AVStream* s = format.context->streams[i];
    if (s->codecpar->codec_type == AVMEDIA_TYPE_VIDEO && metadata(s->metadata, "title") == "DEPTH" && !depth) depth = s;
    if (s->codecpar->codec_type == AVMEDIA_TYPE_ATTACHMENT && (!metadata(s->metadata, "K4A_CALIBRATION_FILE").empty() ||
                                                               metadata(s->metadata, "filename") == "calibration.json"))
      calibration = s;
  }
  if (!depth) throw Error(path + ": holds no DEPTH track (an Azure Kinect recording made with depth off?)");
  const AVCodecParameters& codec = *depth->codecpar;
  if (codec.codec_id != AV_CODEC_ID_RAWVIDEO || codec.codec_tag != kFourccB16g) {
    throw Error(path + ": the DEPTH track is " + std::string(avcodec_get_name(codec.codec_id)) + " '" +
                fourccText(codec.codec_tag) + "', not b16g (16-bit big-endian depth)");
  }
  std::string mode = metadata(depth->metadata, "K4A_DEPTH_MODE");
  if (mode.empty()) mode = metadata(format.context->metadata, "K4A_DEPTH_MODE");
  const DepthMode* depthMode = nullptr;
  for (const DepthMode& m : kDepthModes) {
    if (m.width == codec.width && m.height == codec.height && (mode.empty() || mode == m.name)) depthMode = &m;
  }
  if (mode == "PASSIVE_IR") throw Error(path + ": recorded in PASSIVE_IR mode, which measures no depth");
  if (!depthMode) {
    throw Error(path + ": the DEPTH track is " + std::to_string(codec.width) + "x" + std::to_string(codec.height) +
                (mode.empty() ? std::string() : " in mode " + mode) + ", which is no Azure Kinect depth mode");
  }
  d.depthMode = depthMode->name;
  const std::string offset = metadata(format.context->metadata, "K4A_START_OFFSET_NS");
  if (!offset.empty()) {
    try {
      size_t used = 0;
      d.startOffsetNs = std::stoll(offset, &used);
      if (used != offset.size() || d.startOffsetNs < 0 || d.startOffsetNs > kLatestNs)
        throw std::invalid_argument(offset);
    } catch (const std::exception&) {
      throw Error(path + ": K4A_START_OFFSET_NS is not a number of nanoseconds: " + offset);
    }
  }
  if (!calibration) throw Error(path + ": holds no calibration.json attachment (the depth camera's intrinsics)");
  if (!calibration->codecpar->extradata || calibration->codecpar->extradata_size <= 0)
    throw Error(path + ": the calibration.json attachment is empty");
  const DepthCalibration cal =
      parseCalibration(std::string(reinterpret_cast<const char*>(calibration->codecpar->extradata),
                                   static_cast<size_t>(calibration->codecpar->extradata_size)),
                       path);

  // Pixelized and 0-centred, as transformation_get_mode_specific_camera_calibration gives them.
  d.camera.width = depthMode->width;
  d.camera.height = depthMode->height;
  d.camera.fx = cal.fx * depthMode->binned;
  d.camera.fy = cal.fy * depthMode->binned;
  d.camera.u0 = cal.cx * depthMode->binned - depthMode->cropX - 0.5;
  d.camera.v0 = cal.cy * depthMode->binned - depthMode->cropY - 0.5;

  const cv::Matx33d K(d.camera.fx, 0, d.camera.u0, 0, d.camera.fy, d.camera.v0, 0, 0, 1);
  const cv::Mat distortion(cal.openCvDistortion.size(), 1, CV_64F, const_cast<double*>(cal.openCvDistortion.data()));
  cv::Mat mapX, mapY;
  cv::initUndistortRectifyMap(K, distortion, cv::Mat(), K, cv::Size(d.camera.width, d.camera.height), CV_32FC1, mapX,
                              mapY);
  // Beyond the calibrated radius the model folds back on itself: those pixels stay without depth.
  const double r2Max = cal.metricRadius * cal.metricRadius;
  for (int v = 0; v < mapX.rows; ++v) {
    for (int u = 0; u < mapX.cols; ++u) {
      const double x = (u - d.camera.u0) / d.camera.fx, y = (v - d.camera.v0) / d.camera.fy;
      if (x * x + y * y > r2Max) mapX.at<float>(v, u) = mapY.at<float>(v, u) = -1;
    }
  }
  cv::Mat unused;
  cv::convertMaps(mapX, mapY, d.undistortMap, unused, CV_16SC2, true);

  const MatroskaWalk walk(*d.file, path);
  TrackBlocks found = findBlocks(walk, "DEPTH");
  if (!found.trackFound) throw Error(path + ": holds no DEPTH track");
  if (found.blocks.empty()) throw Error(path + ": the DEPTH track holds no frames");
  if (found.blocks.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
    throw Error(path + ": too many frames");
  const std::uint64_t imageBytes = static_cast<std::uint64_t>(d.camera.width) * d.camera.height * 2;
  for (size_t i = 0; i < found.blocks.size(); ++i) {
    if (found.blocks[i].bytes != imageBytes) {
      throw Error(path + ": depth frame " + std::to_string(i) + " holds " + std::to_string(found.blocks[i].bytes) +
                  " bytes, not the " + std::to_string(imageBytes) + " of a " + std::to_string(d.camera.width) + "x" +
                  std::to_string(d.camera.height) + " b16g image");
    }
  }
  d.blocks = std::move(found.blocks);
}

AzureKinectRecording::~AzureKinectRecording() = default;

bool AzureKinectRecording::looksLikeAzureKinect(const std::string& path) {
  if (!FileSystem::isFile(path)) return false;
  std::string extension = FileSystem::extension(path);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".mkv") return true;
  // A Matroska file under another name: its EBML magic.
  char magic[4] = {};
  std::ifstream(path, std::ios::binary).read(magic, 4);
  return std::string(magic, 4) == std::string("\x1A\x45\xDF\xA3", 4);
}

std::string AzureKinectRecording::name() const { return FileSystem::fileName(impl_->path); }
int AzureKinectRecording::frameCount() const { return static_cast<int>(impl_->blocks.size()); }
CameraIntrinsics AzureKinectRecording::intrinsics() const { return impl_->camera; }

std::int64_t AzureKinectRecording::timestampUs(int index) const {
  if (index < 0 || index >= frameCount()) throw Error(impl_->path + ": no frame " + std::to_string(index));
  return (impl_->blocks[index].timestampNs + impl_->startOffsetNs) / 1000;
}

std::string AzureKinectRecording::streamDescription() const {
  return "DEPTH track, " + impl_->depthMode + " " + std::to_string(impl_->camera.width) + "x" +
         std::to_string(impl_->camera.height) + ", b16g, Brown-Conrady lens undistorted";
}

DepthFrame AzureKinectRecording::frame(int index) const {
  const Impl& d = *impl_;
  if (index < 0 || index >= frameCount()) {
    throw Error(d.path + ": no frame " + std::to_string(index) + " (it has " + std::to_string(frameCount()) + ")");
  }
  const DepthBlock& block = d.blocks[index];
  cv::Mat recorded(d.camera.height, d.camera.width, CV_16UC1);
  if (d.file->read(block.offset, recorded.data, block.bytes) != block.bytes)
    throw Error(d.path + ": truncated at depth frame " + std::to_string(index));
  for (int v = 0; v < recorded.rows; ++v) {
    auto* row = recorded.ptr<std::uint16_t>(v);
    for (int u = 0; u < recorded.cols; ++u) {
      const auto* bytes = reinterpret_cast<const unsigned char*>(row + u);
      row[u] = static_cast<std::uint16_t>((bytes[0] << 8) | bytes[1]);
    }
  }
  cv::Mat undistorted;
  cv::remap(recorded, undistorted, d.undistortMap, cv::Mat(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
  DepthFrame frame;
  frame.name = name() + " frame " + std::to_string(index);
  frame.intrinsics = d.camera;
  frame.depthMm.resize(static_cast<size_t>(d.camera.width) * d.camera.height);
  for (int v = 0; v < undistorted.rows; ++v) {
    const auto* row = undistorted.ptr<std::uint16_t>(v);
    for (int u = 0; u < undistorted.cols; ++u) frame.depthMm[static_cast<size_t>(v) * d.camera.width + u] = row[u];
  }
  return frame;
}

}  // namespace hv
