// Our own strict reader and writer of the safetensors format (8-byte header length, JSON header, raw data).
#pragma once

#include <ATen/core/Tensor.h>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace hv {

class SafetensorsFile {
 public:
  // Reads and checks everything: header bounds, JSON, dtype (F32, F16, BF16, I64), shapes, offsets
  // inside the data and not overlapping. Any problem is an hv::Error naming the file and the tensor.
  static SafetensorsFile read(const std::string& path);

  // Writes tensors in the given order (float tensors as `floatType`: F32, F16 or BF16, except that a tensor
  // with values beyond F16's range stays F32 rather than turn to infinity), each aligned to
  // its element size, the header padded to 8 bytes; atomically (temporary file, then rename).
  static void write(const std::string& path, const std::vector<std::pair<std::string, at::Tensor>>& tensors,
                    const std::map<std::string, std::string>& metadata = {}, at::ScalarType floatType = at::kFloat);

  const std::string& path() const { return path_; }
  const std::map<std::string, at::Tensor>& tensors() const { return tensors_; }
  const std::map<std::string, std::string>& metadata() const { return metadata_; }
  // The named tensor; throws hv::Error naming the file when it is missing.
  const at::Tensor& tensor(const std::string& name) const;

 private:
  std::string path_;
  std::map<std::string, at::Tensor> tensors_;
  std::map<std::string, std::string> metadata_;
};

}  // namespace hv
