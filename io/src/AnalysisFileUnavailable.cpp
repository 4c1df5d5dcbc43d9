// A build without HDF5 (the GPU machine may lack libhdf5-dev): the analysis files say so.
#include "hv/core/Error.h"
#include "hv/io/AnalysisFile.h"

namespace hv {
namespace {
[[noreturn]] void unavailable(const std::string& path) {
  throw Error(path +
              ": this build has no HDF5 (install libhdf5-dev and rebuild), so it cannot write or read .h5 results");
}
}  // namespace

SelectionOptions AnalysisFileHeader::selection() const { return {}; }
struct AnalysisFileWriter::State {};
AnalysisFileWriter::AnalysisFileWriter(const std::string& path, AnalysisFileHeader) { unavailable(path); }
AnalysisFileWriter::~AnalysisFileWriter() = default;
void AnalysisFileWriter::append(const AnalysedFrame&) {}
int AnalysisFileWriter::written() const { return 0; }
void AnalysisFileWriter::commit() {}
struct AnalysisFileReader::State {};
AnalysisFileReader::AnalysisFileReader(const std::string& path) { unavailable(path); }
AnalysisFileReader::~AnalysisFileReader() = default;
const AnalysisFileHeader& AnalysisFileReader::header() const { unavailable("analysis file"); }
const std::string& AnalysisFileReader::path() const { unavailable("analysis file"); }
int AnalysisFileReader::size() const { return 0; }
int AnalysisFileReader::frameAt(int) const { return 0; }
std::vector<AnalysedFrame> AnalysisFileReader::read(int, int) const { return {}; }
std::vector<double> AnalysisFileReader::readNumbers(const std::string&, int, int) const { return {}; }
std::vector<std::string> AnalysisFileReader::readErrors(int, int) const { return {}; }
bool AnalysisFileReader::isHdf5(const std::string&) { return false; }
FrameResults resultsOf(const AnalysisFileReader& file, bool) { unavailable(file.path()); }
void mergeAnalysisFiles(const std::vector<std::string>&, const std::string& out) { unavailable(out); }
}  // namespace hv
