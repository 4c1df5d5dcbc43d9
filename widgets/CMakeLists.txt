# hv_widgets: the studio's document and the Qt 6 widgets that observe it, with VTK hosted in our own
# QOpenGLWidget (never VTK's Qt 5 module).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGLWidgets Concurrent)
find_package(MPI QUIET COMPONENTS C)  # Debian's VTK config looks for it
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonTransforms FiltersSources
  RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType
  ChartsCore RenderingContext2D RenderingContextOpenGL2 ViewsContext2D)
find_package(Fontconfig REQUIRED)  # a font with Chinese glyphs for the charts' text (VTK's own have none)

add_library(hv_widgets STATIC
  include/hv/widgets/VtkViewWidget.h
  src/VtkViewWidget.cpp
  src/PointCloudLayer.cpp
  src/CameraRigLayer.cpp
  src/SkeletonLayer.cpp
  include/hv/widgets/SceneOverlayImage.h src/SceneOverlayImage.cpp
  include/hv/widgets/AnalysisCache.h src/AnalysisCache.cpp
  include/hv/widgets/AnalysisStore.h src/AnalysisStore.cpp
  include/hv/widgets/AnnotationDocument.h src/AnnotationDocument.cpp
  include/hv/widgets/AnnotationEditCommand.h src/AnnotationEditCommand.cpp
  include/hv/widgets/AnnotationPanel.h src/AnnotationPanel.cpp
  include/hv/widgets/BackgroundTask.h src/BackgroundTask.cpp
  include/hv/widgets/ConfidenceColorMap.h src/ConfidenceColorMap.cpp
  include/hv/widgets/SkeletonStyle.h
  include/hv/widgets/FrameAnalysisQueue.h src/FrameAnalysisQueue.cpp
  include/hv/widgets/FrameFilterBox.h src/FrameFilterBox.cpp
  include/hv/widgets/FrameInfoPanel.h src/FrameInfoPanel.cpp
  include/hv/widgets/FrameSpinBox.h src/FrameSpinBox.cpp
  include/hv/widgets/JointCorrectionTool.h src/JointCorrectionTool.cpp
  include/hv/widgets/JointNames.h src/JointNames.cpp
  include/hv/widgets/KeptViews.h src/KeptViews.cpp
  include/hv/widgets/MetricsWidget.h src/MetricsWidget.cpp
  include/hv/widgets/PipelineStrip.h src/PipelineStrip.cpp
  include/hv/widgets/RecordingSweep.h src/RecordingSweep.cpp
  include/hv/widgets/SceneView.h src/SceneView.cpp
  include/hv/widgets/SelectionPanel.h src/SelectionPanel.cpp
  include/hv/widgets/StudioDocument.h src/StudioDocument.cpp
  include/hv/widgets/SweepStatusLabel.h src/SweepStatusLabel.cpp
  include/hv/widgets/TimelineWidget.h src/TimelineWidget.cpp
  include/hv/widgets/ViewGallery.h src/ViewGallery.cpp
  include/hv/widgets/ViewInspector.h src/ViewInspector.cpp
)
set_target_properties(hv_widgets PROPERTIES AUTOMOC ON)
target_include_directories(hv_widgets PUBLIC include)
target_link_libraries(hv_widgets PUBLIC hv_core hv_io Qt6::Widgets Qt6::OpenGLWidgets Qt6::Concurrent ${VTK_LIBRARIES})
target_link_libraries(hv_widgets PRIVATE Fontconfig::Fontconfig)
vtk_module_autoinit(TARGETS hv_widgets MODULES ${VTK_LIBRARIES})
hv_target_defaults(hv_widgets)
