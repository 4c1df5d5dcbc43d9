# handview-studio: a thin application over hv_core, hv_io and hv_widgets: the main window's layout, one
# reaction per action (reactions/), the studio's policies (behaviors/) and the translations.
add_library(hv_studio_lib STATIC
  GuideBrowser.cpp GuideBrowser.h
  MainWindow.cpp MainWindow.h
  PanelScrollArea.cpp PanelScrollArea.h
  StatusReporter.cpp StatusReporter.h
  StudioTranslator.cpp StudioTranslator.h
  behaviors/AnnotationRecoveryBehavior.cpp behaviors/AnnotationRecoveryBehavior.h
  behaviors/DockShareBehavior.cpp behaviors/DockShareBehavior.h
  behaviors/DropToOpenBehavior.cpp behaviors/DropToOpenBehavior.h
  behaviors/LibraryMessagesBehavior.cpp behaviors/LibraryMessagesBehavior.h
  behaviors/PlaybackBehavior.cpp behaviors/PlaybackBehavior.h
  behaviors/TeachingSceneBehavior.cpp behaviors/TeachingSceneBehavior.h
  behaviors/UnsavedChangesBehavior.cpp behaviors/UnsavedChangesBehavior.h
  behaviors/WholePanelBehavior.cpp behaviors/WholePanelBehavior.h
  behaviors/WindowStateBehavior.cpp behaviors/WindowStateBehavior.h
  reactions/AboutReaction.cpp reactions/AboutReaction.h
  reactions/AnalyseAllReaction.cpp reactions/AnalyseAllReaction.h
  reactions/CameraPresetReaction.cpp reactions/CameraPresetReaction.h
  reactions/DialogFolder.cpp reactions/DialogFolder.h
  reactions/CropHighlightReaction.cpp reactions/CropHighlightReaction.h
  reactions/ExportCorrectionsReaction.cpp reactions/ExportCorrectionsReaction.h
  reactions/ExportResultsReaction.cpp reactions/ExportResultsReaction.h
  reactions/ExportScreenshotReaction.cpp reactions/ExportScreenshotReaction.h
  reactions/ExportVideoReaction.cpp reactions/ExportVideoReaction.h
  reactions/FrameStepReaction.cpp reactions/FrameStepReaction.h
  reactions/ImportComparisonReaction.cpp reactions/ImportComparisonReaction.h
  reactions/LanguageMenuReaction.cpp reactions/LanguageMenuReaction.h
  reactions/LocatorReaction.cpp reactions/LocatorReaction.h
  reactions/LookThroughViewReaction.cpp reactions/LookThroughViewReaction.h
  reactions/NextMatchReaction.cpp reactions/NextMatchReaction.h
  reactions/NextDisagreementReaction.cpp reactions/NextDisagreementReaction.h
  reactions/NextWorstReaction.cpp reactions/NextWorstReaction.h
  reactions/OpenResultsReaction.cpp reactions/OpenResultsReaction.h
  reactions/OpenModelReaction.cpp reactions/OpenModelReaction.h
  reactions/OpenRecordingReaction.cpp reactions/OpenRecordingReaction.h
  reactions/PresenterModeReaction.cpp reactions/PresenterModeReaction.h
  reactions/RecentFilesReaction.cpp reactions/RecentFilesReaction.h
  reactions/RecordingRequired.cpp reactions/RecordingRequired.h
  reactions/ReseedHandReaction.cpp reactions/ReseedHandReaction.h
  reactions/SaveAnnotationsReaction.cpp reactions/SaveAnnotationsReaction.h
  reactions/ShortcutsReaction.cpp reactions/ShortcutsReaction.h
  reactions/SkeletonVisibilityReaction.cpp reactions/SkeletonVisibilityReaction.h
  reactions/TeachingModeReaction.cpp reactions/TeachingModeReaction.h
  reactions/UserGuideReaction.cpp reactions/UserGuideReaction.h)
set_target_properties(hv_studio_lib PROPERTIES AUTOMOC ON)
target_include_directories(hv_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Qt6 REQUIRED COMPONENTS Concurrent LinguistTools)
target_link_libraries(hv_studio_lib PUBLIC hv_widgets Qt6::Concurrent)
# English source strings of the studio and of hv_widgets; translations/*.ts are compiled to .qm and
# embedded under :/i18n. After changing user-visible strings run
# `cmake --build build/release --target update_translations` and translate the new entries
# (hv_app_studio_test fails while any is unfinished).
set(HV_STUDIO_TS_FILES ${PROJECT_SOURCE_DIR}/translations/handview_zh_CN.ts)
get_target_property(_hv_widget_sources hv_widgets SOURCES)
list(TRANSFORM _hv_widget_sources PREPEND ${PROJECT_SOURCE_DIR}/widgets/)
get_target_property(_hv_studio_sources hv_studio_lib SOURCES)
list(TRANSFORM _hv_studio_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
qt_add_translations(hv_studio_lib TS_FILES ${HV_STUDIO_TS_FILES} RESOURCE_PREFIX /i18n
                    SOURCES ${_hv_studio_sources} ${_hv_widget_sources} LUPDATE_OPTIONS -no-obsolete -locations none)
hv_target_defaults(hv_studio_lib)
# Help › User Guide shows docs/ as built into the program: the same guide from the build tree and an install.
file(GLOB _hv_guide_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md ${PROJECT_SOURCE_DIR}/docs/images/*.png)
qt_add_resources(hv_studio_lib user_guide PREFIX /guide BASE ${PROJECT_SOURCE_DIR}/docs FILES ${_hv_guide_files})

add_executable(handview-studio main.cpp)
target_link_libraries(handview-studio PRIVATE hv_studio_lib)
hv_program_defaults(handview-studio)
