# libFuzzer targets for everything that parses untrusted text: configure a separate build with clang,
#   CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DHV_FUZZ=ON -DHV_BUILD_APPS=OFF -DHV_BUILD_TESTS=OFF \
#     -DHV_BUILD_BENCH=OFF -DHV_WITH_CUDA=OFF && ninja -C build/fuzz hv_fuzz_json hv_fuzz_manifest hv_fuzz_labels hv_fuzz_uvd hv_fuzz_annotations
# and run e.g. build/fuzz/tests/fuzz/hv_fuzz_manifest -max_total_time=300 (docs/testing.md).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HV_FUZZ needs clang (libFuzzer)")
endif()
foreach(target json manifest labels uvd annotations)
  add_executable(hv_fuzz_${target} Fuzz${target}.cpp)
  target_link_libraries(hv_fuzz_${target} PRIVATE hv_io)
  target_compile_options(hv_fuzz_${target} PRIVATE -fsanitize=fuzzer,address)
  target_link_options(hv_fuzz_${target} PRIVATE -fsanitize=fuzzer,address)
  hv_program_defaults(hv_fuzz_${target})
endforeach()
