# hv_io: recordings, result files and exports. Image codecs come from OpenCV; without it (HV_WITH_OPENCV=OFF,
# the GPU machine) the image readers and writers report that they are unavailable.
add_library(hv_io STATIC
  src/DepthImageCamera.cpp
  src/FrameResultsFile.cpp
  src/HandViewRecording.cpp
  src/IcvlRecording.cpp
  src/PngSequenceRecording.cpp
  src/RecordingAnalyzer.cpp
  src/SyntheticRecordingSource.cpp
  src/UvdResultFile.cpp
)
target_include_directories(hv_io PUBLIC include PRIVATE src)
target_link_libraries(hv_io PUBLIC hv_core)
hv_target_defaults(hv_io)

# NYU's joint_data.mat needs libmatio; without it (the GPU machine) the NYU reader says so.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(MATIO IMPORTED_TARGET matio)
endif()
if(MATIO_FOUND)
  target_sources(hv_io PRIVATE src/NyuRecording.cpp)
  target_link_libraries(hv_io PRIVATE PkgConfig::MATIO)
else()
  target_sources(hv_io PRIVATE src/NyuRecordingUnavailable.cpp)
endif()

if(HV_WITH_OPENCV)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
  # Debian's OpenCV targets carry no include directories: one interface target for us and the io tests.
  add_library(hv_opencv INTERFACE)
  target_include_directories(hv_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(hv_opencv INTERFACE opencv_core opencv_imgproc opencv_imgcodecs)
  target_sources(hv_io PRIVATE src/DepthImageFile.cpp src/PngWriter.cpp src/SuccessCurvePlot.cpp src/ViewImageWriter.cpp)
  target_link_libraries(hv_io PRIVATE hv_opencv)
else()
  target_sources(hv_io PRIVATE src/ImageCodecsUnavailable.cpp)
endif()
