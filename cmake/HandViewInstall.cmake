# `cmake --install` puts HandView where Debian expects a desktop tool (GNUInstallDirs), and CPack packs the
# same tree as a .deb (`cpack --config build/release/CPackConfig.cmake -G DEB`):
#   bin/handview, bin/handview-studio
#   lib/handview/libtorch_cpu.so.*      LibTorch without its stray OpenCV entries (HandViewTorch.cmake)
#   share/handview/                     the bundled model, the demo recording, the checkpoint converter and
#                                       the studio's .qm translations, found by hv::InstalledData
#   share/applications, share/metainfo  the desktop entry and its AppStream metainfo
#   share/icons/hicolor                 the icon, as SVG and PNG (scripts/render-icons.sh renders them)
#   share/doc/handview                  README, LICENSE (also as Debian's copyright) and NOTICE
set(HV_APP_ID org.handview.HandView)
set(HV_DATADIR ${CMAKE_INSTALL_DATADIR}/handview)

if(HV_BUILD_CLI)
  install(TARGETS handview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES tools/convert_official_checkpoint.py DESTINATION ${HV_DATADIR}/tools)
endif()
if(HV_BUILD_APPS)
  install(TARGETS handview-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The studio embeds its translations; the installed copies come first (StudioTranslator), so that a
  # translation can be fixed or added without a rebuild.
  file(GLOB _hv_ts_files ${PROJECT_SOURCE_DIR}/translations/*.ts)
  foreach(ts IN LISTS _hv_ts_files)
    get_filename_component(_hv_ts_name ${ts} NAME_WE)
    install(FILES ${PROJECT_BINARY_DIR}/app/studio/${_hv_ts_name}.qm DESTINATION ${HV_DATADIR}/translations)
  endforeach()
  install(FILES resources/linux/${HV_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES resources/linux/${HV_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES resources/icons/${HV_APP_ID}.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(DIRECTORY resources/icons/hicolor/ DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor)
endif()
if(HV_BUILD_CLI OR HV_BUILD_APPS)
  if(HV_TORCH_RUNTIME_LIBRARY)
    install(FILES ${HV_TORCH_RUNTIME_LIBRARY} DESTINATION ${HV_PRIVATE_LIBDIR})
  endif()
  install(DIRECTORY models/handview-synth-r18 DESTINATION ${HV_DATADIR}/models)
  install(DIRECTORY resources/demo/ DESTINATION ${HV_DATADIR}/demo)
  # Debian's place for the licence is share/doc/<package>/copyright.
  install(FILES README.md LICENSE NOTICE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/handview)
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/handview RENAME copyright)
endif()

# The .deb. Its dependencies come from the programs and the private LibTorch copy (dpkg-shlibdeps), plus what
# the programs load without linking it: Qt's platform plugins and the fonts of the translation.
set(CPACK_PACKAGE_NAME handview)
set(CPACK_PACKAGE_VENDOR "The HandView authors")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "3D hand pose from one depth image with virtual view selection")
set(CPACK_PACKAGE_DESCRIPTION "HandView Studio and the handview command line: the hand's point cloud is
rendered from 25 virtual cameras, A2J estimates the joints in every view, a confidence network scores the
views and the best ones are fused into one pose. With a small trained model and a synthetic demo.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_STRIP_FILES TRUE)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "The HandView authors <handview@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-wqy-microhei")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3-torch")
include(CPack)
