# hv_io: recordings, result files and exports (OpenCV now; PCL, libmatio, nlohmann-json as formats arrive).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
# Debian's OpenCV targets carry no include directories: one interface target for us and the io tests.
add_library(hv_opencv INTERFACE)
target_include_directories(hv_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(hv_opencv INTERFACE opencv_core opencv_imgproc opencv_imgcodecs)

add_library(hv_io STATIC
  src/DepthImageFile.cpp
  src/HandViewRecording.cpp
  src/PngSequenceRecording.cpp
  src/PngWriter.cpp
  src/SuccessCurvePlot.cpp
  src/UvdResultFile.cpp
  src/ViewImageWriter.cpp
)
target_include_directories(hv_io PUBLIC include PRIVATE src)
target_link_libraries(hv_io PUBLIC hv_core PRIVATE hv_opencv)
hv_target_defaults(hv_io)
