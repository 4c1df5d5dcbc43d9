# hv_widgets: Qt 6 widgets, with VTK hosted in our own QOpenGLWidget (never VTK's Qt 5 module).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGLWidgets)
find_package(MPI QUIET COMPONENTS C)  # Debian's VTK config looks for it
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonTransforms FiltersSources
  RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType)

add_library(hv_widgets STATIC
  include/hv/widgets/VtkViewWidget.h
  src/VtkViewWidget.cpp
  src/PointCloudLayer.cpp
  src/CameraRigLayer.cpp
  src/SkeletonLayer.cpp
)
set_target_properties(hv_widgets PROPERTIES AUTOMOC ON)
target_include_directories(hv_widgets PUBLIC include)
target_link_libraries(hv_widgets PUBLIC hv_core hv_io Qt6::Widgets Qt6::OpenGLWidgets ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS hv_widgets MODULES ${VTK_LIBRARIES})
hv_target_defaults(hv_widgets)
