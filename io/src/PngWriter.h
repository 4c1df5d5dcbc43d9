// Internal to hv_io: one atomic PNG write for every image writer.
#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

namespace hv::io {

// Writes `image` as PNG to a temporary file beside `path`, then renames it over `path`; hv::Error on failure.
void writePngAtomically(const std::string& path, const cv::Mat& image);

}  // namespace hv::io
