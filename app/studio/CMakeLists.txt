# handview-studio: a thin application over hv_core, hv_io and hv_widgets.
add_library(hv_studio_lib STATIC MainWindow.cpp Reactions.cpp StudioDocument.cpp MainWindow.h Reactions.h StudioDocument.h)
set_target_properties(hv_studio_lib PROPERTIES AUTOMOC ON)
target_include_directories(hv_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hv_studio_lib PUBLIC hv_widgets)
hv_target_defaults(hv_studio_lib)

add_executable(handview-studio main.cpp)
target_link_libraries(handview-studio PRIVATE hv_studio_lib)
hv_program_defaults(handview-studio)
