# libFuzzer targets for every parser of untrusted bytes. scripts/fuzz.sh configures build/fuzz with clang,
# builds them and runs each on its seed corpus (tests/fuzz/corpus/<target>); docs/testing.md has the rest.
# With HV_FUZZ every library is compiled for coverage with ASan and UBSan (cmake/HandViewTargets.cmake); the
# targets only add libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HV_FUZZ needs clang (libFuzzer)")
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(HV_FUZZ_MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(HV_FUZZ_HDF5 REQUIRED IMPORTED_TARGET hdf5-serial)

set(HV_FUZZ_TARGETS json manifest labels uvd annotations safetensors modeljson results analysis nyu msra hands2019
                    depthpng)
list(APPEND HV_FUZZ_TARGETS realsensebag azurekinect)  # the sensor recordings (issue 30)
foreach(target IN LISTS HV_FUZZ_TARGETS)
  add_executable(hv_fuzz_${target} Fuzz${target}.cpp)
  target_link_libraries(hv_fuzz_${target} PRIVATE hv_io)
  hv_program_defaults(hv_fuzz_${target})
  target_link_options(hv_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  list(APPEND _hv_fuzz_programs hv_fuzz_${target})
endforeach()
target_link_libraries(hv_fuzz_safetensors PRIVATE hv_core_internal)

# Not a fuzz target: writes the seed corpora with our own writers (tests/fuzz/corpus/README.md).
add_executable(hv_fuzz_make_seeds MakeSeeds.cpp)
target_link_libraries(hv_fuzz_make_seeds PRIVATE hv_io hv_core_internal hv_opencv PkgConfig::HV_FUZZ_MATIO
                                                 PkgConfig::HV_FUZZ_HDF5)
hv_program_defaults(hv_fuzz_make_seeds)

add_custom_target(hv_fuzz DEPENDS ${_hv_fuzz_programs})
