# Installs the build into STAGE (a fresh prefix) and checks what a user of the package gets: every file in
# its place, the desktop entry and the metainfo valid, programs that run against the private LibTorch copy
# and find the installed model and demo. Run by ctest (hv_install_test) with BUILD_DIR, STAGE, BINDIR,
# DATADIR, PRIVATE_LIBDIR and APP_ID; LAUNCHER (a list, may be empty) goes before the studio, as before every
# test program (tests/CMakeLists.txt: the sanitizers' Mesa driver preload).
cmake_minimum_required(VERSION 3.25)

function(fail)
  string(JOIN "" message ${ARGN})
  message(FATAL_ERROR "install test: ${message}")
endfunction()

# Runs a command; fails unless it exits 0. The output goes to OUT_VAR.
function(run_ok out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(JOIN " " line ${ARGN})
    fail("${line} exited ${rc}:\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${STAGE})
run_ok(ignored ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${STAGE})
file(REAL_PATH ${STAGE} STAGE)
set(data ${STAGE}/${DATADIR})
set(bin ${STAGE}/${BINDIR})

# Every file where Debian expects it.
set(expected
  ${bin}/handview
  ${bin}/handview-studio
  ${data}/handview/models/handview-synth-r18/model.json
  ${data}/handview/models/handview-synth-r18/teacher.safetensors
  ${data}/handview/models/handview-synth-r18/student.safetensors
  ${data}/handview/demo/recording.json
  ${data}/handview/tools/convert_official_checkpoint.py
  ${data}/handview/translations/handview_zh_CN.qm
  ${data}/applications/${APP_ID}.desktop
  ${data}/metainfo/${APP_ID}.metainfo.xml
  ${data}/icons/hicolor/scalable/apps/${APP_ID}.svg
  ${data}/doc/handview/copyright
  ${data}/doc/handview/NOTICE)
foreach(size 16 22 24 32 48 64 128 256)
  list(APPEND expected ${data}/icons/hicolor/${size}x${size}/apps/${APP_ID}.png)
endforeach()
foreach(file IN LISTS expected)
  if(NOT EXISTS ${file})
    fail("${file} was not installed")
  endif()
endforeach()
file(GLOB demo_frames ${data}/handview/demo/depth/*.png)
list(LENGTH demo_frames demo_count)
if(NOT demo_count EQUAL 150)
  fail("the installed demo has ${demo_count} depth frames, not 150")
endif()

# The desktop entry and the metainfo as the desktop and software centres read them.
run_ok(ignored desktop-file-validate ${data}/applications/${APP_ID}.desktop)
run_ok(ignored appstreamcli validate --no-net ${data}/metainfo/${APP_ID}.metainfo.xml)

# The programs run against the private LibTorch copy through a relative RPATH, never the build tree.
foreach(program handview handview-studio)
  run_ok(dynamic readelf -d ${bin}/${program})
  if(NOT dynamic MATCHES "\\$ORIGIN/\\.\\./${PRIVATE_LIBDIR}" OR dynamic MATCHES "${BUILD_DIR}")
    fail("${program}'s RPATH is not only \$ORIGIN/../${PRIVATE_LIBDIR}:\n${dynamic}")
  endif()
endforeach()
file(GLOB private_torch ${STAGE}/${PRIVATE_LIBDIR}/libtorch_cpu.so*)
if(private_torch)
  run_ok(libraries ldd ${bin}/handview-studio)
  if(NOT libraries MATCHES "libtorch_cpu[^\n]*=> ${STAGE}/(${BINDIR}/\\.\\./)?${PRIVATE_LIBDIR}/")
    fail("handview-studio does not load the private libtorch_cpu:\n${libraries}")
  endif()
  if(libraries MATCHES "libQt5")
    fail("handview-studio loads Qt 5:\n${libraries}")
  endif()
endif()

# The installed CLI finds the installed model and demo by itself (no HANDVIEW_MODEL, no source tree).
unset(ENV{HANDVIEW_MODEL})
run_ok(version ${bin}/handview --version)
if(NOT version MATCHES "bundled model  ${data}/handview/models/handview-synth-r18\n" OR
   NOT version MATCHES "demo recording ${data}/handview/demo\n")
  fail("handview --version does not name the installed model and demo:\n${version}")
endif()
run_ok(info ${bin}/handview info ${data}/handview/demo --json)
if(NOT info MATCHES "\"frames\": 150")
  fail("handview info on the installed demo:\n${info}")
endif()
run_ok(model ${bin}/handview info ${data}/handview/models/handview-synth-r18 --json)
if(model MATCHES "\"random_weights\": true" OR NOT model MATCHES "\"kind\": \"model bundle\"")
  fail("handview info on the installed model:\n${model}")
endif()
run_ok(analyzed ${bin}/handview analyze ${data}/handview/demo --frames 0:3 --device cpu --json --quiet)
string(JSON frames GET "${analyzed}" frames)
string(JSON failed GET "${analyzed}" failed_frames)
string(JSON error GET "${analyzed}" mean_error_mm)
string(JSON model_name GET "${model}" name)
string(JSON analyzed_model GET "${analyzed}" model)
if(NOT frames EQUAL 3 OR NOT failed EQUAL 0 OR NOT analyzed_model STREQUAL model_name)
  fail("handview analyze on 3 installed demo frames:\n${analyzed}")
endif()
# The bundled model is good to about 10 mm on its synthetic hands; random weights would be far off.
if(error GREATER 30)
  fail("handview analyze: mean error ${error} mm on the demo, the installed model did not load")
endif()

# The installed studio starts on the installed demo, in the installed translation (needs an X server).
if(DEFINED ENV{DISPLAY})
  set(shot ${STAGE}/studio.png)
  set(ENV{XDG_CONFIG_HOME} ${STAGE}/config)
  run_ok(ignored ${LAUNCHER} ${bin}/handview-studio --screenshot ${shot} --size 1024x640 --language zh_CN ${data}/handview/demo)
  file(SIZE ${shot} shot_bytes)
  if(shot_bytes LESS 10000)
    fail("the installed studio's screenshot ${shot} is empty")
  endif()
else()
  message(STATUS "install test: no DISPLAY, the installed studio was not started")
endif()
message(STATUS "install test: ${STAGE} holds a working installation")
