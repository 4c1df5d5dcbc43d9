find_package(Qt6 REQUIRED COMPONENTS Test)
# One Qt Test executable per widget of hv_widgets, each driving the real widget (with a real StudioDocument
# and a tiny random model, so that analyses take well under a second on the CPU).
function(hv_widget_test name source timeout)
  add_executable(${name} ${source} WidgetTestData.h)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE hv_widgets Qt6::Test)
  hv_program_defaults(${name})
  add_test(NAME ${name} COMMAND ${name})
  math(EXPR timeout "${timeout} * ${HV_TEST_TIMEOUT_SCALE}")
  set_tests_properties(${name} PROPERTIES LABELS "widgets;gui" TIMEOUT ${timeout})
endfunction()
hv_widget_test(hv_widgets_vtk_view_test VtkViewWidgetTest.cpp 120)
hv_widget_test(hv_widgets_view_gallery_test ViewGalleryTest.cpp 120)
# The gallery's label zones again with the studio's --scale 2.
add_test(NAME hv_widgets_view_gallery_scale2_test COMMAND hv_widgets_view_gallery_test labelsKeepTheirZones)
set_tests_properties(hv_widgets_view_gallery_scale2_test PROPERTIES LABELS "widgets;gui" TIMEOUT 120
                     ENVIRONMENT QT_SCALE_FACTOR=2)
hv_widget_test(hv_widgets_timeline_test TimelineWidgetTest.cpp 120)
hv_widget_test(hv_widgets_metrics_test MetricsWidgetTest.cpp 120)
# The charts' text in device pixels with the studio's --scale 2.
add_test(NAME hv_widgets_metrics_scale2_test COMMAND hv_widgets_metrics_test textFollowsTheFont)
set_tests_properties(hv_widgets_metrics_scale2_test PROPERTIES LABELS "widgets;gui" TIMEOUT 120
                     ENVIRONMENT QT_SCALE_FACTOR=2)
hv_widget_test(hv_widgets_selection_panel_test SelectionPanelTest.cpp 120)
hv_widget_test(hv_widgets_pipeline_strip_test PipelineStripTest.cpp 120)
hv_widget_test(hv_widgets_annotation_panel_test AnnotationPanelTest.cpp 120)
hv_widget_test(hv_widgets_scene_view_test SceneViewTest.cpp 300)
hv_widget_test(hv_widgets_joint_correction_test JointCorrectionToolTest.cpp 120)
hv_widget_test(hv_widgets_frame_spin_box_test FrameSpinBoxTest.cpp 60)
hv_widget_test(hv_widgets_frame_filter_box_test FrameFilterBoxTest.cpp 60)
hv_widget_test(hv_widgets_sweep_status_test SweepStatusLabelTest.cpp 60)
hv_widget_test(hv_widgets_frame_info_test FrameInfoPanelTest.cpp 60)
hv_widget_test(hv_widgets_studio_document_test StudioDocumentTest.cpp 300)
# Issue 28: damaged results, caches and sidecars leave the user's annotations and autosave as they were.
hv_widget_test(hv_widgets_damaged_input_test DamagedInputTest.cpp 300)
