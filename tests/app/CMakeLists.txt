find_package(Qt6 REQUIRED COMPONENTS Test LinguistTools)
add_executable(hv_app_studio_test StudioTest.cpp)
set_target_properties(hv_app_studio_test PROPERTIES AUTOMOC ON)
target_link_libraries(hv_app_studio_test PRIVATE hv_studio_lib Qt6::Test)
target_include_directories(hv_app_studio_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_compile_definitions(hv_app_studio_test PRIVATE HV_STUDIO_BINARY="$<TARGET_FILE:handview-studio>"
                           HV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                           HV_CLI_BINARY="$<TARGET_FILE:handview>" HV_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
                           HV_STUDIO_TS="${PROJECT_SOURCE_DIR}/translations/handview_zh_CN.ts")
hv_program_defaults(hv_app_studio_test)
add_dependencies(hv_app_studio_test handview-studio handview)
add_test(NAME hv_app_studio_test COMMAND hv_app_studio_test)
set_tests_properties(hv_app_studio_test PROPERTIES LABELS "app;gui" TIMEOUT 300)

hv_gtest(hv_app_cli_test app CliTest.cpp)
target_compile_definitions(hv_app_cli_test PRIVATE HV_CLI_BINARY="$<TARGET_FILE:handview>")
target_link_libraries(hv_app_cli_test PRIVATE hv_io)
add_dependencies(hv_app_cli_test handview)

# Every visible text of the studio's window fits, at three sizes, in both languages, N = 1 and 25.
add_executable(hv_app_layout_test StudioLayoutTest.cpp)
set_target_properties(hv_app_layout_test PROPERTIES AUTOMOC ON)
target_link_libraries(hv_app_layout_test PRIVATE hv_studio_lib Qt6::Test)
target_compile_definitions(hv_app_layout_test PRIVATE HV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hv_program_defaults(hv_app_layout_test)
add_test(NAME hv_app_layout_test COMMAND hv_app_layout_test)
set_tests_properties(hv_app_layout_test PROPERTIES LABELS "app;gui;layout" TIMEOUT 300)
# ... and again with the studio's --scale 2, on a screen of its own: the suite's 1280x800 one would be
# 640x400 in the window's pixels, smaller than the sizes walked (presenter mode fills the screen).
find_program(HV_XVFB_RUN xvfb-run)
if(HV_XVFB_RUN)
  add_test(NAME hv_app_layout_scale2_test
           COMMAND ${HV_XVFB_RUN} -a -s "-screen 0 2560x1600x24" $<TARGET_FILE:hv_app_layout_test>)
  set_tests_properties(hv_app_layout_scale2_test PROPERTIES LABELS "app;gui;layout" TIMEOUT 400
                       ENVIRONMENT "QT_SCALE_FACTOR=2;QT_QPA_PLATFORM=xcb")
endif()

# The studio's window: teaching and presenter modes, playback, status, help and the small defects.
add_executable(hv_app_window_test StudioWindowTest.cpp)
set_target_properties(hv_app_window_test PROPERTIES AUTOMOC ON)
target_link_libraries(hv_app_window_test PRIVATE hv_studio_lib Qt6::Test)
target_compile_definitions(hv_app_window_test PRIVATE HV_STUDIO_BINARY="$<TARGET_FILE:handview-studio>")
hv_program_defaults(hv_app_window_test)
add_dependencies(hv_app_window_test handview-studio)
add_test(NAME hv_app_window_test COMMAND hv_app_window_test)
set_tests_properties(hv_app_window_test PROPERTIES LABELS "app;gui" TIMEOUT 400)

# Key presses during Analyse All (issue 26): their latency, measured with a network of the real size.
add_executable(hv_app_responsiveness_test StudioResponsivenessTest.cpp)
set_target_properties(hv_app_responsiveness_test PROPERTIES AUTOMOC ON)
target_link_libraries(hv_app_responsiveness_test PRIVATE hv_studio_lib Qt6::Test)
target_compile_definitions(hv_app_responsiveness_test PRIVATE HV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hv_program_defaults(hv_app_responsiveness_test)
add_test(NAME hv_app_responsiveness_test COMMAND hv_app_responsiveness_test)
set_tests_properties(hv_app_responsiveness_test PROPERTIES LABELS "app;gui" TIMEOUT 300)
if(HV_SANITIZE)
  # Its pass mark compares key presses during Analyse All with key presses alone: the sanitizers slow the
  # analysis threads several times more than the event loop, so it measures them, not the studio.
  set_tests_properties(hv_app_responsiveness_test PROPERTIES DISABLED TRUE)
endif()

# The command line on sensor recordings, which the test writes with the formats' own libraries.
find_package(PkgConfig QUIET)
pkg_check_modules(LIBAV_APP_TEST QUIET IMPORTED_TARGET libavformat libavcodec libavutil)
if(LIBAV_APP_TEST_FOUND AND HV_ROSBAG_LIBRARIES)
  hv_gtest(hv_app_sensor_cli_test app SensorRecordingCliTest.cpp)
  set_source_files_properties(SensorRecordingCliTest.cpp PROPERTIES COMPILE_OPTIONS "${HV_ROSBAG_COMPILE_OPTIONS}")
  target_compile_definitions(hv_app_sensor_cli_test PRIVATE HV_CLI_BINARY="$<TARGET_FILE:handview>")
  target_link_libraries(hv_app_sensor_cli_test PRIVATE hv_io PkgConfig::LIBAV_APP_TEST ${HV_ROSBAG_LIBRARIES})
  add_dependencies(hv_app_sensor_cli_test handview)
endif()

# The studio on sensor recordings dropped on its window, written with the formats' own libraries.
if(LIBAV_APP_TEST_FOUND AND HV_ROSBAG_LIBRARIES)
  add_executable(hv_app_sensor_studio_test SensorRecordingStudioTest.cpp)
  set_target_properties(hv_app_sensor_studio_test PROPERTIES AUTOMOC ON)
  set_source_files_properties(SensorRecordingStudioTest.cpp PROPERTIES COMPILE_OPTIONS "${HV_ROSBAG_COMPILE_OPTIONS}")
  target_link_libraries(hv_app_sensor_studio_test PRIVATE hv_studio_lib Qt6::Test PkgConfig::LIBAV_APP_TEST
                                                          ${HV_ROSBAG_LIBRARIES})
  hv_program_defaults(hv_app_sensor_studio_test)
  add_test(NAME hv_app_sensor_studio_test COMMAND hv_app_sensor_studio_test)
  set_tests_properties(hv_app_sensor_studio_test PROPERTIES LABELS "app;gui" TIMEOUT 400)
endif()
