# handview-studio: a thin application over hv_core, hv_io and hv_widgets.
add_library(hv_studio_lib STATIC AnalysisController.cpp AnnotationDocument.cpp AnnotationEditCommand.cpp AnnotationPanel.cpp MainWindow.cpp MetricsWidget.cpp PipelineStrip.cpp Reactions.cpp RecordingSweep.cpp
            SelectionPanel.cpp StudioDocument.cpp StudioTranslator.cpp TimelineWidget.cpp ViewGallery.cpp AnalysisController.h AnnotationDocument.h
            AnnotationEditCommand.h AnnotationPanel.h MainWindow.h
            MetricsWidget.h PipelineStrip.h Reactions.h RecordingSweep.h SelectionPanel.h StudioDocument.h StudioTranslator.h TimelineWidget.h ViewGallery.h)
set_target_properties(hv_studio_lib PROPERTIES AUTOMOC ON)
target_include_directories(hv_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Qt6 REQUIRED COMPONENTS Concurrent LinguistTools)
target_link_libraries(hv_studio_lib PUBLIC hv_widgets Qt6::Concurrent)
# English source strings; translations/*.ts are compiled to .qm and embedded under :/i18n. After changing
# user-visible strings run `cmake --build build/release --target update_translations` and translate the
# new entries (hv_app_studio_test fails while any is unfinished).
set(HV_STUDIO_TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/translations/handview_zh_CN.ts)
qt_add_translations(hv_studio_lib TS_FILES ${HV_STUDIO_TS_FILES} RESOURCE_PREFIX /i18n
                    LUPDATE_OPTIONS -no-obsolete -locations none)
target_compile_definitions(hv_studio_lib PRIVATE HV_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/handview-synth-r18")
hv_target_defaults(hv_studio_lib)

add_executable(handview-studio main.cpp)
target_link_libraries(handview-studio PRIVATE hv_studio_lib)
hv_program_defaults(handview-studio)
