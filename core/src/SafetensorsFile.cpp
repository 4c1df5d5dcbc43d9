// safetensors: https://github.com/huggingface/safetensors format, read and written without a dependency.
#include "SafetensorsFile.h"

#include "hv/core/AtomicFile.h"
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/Json.h"

#include <ATen/ATen.h>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace hv {
namespace {

constexpr std::uint64_t kMaxHeaderBytes = 100u << 20;
constexpr size_t kMaxRank = 8;

struct Dtype {
  const char* name;
  at::ScalarType type;
  int bytes;
};
constexpr Dtype kDtypes[] = {
    {"F32", at::kFloat, 4}, {"F16", at::kHalf, 2}, {"BF16", at::kBFloat16, 2}, {"I64", at::kLong, 8}};

const Dtype* dtypeByName(const std::string& name) {
  for (const Dtype& d : kDtypes) {
    if (name == d.name) return &d;
  }
  return nullptr;
}

const Dtype* dtypeByType(at::ScalarType type) {
  for (const Dtype& d : kDtypes) {
    if (type == d.type) return &d;
  }
  return nullptr;
}

}  // namespace

SafetensorsFile SafetensorsFile::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open");
  const std::uint64_t fileSize = FileSystem::fileSize(path);
  if (fileSize < 8) throw Error(path + ": too short for a safetensors file (" + std::to_string(fileSize) + " bytes)");
  unsigned char lengthBytes[8];
  in.read(reinterpret_cast<char*>(lengthBytes), 8);
  std::uint64_t headerBytes = 0;
  for (int i = 7; i >= 0; --i) headerBytes = (headerBytes << 8) | lengthBytes[i];  // little endian
  if (headerBytes > kMaxHeaderBytes || headerBytes > fileSize - 8) {
    throw Error(path + ": header length " + std::to_string(headerBytes) + " runs past the end of the file (" +
                std::to_string(fileSize) + " bytes)");
  }
  std::string header(headerBytes, '\0');
  in.read(header.data(), static_cast<std::streamsize>(headerBytes));
  const Json json = parseJson(header, path + ": header");
  if (!json.is_object()) throw Error(path + ": header must be a JSON object");
  const std::uint64_t dataBytes = fileSize - 8 - headerBytes;

  SafetensorsFile file;
  file.path_ = path;
  struct Span {
    std::uint64_t begin, end;
    std::string name;
  };
  std::vector<Span> spans;
  std::vector<std::pair<std::string, const Json*>> entries;
  for (const auto& [name, entry] : json.items()) {
    if (name == "__metadata__") {
      const Json& metadata = entry;  // C++17 lambdas cannot capture structured bindings (clang refuses)
      file.metadata_ =
          readJson(path + ": __metadata__", [&] { return metadata.get<std::map<std::string, std::string>>(); });
      continue;
    }
    entries.emplace_back(name, &entry);
  }
  std::string data(dataBytes, '\0');
  in.read(data.data(), static_cast<std::streamsize>(dataBytes));
  if (!in) throw Error(path + ": cannot read the tensor data");

  for (const auto& [name, item] : entries) {
    const Json* const entry = item;  // the lambda below captures it: C++17 cannot capture a structured binding
    const std::string who = path + ": tensor '" + name + "'";
    if (!entry->is_object()) throw Error(who + " must be an object");
    for (const auto& [key, value] : entry->items()) {
      if (key != "dtype" && key != "shape" && key != "data_offsets")
        throw Error(who + " has an unknown field '" + key + "'");
    }
    std::string dtypeName;
    std::vector<std::int64_t> shape;
    std::int64_t begin = 0, end = 0;
    readJson(who, [&] {
      dtypeName = jsonField<std::string>(*entry, "dtype");
      const Json& dims = entry->at("shape");
      if (!dims.is_array()) throw Error(who + ": shape must be an array");
      for (const Json& d : dims) shape.push_back(jsonInteger(d));
      const Json& offsets = entry->at("data_offsets");
      if (!offsets.is_array() || offsets.size() != 2) throw Error(who + ": data_offsets must be [begin, end]");
      begin = jsonInteger(offsets[0]);
      end = jsonInteger(offsets[1]);
    });
    const Dtype* dtype = dtypeByName(dtypeName);
    if (!dtype) throw Error(who + " has unsupported dtype " + dtypeName + " (supported: F32, F16, BF16, I64)");
    if (shape.size() > kMaxRank) throw Error(who + " has " + std::to_string(shape.size()) + " dimensions, more than 8");
    // The product is bounded by the data before it is formed: [2^32, 2^32, 2] would wrap to 0 values and
    // pass the size check below, then allocate 2^65 elements.
    for (const std::int64_t n : shape) {
      if (n < 0) throw Error(who + " has a negative dimension");
    }
    std::uint64_t count = std::find(shape.begin(), shape.end(), 0) == shape.end() ? 1 : 0;
    for (const std::int64_t n : shape) {
      if (count == 0) break;
      if (static_cast<std::uint64_t>(n) > dataBytes / count) {
        throw Error(who + ": its shape claims more values than the file's " + std::to_string(dataBytes) +
                    " data bytes hold");
      }
      count *= static_cast<std::uint64_t>(n);
    }
    if (begin < 0 || end < begin || static_cast<std::uint64_t>(end) > dataBytes) {
      throw Error(who + ": data_offsets [" + std::to_string(begin) + ", " + std::to_string(end) + "] lie outside the " +
                  std::to_string(dataBytes) + " data bytes");
    }
    if (static_cast<std::uint64_t>(end - begin) != count * dtype->bytes) {
      throw Error(who + ": " + std::to_string(end - begin) + " bytes do not hold its shape of " +
                  std::to_string(count) + " " + dtypeName + " values");
    }
    spans.push_back({static_cast<std::uint64_t>(begin), static_cast<std::uint64_t>(end), name});
    at::Tensor t = at::empty(shape, at::TensorOptions().dtype(dtype->type));
    if (count) std::memcpy(t.data_ptr(), data.data() + begin, count * dtype->bytes);
    file.tensors_.emplace(name, std::move(t));
  }
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.begin < b.begin; });
  for (size_t i = 1; i < spans.size(); ++i) {
    if (spans[i].begin < spans[i - 1].end) {
      throw Error(path + ": tensors '" + spans[i - 1].name + "' and '" + spans[i].name + "' overlap in the data");
    }
  }
  return file;
}

const at::Tensor& SafetensorsFile::tensor(const std::string& name) const {
  const auto it = tensors_.find(name);
  if (it == tensors_.end()) throw Error(path_ + ": has no tensor '" + name + "'");
  return it->second;
}

namespace {
// F16 tops out at 65504. A batch-norm variance over raw mm depth (the student's first layer) passes that, and
// as F16 it would read back as infinity and silence those channels: such tensors stay F32.
bool exceedsHalfRange(const at::Tensor& t) { return t.numel() > 0 && t.abs().max().item<double>() > 65504.0; }
}  // namespace

void SafetensorsFile::write(const std::string& path, const std::vector<std::pair<std::string, at::Tensor>>& tensors,
                            const std::map<std::string, std::string>& metadata, at::ScalarType floatType) {
  if (floatType != at::kFloat && floatType != at::kHalf && floatType != at::kBFloat16) {
    throw Error(path + ": floats can be stored as F32, F16 or BF16 only");
  }
  Json header = Json::object();
  if (!metadata.empty()) header["__metadata__"] = metadata;
  std::vector<at::Tensor> stored;
  std::vector<std::uint64_t> starts;
  std::uint64_t offset = 0;
  for (const auto& [name, tensor] : tensors) {
    at::Tensor t = tensor.detach().to(at::kCPU);
    if (at::isFloatingType(t.scalar_type()) && !(floatType == at::kHalf && exceedsHalfRange(t))) t = t.to(floatType);
    const Dtype* dtype = dtypeByType(t.scalar_type());
    if (!dtype) throw Error(path + ": tensor '" + name + "' has a type safetensors files here cannot hold");
    t = t.contiguous();
    offset = (offset + dtype->bytes - 1) / dtype->bytes * dtype->bytes;
    const std::uint64_t bytes = static_cast<std::uint64_t>(t.numel()) * dtype->bytes;
    const Json entry = {{"dtype", dtype->name}, {"shape", t.sizes().vec()}, {"data_offsets", {offset, offset + bytes}}};
    if (header.contains(name)) throw Error(path + ": tensor '" + name + "' is given twice");
    header[name] = entry;
    stored.push_back(t);
    starts.push_back(offset);
    offset += bytes;
  }
  std::string text = header.dump();
  text.append((8 - text.size() % 8) % 8, ' ');

  const std::string temporary = AtomicFile::temporaryPath(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot write");
    unsigned char lengthBytes[8];
    std::uint64_t n = text.size();
    for (int i = 0; i < 8; ++i, n >>= 8) lengthBytes[i] = static_cast<unsigned char>(n & 0xFF);
    out.write(reinterpret_cast<const char*>(lengthBytes), 8);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    std::uint64_t written = 0;
    const std::string zeros(8, '\0');
    for (size_t i = 0; i < stored.size(); ++i) {
      out.write(zeros.data(), static_cast<std::streamsize>(starts[i] - written));
      const std::uint64_t bytes = static_cast<std::uint64_t>(stored[i].numel()) * stored[i].element_size();
      out.write(static_cast<const char*>(stored[i].data_ptr()), static_cast<std::streamsize>(bytes));
      written = starts[i] + bytes;
    }
    if (!out.flush()) AtomicFile::abandon(temporary, path, "writing failed (disk full?)");
  }
  AtomicFile::commit(temporary, path);
}

}  // namespace hv
