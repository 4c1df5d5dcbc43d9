hv_gtest(hv_core_geometry_test core GeometryTest.cpp)
hv_gtest(hv_core_hand_crop_test core HandCropTest.cpp)
hv_gtest(hv_core_hand_locator_test core HandLocatorTest.cpp)
hv_gtest(hv_core_view_renderer_test "core;cuda" ViewRendererTest.cpp)
