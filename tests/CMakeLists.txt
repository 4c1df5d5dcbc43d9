# Tests mirror the source folders; labels let `ctest -L core` (and -L slow) pick subsets.

# Under ASan + UBSan (HV_SANITIZE, scripts/test.sh --sanitize) every test runs several times slower.
set(HV_TEST_TIMEOUT_SCALE 1)
if(HV_SANITIZE)
  set(HV_TEST_TIMEOUT_SCALE 4)
endif()

function(hv_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hv_core GTest::gtest GTest::gtest_main)
  hv_program_defaults(${name})
  target_compile_definitions(${name} PRIVATE HV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  add_test(NAME ${name} COMMAND ${name})
  math(EXPR _hv_timeout "300 * ${HV_TEST_TIMEOUT_SCALE}")
  set_tests_properties(${name} PROPERTIES LABELS "${label}" TIMEOUT ${_hv_timeout})
endfunction()

add_subdirectory(core)
add_subdirectory(tools)
# The io and application tests write and read PNG fixtures.
if(HV_BUILD_APPS)
  add_subdirectory(io)
  # Under the sanitizers, every GUI test program runs with Mesa's software driver loaded from the start (and
  # ASan's runtime first, as it must be then), through the launcher add_test() puts before a target's
  # program. Mesa's driver is otherwise dlopen()ed by the GL library and unloaded at exit, and
  # LeakSanitizer then reports as leaks the blocks that only the unloaded driver's memory pointed to, with
  # stacks into no module that a suppression could name. Not before the core, tools and io tests: they draw
  # nothing, and the converter's Python must not inherit ASan's runtime.
  if(HV_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _hv_asan_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    find_file(HV_MESA_SWRAST_DRIVER swrast_dri.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib/dri
              NO_DEFAULT_PATH)
    if(EXISTS "${_hv_asan_runtime}" AND HV_MESA_SWRAST_DRIVER)
      set(CMAKE_CROSSCOMPILING_EMULATOR env "LD_PRELOAD=${_hv_asan_runtime} ${HV_MESA_SWRAST_DRIVER}")
    endif()
  endif()
  add_subdirectory(widgets)
  add_subdirectory(app)
  add_subdirectory(look)
  add_subdirectory(install)
endif()
