# `cmake --install` into a staging folder, then the installed programs on the installed demo.
add_test(NAME hv_install_test
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSTAGE=${CMAKE_CURRENT_BINARY_DIR}/stage
                 -DBINDIR=${CMAKE_INSTALL_BINDIR} -DDATADIR=${CMAKE_INSTALL_DATADIR} -DPRIVATE_LIBDIR=${HV_PRIVATE_LIBDIR}
                 -DAPP_ID=${HV_APP_ID} "-DLAUNCHER=${CMAKE_CROSSCOMPILING_EMULATOR}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallTest.cmake)
set_tests_properties(hv_install_test PROPERTIES LABELS "install" TIMEOUT 600)

# The .deb that CPack builds from the same install rules: its contents and its dependencies.
add_test(NAME hv_package_test
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/package
                 -DAPP_ID=${HV_APP_ID} -P ${CMAKE_CURRENT_SOURCE_DIR}/PackageTest.cmake)
set_tests_properties(hv_package_test PROPERTIES LABELS "install;slow" TIMEOUT 900)
