# handview: the command-line front end.
find_package(CLI11 REQUIRED)
add_executable(handview main.cpp ProgressLine.cpp TrainCommand.cpp)
target_link_libraries(handview PRIVATE hv_core hv_io CLI11::CLI11)
hv_program_defaults(handview)
