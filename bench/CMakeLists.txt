# Google Benchmark programs: speed targets live here, never in timed tests.
find_package(benchmark QUIET)
# Machines without Debian's package (the GPU machine) can point HV_BENCHMARK_ROOT at include/ + lib/ of a copy.
set(HV_BENCHMARK_ROOT "" CACHE PATH "A Google Benchmark with include/ and lib/, used when find_package fails")
if(NOT benchmark_FOUND AND HV_BENCHMARK_ROOT)
  file(GLOB _hv_benchmark_lib ${HV_BENCHMARK_ROOT}/lib/libbenchmark.so.*)
  list(GET _hv_benchmark_lib 0 _hv_benchmark_lib)
  add_library(benchmark::benchmark SHARED IMPORTED)
  set_target_properties(benchmark::benchmark PROPERTIES IMPORTED_LOCATION ${_hv_benchmark_lib}
                        INTERFACE_INCLUDE_DIRECTORIES ${HV_BENCHMARK_ROOT}/include)
  set(benchmark_FOUND TRUE)
endif()
if(NOT benchmark_FOUND)
  message(STATUS "HandView: Google Benchmark not found, bench/ skipped")
  return()
endif()
add_executable(hv_bench_render ViewRendererBench.cpp)
target_link_libraries(hv_bench_render PRIVATE hv_core_internal benchmark::benchmark)
hv_program_defaults(hv_bench_render)
if(HV_HAVE_CUDA)
  target_compile_definitions(hv_bench_render PRIVATE HV_BENCH_CUDA_SYNC=1)
  target_link_libraries(hv_bench_render PRIVATE CUDA::cudart)
endif()
target_link_libraries(hv_bench_render PRIVATE OpenMP::OpenMP_CXX)

add_executable(hv_bench_networks NetworkBench.cpp)
target_link_libraries(hv_bench_networks PRIVATE hv_core_internal benchmark::benchmark)
hv_program_defaults(hv_bench_networks)

# The studio at Hands2019's size (issue 26's targets): hv_bench_scale [FRAMES] [DIR]
add_executable(hv_bench_scale ScaleBench.cpp)
target_link_libraries(hv_bench_scale PRIVATE hv_widgets)
hv_program_defaults(hv_bench_scale)

# The studio scene (issue 25's speed targets); needs a display: xvfb-run -a build/release/bench/hv_bench_scene
if(TARGET hv_widgets)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_executable(hv_bench_scene SceneViewBench.cpp)
  target_link_libraries(hv_bench_scene PRIVATE hv_widgets Qt6::Test benchmark::benchmark)
  target_compile_definitions(hv_bench_scene PRIVATE HV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  hv_program_defaults(hv_bench_scene)
endif()

# Playback of kept frames in the whole studio window (issue 25): xvfb-run -a build/release/bench/hv_bench_playback
if(TARGET hv_studio_lib)
  add_executable(hv_bench_playback PlaybackBench.cpp)
  target_link_libraries(hv_bench_playback PRIVATE hv_studio_lib Qt6::Test benchmark::benchmark)
  target_compile_definitions(hv_bench_playback PRIVATE HV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  hv_program_defaults(hv_bench_playback)
endif()

add_executable(hv_bench_centre CentreRefinerBench.cpp)
target_link_libraries(hv_bench_centre PRIVATE hv_core_internal benchmark::benchmark)
hv_program_defaults(hv_bench_centre)
target_compile_definitions(hv_bench_centre PRIVATE HV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A jump to a frame of a ten-minute sensor recording (issue 30's target): hv_bench_sensor_seek
if(HV_ROSBAG_LIBRARIES)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBAV_BENCH REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
  add_executable(hv_bench_sensor_seek SensorRecordingSeekBench.cpp)
  set_source_files_properties(SensorRecordingSeekBench.cpp PROPERTIES COMPILE_OPTIONS "${HV_ROSBAG_COMPILE_OPTIONS}")
  target_link_libraries(hv_bench_sensor_seek PRIVATE hv_io benchmark::benchmark PkgConfig::LIBAV_BENCH ${HV_ROSBAG_LIBRARIES})
  hv_program_defaults(hv_bench_sensor_seek)
endif()
