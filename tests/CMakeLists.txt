# Tests mirror the source folders; labels let `ctest -L core` (and -L slow) pick subsets.

function(hv_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hv_core GTest::gtest GTest::gtest_main)
  hv_program_defaults(${name})
  target_compile_definitions(${name} PRIVATE HV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${label}" TIMEOUT 300)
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
