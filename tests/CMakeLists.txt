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
  add_subdirectory(widgets)
  add_subdirectory(app)
  add_subdirectory(look)
  add_subdirectory(install)
endif()
