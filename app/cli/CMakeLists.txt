# handview: the command-line front end.
find_package(CLI11 QUIET)
# Machines without Debian's package (the GPU machine) can point HV_CLI11_INCLUDE_DIR at a copy of the headers.
set(HV_CLI11_INCLUDE_DIR "" CACHE PATH "Folder holding CLI/CLI.hpp, used when find_package(CLI11) fails")
if(NOT CLI11_FOUND)
  if(NOT HV_CLI11_INCLUDE_DIR)
    message(FATAL_ERROR "CLI11 not found: install libcli11-dev or set HV_CLI11_INCLUDE_DIR")
  endif()
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  set_target_properties(CLI11::CLI11 PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${HV_CLI11_INCLUDE_DIR})
endif()
add_executable(handview main.cpp AnalyzeCommand.cpp AnnotationsCommand.cpp BenchCommand.cpp CompareCommand.cpp ConvertCommand.cpp GpuPathOptions.cpp ProgressLine.cpp TrainCommand.cpp ClutterOption.h)
target_link_libraries(handview PRIVATE hv_core hv_io CLI11::CLI11)
hv_program_defaults(handview)
