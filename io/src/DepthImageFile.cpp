// Depth PNG reading and writing through OpenCV's imgcodecs.
#include "hv/io/DepthImageFile.h"

#include "PngWriter.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

namespace hv {
namespace {

struct PngHeader {
  int width = 0, height = 0, bitDepth = 0, colourType = 0;
};

std::uint32_t bigEndian32(const unsigned char* b) {
  return (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | b[3];
}

// OpenCV allocates the whole image from the size in the header before it decodes a row, so the header is
// read and checked here first: a damaged or hostile size is refused before memory is taken.
PngHeader readPngHeader(const std::string& path) {
  if (!FileSystem::exists(path)) throw Error(path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": missing or unreadable");
  // The 8-byte signature, then the IHDR chunk: length, type, width, height, bit depth, colour type, ...
  unsigned char b[26];
  in.read(reinterpret_cast<char*>(b), sizeof b);
  const std::streamsize got = in.gcount();
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (got < 8 || std::memcmp(b, kSignature, sizeof kSignature) != 0) throw Error(path + ": not a PNG image");
  if (got < static_cast<std::streamsize>(sizeof b)) {
    throw Error(path + ": truncated (" + std::to_string(got) + " bytes, shorter than a PNG header)");
  }
  if (bigEndian32(b + 8) != 13 || std::memcmp(b + 12, "IHDR", 4) != 0)
    throw Error(path + ": not a PNG image (its first chunk is not IHDR)");
  const std::uint32_t width = bigEndian32(b + 16), height = bigEndian32(b + 20);
  if (width == 0 || height == 0 || width > DepthImageFile::kMaxSide || height > DepthImageFile::kMaxSide) {
    throw Error(path + ": claims " + std::to_string(width) + "x" + std::to_string(height) +
                " pixels; depth images may be at most " + std::to_string(DepthImageFile::kMaxSide) + "x" +
                std::to_string(DepthImageFile::kMaxSide));
  }
  // Deflate never packs more than 1032 bytes into one, so a file too small for its pixels is damaged.
  const int type = b[25];
  const std::uint64_t channels = type == 2 ? 3 : type == 4 ? 2 : type == 6 ? 4 : 1;
  const std::uint64_t rawBytes = std::uint64_t(height) * ((std::uint64_t(width) * channels * b[24] + 7) / 8);
  const std::uint64_t fileBytes = FileSystem::fileSize(path);
  if (rawBytes > 1032 * fileBytes) {
    throw Error(path + ": claims " + std::to_string(width) + "x" + std::to_string(height) + " pixels, more than its " +
                std::to_string(fileBytes) + " bytes can hold");
  }
  return {static_cast<int>(width), static_cast<int>(height), b[24], b[25]};
}

void checkSize(const std::string& path, int width, int height, const CameraIntrinsics& intrinsics) {
  if (width != intrinsics.width || height != intrinsics.height) {
    throw Error(path + ": is " + std::to_string(width) + "x" + std::to_string(height) + ", the camera expects " +
                std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height));
  }
}

cv::Mat readUnchanged(const std::string& path, const PngHeader& header) {
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot decode image (" + e.what() + ")");
  }
  if (image.empty()) throw Error(path + ": not a readable image (truncated or corrupt?)");
  if (image.cols != header.width || image.rows != header.height)
    throw Error(path + ": decodes to another size than its header's");
  return image;
}

}  // namespace

DepthFrame DepthImageFile::read(const std::string& path, const std::optional<CameraIntrinsics>& camera) {
  const PngHeader header = readPngHeader(path);
  const CameraIntrinsics intrinsics = camera ? *camera : cameraForSize(header.width, header.height);
  constexpr int kGrey = 0, kPalette = 3;
  if (header.colourType == kPalette) throw Error(path + ": is a palette image, a depth image has one grey channel");
  if (header.colourType != kGrey) {
    const int channels = header.colourType == 2 ? 3 : header.colourType == 4 ? 2 : 4;
    throw Error(path + ": has " + std::to_string(channels) + " channels, a depth image has one");
  }
  if (header.bitDepth != 16) throw Error(path + ": is not a 16-bit image (depth must be 16-bit millimetres)");
  checkSize(path, header.width, header.height, intrinsics);
  const cv::Mat image = readUnchanged(path, header);
  if (image.channels() != 1 || image.depth() != CV_16U) throw Error(path + ": does not decode to 16-bit grey");
  DepthFrame frame;
  frame.name = FileSystem::fileName(path);
  frame.intrinsics = intrinsics;
  frame.depthMm.resize(static_cast<size_t>(image.cols) * image.rows);
  for (int v = 0; v < image.rows; ++v) {
    const auto* row = image.ptr<std::uint16_t>(v);
    for (int u = 0; u < image.cols; ++u) frame.depthMm[static_cast<size_t>(v) * image.cols + u] = row[u];
  }
  return frame;
}

DepthFrame DepthImageFile::readPackedRgb(const std::string& path, const CameraIntrinsics& intrinsics) {
  const PngHeader header = readPngHeader(path);
  constexpr int kRgb = 2;
  auto notPacked = [&] {
    return Error(path + ": NYU depth images are 8-bit RGB with depth = (G << 8) | B; this one is not");
  };
  if (header.colourType != kRgb || header.bitDepth != 8) throw notPacked();
  checkSize(path, header.width, header.height, intrinsics);
  const cv::Mat image = readUnchanged(path, header);
  if (image.channels() != 3 || image.depth() != CV_8U) throw notPacked();
  DepthFrame frame;
  frame.name = FileSystem::fileName(path);
  frame.intrinsics = intrinsics;
  frame.depthMm.resize(static_cast<size_t>(image.cols) * image.rows);
  for (int v = 0; v < image.rows; ++v) {
    const auto* row = image.ptr<cv::Vec3b>(v);  // OpenCV's order: B, G, R
    for (int u = 0; u < image.cols; ++u) {
      frame.depthMm[static_cast<size_t>(v) * image.cols + u] = static_cast<float>((row[u][1] << 8) | row[u][0]);
    }
  }
  return frame;
}

void DepthImageFile::write(const std::string& path, const DepthFrame& frame) {
  frame.validate();
  cv::Mat image(frame.height(), frame.width(), CV_16UC1);
  for (int v = 0; v < frame.height(); ++v) {
    auto* row = image.ptr<std::uint16_t>(v);
    for (int u = 0; u < frame.width(); ++u) {
      row[u] = static_cast<std::uint16_t>(std::min(65535.0f, std::nearbyint(frame.at(u, v))));
    }
  }
  io::writePngAtomically(path, image);
}

}  // namespace hv
