# hv_core: the method itself. Eigen, LibTorch, nlohmann-json and (optionally) CUDA only, so it builds on the
# GPU machine.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# nlohmann-json is header-only: machines without Debian's nlohmann-json3-dev (the GPU machine) point
# HV_NLOHMANN_JSON_INCLUDE_DIR at a copy of the folder that holds nlohmann/json.hpp.
find_package(nlohmann_json 3.10 QUIET)
set(HV_NLOHMANN_JSON_INCLUDE_DIR "" CACHE PATH "Folder holding nlohmann/json.hpp, used when find_package(nlohmann_json) fails")
if(NOT nlohmann_json_FOUND)
  if(NOT EXISTS "${HV_NLOHMANN_JSON_INCLUDE_DIR}/nlohmann/json.hpp")
    message(FATAL_ERROR "nlohmann-json not found: install nlohmann-json3-dev or set HV_NLOHMANN_JSON_INCLUDE_DIR")
  endif()
  add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
  set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${HV_NLOHMANN_JSON_INCLUDE_DIR})
endif()


add_library(hv_core STATIC
  src/AtomicFile.cpp
  src/BoneLengthCheck.cpp
  src/CameraIntrinsics.cpp
  src/CentreRefiner.cpp
  src/CentreTrainer.cpp
  src/CudaKernelTensor.cpp
  src/DepthColourMap.cpp
  src/DepthFrame.cpp
  src/FileSystem.cpp
  src/Evaluation.cpp
  src/HandCrop.cpp
  src/HandLocator.cpp
  src/InstalledData.cpp
  src/Json.cpp
  src/JointLayout.cpp
  src/Log.cpp
  src/ModelBundle.cpp
  src/Pipeline.cpp
  src/RayTriangulation.cpp
  src/SafetensorsFile.cpp
  src/SurfaceSnap.cpp
  src/SyntheticHand.cpp
  src/SyntheticRecording.cpp
  src/TeacherStudentComparison.cpp
  src/AutocastScope.cpp
  src/Device.cpp
  src/EagerPipeline.cpp
  src/PipelineOptions.cpp
  src/TensorFusion.cpp
  src/Trainer.cpp
  src/TrainingSet.cpp
  src/ViewSelection.cpp
  src/gpu/BatchPath.cpp
  src/gpu/CudaGraphCache.cpp
  src/gpu/FoldedWeightCache.cpp
  src/gpu/WeightAddress.cpp
  src/train/TrainingBatch.cpp
  src/train/TrainingCheckpoint.cpp
  src/train/TrainingForward.cpp
  src/train/TrainingLog.cpp
  src/train/TrainingLoss.cpp
  src/nn/A2J.cpp
  src/nn/Adam.cpp
  src/nn/AnchorDecode.cpp
  src/nn/FoldedA2J.cpp
  src/nn/FoldedConv.cpp
  src/nn/FoldedResNet.cpp
  src/nn/StemMaxPool.cpp
  src/nn/ModuleWeights.cpp
  src/nn/ResNet.cpp
  src/nn/StudentConfidenceNet.cpp
  src/nn/TeacherConfidenceNet.cpp
  src/ViewBatchMath.cpp
  src/ViewBatchRenderer.cpp
  src/ViewGeometry.cpp
  src/ViewRenderer.cpp
  src/Version.cpp
  src/VirtualCameraRig.cpp
)
target_include_directories(hv_core PUBLIC include PRIVATE src)
# LibTorch stays behind hv_core's headers: its clients (hv_io, the studio's Qt code, the CLI) compile
# without its slow headers and cannot come to depend on them.
target_link_libraries(hv_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE ${TORCH_LIBRARIES} OpenMP::OpenMP_CXX)
hv_target_defaults(hv_core)
# The CPU and CUDA renderers must round the same doubles: no fused multiply-adds on either side.
target_compile_options(hv_core PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)

if(HV_HAVE_CUDA)
  target_sources(hv_core PRIVATE cuda/ViewRendererCuda.cu cuda/MaxPoolCuda.cu cuda/AnchorDecodeCuda.cu)
  target_compile_definitions(hv_core PRIVATE HV_HAVE_CUDA=1)
  target_compile_options(hv_core PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--fmad=false>)
  target_link_libraries(hv_core PRIVATE CUDA::cudart)
  # LibTorch built with CUDA (PyTorch's, on the GPU machine) also gives us its streams and CUDA graphs;
  # Debian's CPU LibTorch does not, and then the batched path runs without graphs.
  find_library(HV_C10_CUDA_LIBRARY c10_cuda HINTS ${TORCH_INSTALL_PREFIX}/lib NO_CACHE NO_DEFAULT_PATH)
  find_library(HV_TORCH_CUDA_LIBRARY torch_cuda HINTS ${TORCH_INSTALL_PREFIX}/lib NO_CACHE NO_DEFAULT_PATH)
  if(HV_C10_CUDA_LIBRARY AND HV_TORCH_CUDA_LIBRARY)
    target_compile_definitions(hv_core PRIVATE HV_TORCH_CUDA=1)
    target_link_libraries(hv_core PRIVATE ${HV_TORCH_CUDA_LIBRARY} ${HV_C10_CUDA_LIBRARY})
  endif()
  message(STATUS "HandView: LibTorch CUDA runtime (streams, CUDA graphs): ${HV_C10_CUDA_LIBRARY}")
endif()
target_compile_definitions(hv_core PUBLIC HV_VERSION="${PROJECT_VERSION}")
# Where installed programs find share/handview from their own folder, and the source tree for programs run
# from the build tree (on this one file only, so that moving the tree rebuilds nothing else).
file(RELATIVE_PATH _hv_data_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/handview)
set_property(SOURCE src/InstalledData.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             HV_DATA_FROM_BINDIR="${_hv_data_from_bindir}" HV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The internals (networks, safetensors, the batch renderer, the folded networks, the GPU path) for tests
# and benchmarks that check or time them directly; applications use hv_core's public headers only.
add_library(hv_core_internal INTERFACE)
target_include_directories(hv_core_internal INTERFACE src)
target_link_libraries(hv_core_internal INTERFACE hv_core ${TORCH_LIBRARIES})
