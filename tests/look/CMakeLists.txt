# The studio's look against the committed baselines (tests/baselines/): fixed scenes of the bundled demo.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(hv_look_test StudioLookTest.cpp ImageBaseline.h)
set_target_properties(hv_look_test PROPERTIES AUTOMOC ON)
target_link_libraries(hv_look_test PRIVATE hv_studio_lib Qt6::Test)
target_compile_definitions(hv_look_test PRIVATE HV_BASELINE_DIR="${PROJECT_SOURCE_DIR}/tests/baselines"
                           HV_LOOK_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/look"
                           HV_DEMO_DIR="${PROJECT_SOURCE_DIR}/resources/demo")
hv_program_defaults(hv_look_test)
add_test(NAME hv_look_test COMMAND hv_look_test)
set_tests_properties(hv_look_test PROPERTIES LABELS "gui;look" TIMEOUT 300)
