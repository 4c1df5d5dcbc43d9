# Builds the Debian package into OUT with CPack and checks what apt would install: the programs, the
# private LibTorch copy, the data, the desktop files, and dependencies on the Debian packages of the
# libraries the programs link (found by dpkg-shlibdeps) plus those they load without linking.
# Run by ctest (hv_package_test, labelled slow) with BUILD_DIR, OUT and APP_ID.
cmake_minimum_required(VERSION 3.25)

function(fail message)
  message(FATAL_ERROR "package test: ${message}")
endfunction()

file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND cpack --config ${BUILD_DIR}/CPackConfig.cmake -B ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(GLOB debs ${OUT}/handview_*_amd64.deb)
if(NOT rc EQUAL 0 OR NOT debs)
  fail("cpack exited ${rc}:\n${out}\n${err}")
endif()
list(GET debs 0 deb)

execute_process(COMMAND dpkg-deb --field ${deb} Depends OUTPUT_VARIABLE depends RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  fail("dpkg-deb cannot read ${deb}")
endif()
foreach(package libtorch1.13 libqt6widgets6 libqt6openglwidgets6 libvtk9.1 libopencv-imgcodecs406 libpcl-io1.13
                libmatio11 qt6-qpa-plugins libgl1-mesa-dri)
  if(NOT depends MATCHES "(^|, )${package}( |,|$)")
    fail("${deb} does not depend on ${package}:\n${depends}")
  endif()
endforeach()
if(depends MATCHES "libqt5|libopencv-highgui")
  fail("${deb} depends on Qt 5 or OpenCV's highgui:\n${depends}")
endif()

execute_process(COMMAND dpkg-deb --contents ${deb} OUTPUT_VARIABLE contents)
foreach(file ./usr/bin/handview ./usr/bin/handview-studio ./usr/lib/handview/libtorch_cpu.so
             ./usr/share/handview/models/handview-synth-r18/model.json ./usr/share/handview/demo/recording.json
             ./usr/share/handview/translations/handview_zh_CN.qm ./usr/share/applications/${APP_ID}.desktop
             ./usr/share/metainfo/${APP_ID}.metainfo.xml ./usr/share/icons/hicolor/256x256/apps/${APP_ID}.png
             ./usr/share/doc/handview/copyright)
  string(REPLACE "." "\\." pattern "${file}")
  if(NOT contents MATCHES " ${pattern}")
    fail("${deb} lacks ${file}")
  endif()
endforeach()
message(STATUS "package test: ${deb} is complete")
