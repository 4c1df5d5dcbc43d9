# hv_io: recordings, result files and exports. Image codecs come from OpenCV; without it (HV_WITH_OPENCV=OFF,
# the GPU machine) the image readers and writers report that they are unavailable.
add_library(hv_io STATIC
  src/AnalysedFrame.cpp
  src/AnnotationSet.cpp
  src/DepthImageCamera.cpp
  src/CentreFile.cpp
  src/FrameResultsFile.cpp
  src/HandViewRecording.cpp
  src/Hands2019Recording.cpp
  src/IcvlRecording.cpp
  src/LabelledImageRecording.cpp
  src/MsraRecording.cpp
  src/PngSequenceRecording.cpp
  src/RecordingAnalyzer.cpp
  src/RunComparison.cpp
  src/SyntheticRecordingSource.cpp
  src/UvdResultFile.cpp
  src/UvdResultScoring.cpp
)
target_include_directories(hv_io PUBLIC include PRIVATE src)
target_link_libraries(hv_io PUBLIC hv_core)
hv_target_defaults(hv_io)

# NYU's joint_data.mat needs libmatio; without it (the GPU machine) the NYU reader says so.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(MATIO IMPORTED_TARGET matio)
endif()
# The large-run results and the studio's analysis cache are HDF5 (libhdf5-dev, serial); without it they
# say they are unavailable.
if(PkgConfig_FOUND)
  pkg_check_modules(HDF5_SERIAL IMPORTED_TARGET hdf5-serial)
endif()
if(HDF5_SERIAL_FOUND)
  target_sources(hv_io PRIVATE src/AnalysisFile.cpp)
  target_link_libraries(hv_io PRIVATE PkgConfig::HDF5_SERIAL)
else()
  target_sources(hv_io PRIVATE src/AnalysisFileUnavailable.cpp)
endif()
if(MATIO_FOUND)
  # zlib checks the compressed variables that libmatio would read past damage.
  pkg_check_modules(ZLIB_PC REQUIRED IMPORTED_TARGET zlib)
  target_sources(hv_io PRIVATE src/NyuRecording.cpp)
  target_link_libraries(hv_io PRIVATE PkgConfig::MATIO PkgConfig::ZLIB_PC)
else()
  target_sources(hv_io PRIVATE src/NyuRecordingUnavailable.cpp)
endif()

# Point clouds with PCL (PCD/PLY export, outlier removal). PCL's config adds VTK's Qt 5 module and
# Qt5 targets to its targets' interfaces: strip them (the libraries carry their own VTK dependencies).
find_package(PCL 1.13 QUIET COMPONENTS common io filters search kdtree)
if(PCL_FOUND)
  foreach(_hv_pcl pcl_common pcl_io pcl_filters pcl_search pcl_kdtree)
    if(TARGET ${_hv_pcl})
      get_target_property(_hv_links ${_hv_pcl} INTERFACE_LINK_LIBRARIES)
      if(_hv_links)
        list(FILTER _hv_links EXCLUDE REGEX "^VTK::|Qt5")
        set_target_properties(${_hv_pcl} PROPERTIES INTERFACE_LINK_LIBRARIES "${_hv_links}")
      endif()
    endif()
  endforeach()
  target_sources(hv_io PRIVATE src/CropOutlierFilter.cpp src/PointCloudFile.cpp)
  target_link_libraries(hv_io PRIVATE pcl_common pcl_io pcl_filters pcl_search pcl_kdtree)
  target_compile_definitions(hv_io PUBLIC HV_HAVE_PCL=1)
else()
  target_sources(hv_io PRIVATE src/PointCloudsUnavailable.cpp)
endif()

if(HV_WITH_OPENCV)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
  # Debian's OpenCV targets carry no include directories: one interface target for us and the io tests.
  add_library(hv_opencv INTERFACE)
  target_include_directories(hv_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(hv_opencv INTERFACE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
  target_sources(hv_io PRIVATE src/DepthImageFile.cpp src/PngWriter.cpp src/SuccessCurvePlot.cpp src/VideoFile.cpp
              src/ViewImageWriter.cpp)
  target_link_libraries(hv_io PRIVATE hv_opencv)
else()
  target_sources(hv_io PRIVATE src/ImageCodecsUnavailable.cpp)
endif()

# Sensor recordings. Azure Kinect .mkv: FFmpeg's libavformat for the container, OpenCV's calib3d for the
# lens; without them the reader says this build reads no .mkv files.
if(PkgConfig_FOUND)
  pkg_check_modules(LIBAV IMPORTED_TARGET libavformat libavcodec libavutil)
endif()
if(HV_WITH_OPENCV)
  find_package(OpenCV 4 QUIET COMPONENTS calib3d)
endif()
if(LIBAV_FOUND AND TARGET opencv_calib3d)
  target_sources(hv_io PRIVATE src/AzureKinectRecording.cpp)
  target_link_libraries(hv_io PRIVATE PkgConfig::LIBAV opencv_calib3d)
else()
  target_sources(hv_io PRIVATE src/AzureKinectRecordingUnavailable.cpp)
endif()

# RealSense .bag: ROS's librosbag_storage. Debian puts the headers it reaches (pluginlib, class_loader,
# rcpputils, rcutils, ament_index_cpp) in folders of their own and its rosbag_storage.pc requires a
# pluginlib.pc it does not ship, so the parts are found one by one; only RealSenseBagRecording.cpp sees
# them. Without them the reader says this build reads no .bag files.
set(_hv_rosbag_found TRUE)
set(_hv_ros_includes)
foreach(_hv_header rosbag/bag.h sensor_msgs/Image.h std_msgs/Float32.h console_bridge/console.h
                   pluginlib/class_loader.hpp class_loader/class_loader.hpp rcpputils/shared_library.hpp
                   rcutils/types.h ament_index_cpp/get_package_prefix.hpp)
  string(MAKE_C_IDENTIFIER ${_hv_header} _hv_var)
  get_filename_component(_hv_folder ${_hv_header} DIRECTORY)
  find_path(HV_ROS_${_hv_var} ${_hv_header} PATH_SUFFIXES ${_hv_folder})
  if(HV_ROS_${_hv_var} STREQUAL "/usr/include")
    # already searched: -isystem /usr/include would break libstdc++'s #include_next
  elseif(HV_ROS_${_hv_var})
    list(APPEND _hv_ros_includes -isystem ${HV_ROS_${_hv_var}})
  else()
    set(_hv_rosbag_found FALSE)
  endif()
endforeach()
set(_hv_ros_libraries)
foreach(_hv_lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge)
  find_library(HV_ROS_LIB_${_hv_lib} ${_hv_lib})
  if(HV_ROS_LIB_${_hv_lib})
    list(APPEND _hv_ros_libraries ${HV_ROS_LIB_${_hv_lib}})
  else()
    set(_hv_rosbag_found FALSE)
  endif()
endforeach()
if(_hv_rosbag_found)
  target_sources(hv_io PRIVATE src/RealSenseBagRecording.cpp)
  set_source_files_properties(src/RealSenseBagRecording.cpp PROPERTIES COMPILE_OPTIONS "${_hv_ros_includes}")
  target_link_libraries(hv_io PRIVATE ${_hv_ros_libraries})
  # The tests write bags with the same headers.
  set(HV_ROSBAG_COMPILE_OPTIONS "${_hv_ros_includes}" CACHE INTERNAL "")
  set(HV_ROSBAG_LIBRARIES "${_hv_ros_libraries}" CACHE INTERNAL "")
else()
  target_sources(hv_io PRIVATE src/RealSenseBagRecordingUnavailable.cpp)
  set(HV_ROSBAG_LIBRARIES "" CACHE INTERNAL "")
endif()
