// The large-run results file (HDF5, `.h5`): every frame's full analysis as numbers, chunked by frame, so
// that `handview analyze --full` writes it frame by frame, `handview merge` joins shards, the studio reads
// frames lazily and keeps its analysis cache in it. Python (h5py) and MATLAB (h5read) read it as it is;
// the layout is in docs/formats.md.
#pragma once

#include "hv/core/CameraIntrinsics.h"
#include "hv/core/Json.h"
#include "hv/core/ViewSelection.h"
#include "hv/io/AnalysedFrame.h"

#include <memory>
#include <string>
#include <vector>

namespace hv {

struct AnalysisFileHeader {
  std::string recording, model, jointLayout;
  CameraIntrinsics camera;
  Json options;             // as FrameResults::options: selector, views, fusion, locator (, prefilter, random_seed)
  std::string shard;        // "i/n" for analyze --shard
  int recordingFrames = 0;  // the recording's length (a shard holds fewer frames)
  int joints = 0;
  // What the studio's cache is valid for (AnalysisCache); empty in analyze's output.
  std::string recordingKey, modelKey;
  std::string created;  // UTC, ISO 8601
  // The selection the file's fused poses (xyz_mm, views, weights, error_mm) were made with.
  SelectionOptions selection() const;
};

class AnalysisFileWriter {
 public:
  // Starts `path` (written beside it first; commit() puts it in place, so that a reader never sees half
  // a file). hv::Error naming the file on failure.
  AnalysisFileWriter(const std::string& path, AnalysisFileHeader header);
  ~AnalysisFileWriter();  // without commit(): the partial file is removed
  AnalysisFileWriter(const AnalysisFileWriter&) = delete;
  AnalysisFileWriter& operator=(const AnalysisFileWriter&) = delete;
  // Adds a frame (any order; a failure keeps its reason); written out a chunk of frames at a time.
  void append(const AnalysedFrame& frame);
  int written() const;
  void commit();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

class AnalysisFileReader {
 public:
  // Opens `path` and reads its header and frame index (not the frames). hv::Error naming the file when
  // it is not a HandView analysis file, is damaged or of an unknown version.
  explicit AnalysisFileReader(const std::string& path);
  ~AnalysisFileReader();
  AnalysisFileReader(const AnalysisFileReader&) = delete;
  AnalysisFileReader& operator=(const AnalysisFileReader&) = delete;
  const AnalysisFileHeader& header() const;
  const std::string& path() const;
  int size() const;             // frames stored
  int frameAt(int slot) const;  // the recording's frame index of stored frame `slot`
  // Stored frames [slot, slot + count), read in one go. Thread-safe (HDF5 serialises its calls).
  std::vector<AnalysedFrame> read(int slot, int count) const;
  AnalysedFrame read(int slot) const { return std::move(read(slot, 1).front()); }
  std::vector<AnalysedFrame> readAll() const { return read(0, size()); }
  // One numeric dataset of stored frames [slot, slot + count) as doubles, frame after frame ("error_mm",
  // "xyz_mm", "truth_xyz_mm", ...): what a summary of every frame needs without reading whole frames.
  // hv::Error naming the file for a dataset it lacks or a damaged one.
  std::vector<double> readNumbers(const std::string& dataset, int slot, int count) const;
  // Why each stored frame of [slot, slot + count) has no analysis; empty where it has one.
  std::vector<std::string> readErrors(int slot, int count) const;
  // Whether `path` starts with HDF5's signature (so that callers choose the reader by content).
  static bool isHdf5(const std::string& path);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The frames' results under the file's selection (what `analyze` would have written as JSON).
FrameResults resultsOf(const AnalysisFileReader& file, bool full);

// Joins the .h5 shards of one --shard split into `out`, in frame order; hv::Error naming the file on
// overlap, mismatch or a missing shard (the same rules as FrameResults::merge).
void mergeAnalysisFiles(const std::vector<std::string>& shards, const std::string& out);

}  // namespace hv
