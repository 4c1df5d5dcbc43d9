// hv_io built without libmatio: NYU folders are recognised but cannot be read.
#include "hv/core/Error.h"
#include "hv/core/FileSystem.h"
#include "hv/core/JointLayout.h"
#include "hv/io/NyuRecording.h"

namespace hv {

bool NyuRecording::looksLikeNyu(const std::string& folder) {
  return FileSystem::isFile(FileSystem::join(folder, "joint_data.mat"));
}
NyuRecording::NyuRecording(const std::string& folder) {
  throw Error(folder + ": this build of HandView reads no NYU labels (built without libmatio)");
}
DepthFrame NyuRecording::frame(int) const { throw Error(name_ + ": unavailable"); }
CameraIntrinsics NyuRecording::intrinsics() const { return CameraIntrinsics::preset(Dataset::Nyu); }
std::string NyuRecording::jointLayout() const { return "nyu14"; }

}  // namespace hv
