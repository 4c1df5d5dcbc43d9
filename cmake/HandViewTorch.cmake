# Finds LibTorch and, on Debian, keeps its stray OpenCV (and through highgui, Qt 5) dependencies out of
# our processes: Debian's libtorch_cpu.so lists OpenCV libraries as NEEDED although torch uses none of
# their symbols, and opencv_highgui loads Qt 5 next to our Qt 6. We link against the system library but
# run against a copy without those entries, found first through an RPATH (not RUNPATH, so it also
# applies to libtorch.so's own dependency on libtorch_cpu).
find_package(Torch REQUIRED)

set(HV_TORCH_RUNTIME_DIR "")
set(HV_TORCH_RUNTIME_LIBRARY "")  # the patched copy, which `cmake --install` puts in lib/handview
find_library(HV_TORCH_CPU_LIBRARY torch_cpu HINTS ${TORCH_INSTALL_PREFIX}/lib NO_CACHE)
find_program(HV_PATCHELF patchelf)
if(HV_TORCH_CPU_LIBRARY AND HV_PATCHELF)
  execute_process(COMMAND ${HV_PATCHELF} --print-needed ${HV_TORCH_CPU_LIBRARY}
                  OUTPUT_VARIABLE _hv_needed OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REGEX MATCHALL "libopencv_[^\n]+" _hv_opencv "${_hv_needed}")
  if(_hv_opencv)
    execute_process(COMMAND ${HV_PATCHELF} --print-soname ${HV_TORCH_CPU_LIBRARY}
                    OUTPUT_VARIABLE _hv_soname OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(HV_TORCH_RUNTIME_DIR ${CMAKE_BINARY_DIR}/torch-runtime)
    set(_hv_copy ${HV_TORCH_RUNTIME_DIR}/${_hv_soname})
    if(NOT EXISTS ${_hv_copy} OR ${HV_TORCH_CPU_LIBRARY} IS_NEWER_THAN ${_hv_copy})
      file(MAKE_DIRECTORY ${HV_TORCH_RUNTIME_DIR})
      file(COPY_FILE ${HV_TORCH_CPU_LIBRARY} ${_hv_copy}.tmp)
      set(_hv_args)
      foreach(lib IN LISTS _hv_opencv)
        list(APPEND _hv_args --remove-needed ${lib})
      endforeach()
      execute_process(COMMAND ${HV_PATCHELF} ${_hv_args} ${_hv_copy}.tmp RESULT_VARIABLE _hv_rc)
      if(NOT _hv_rc EQUAL 0)
        message(FATAL_ERROR "patchelf could not strip OpenCV from ${HV_TORCH_CPU_LIBRARY}")
      endif()
      file(RENAME ${_hv_copy}.tmp ${_hv_copy})
    endif()
    set(HV_TORCH_RUNTIME_LIBRARY ${_hv_copy})
    message(STATUS "HandView: running against ${_hv_copy} without its OpenCV dependencies")
  endif()
endif()

# Every HandView program links through this so that it finds the patched copy first: in the build tree from
# torch-runtime/, installed from lib/handview beside its bin/ (a relative RPATH, so the installed tree or the
# package may live under any prefix).
file(RELATIVE_PATH _hv_private_lib_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/handview)
set(HV_PRIVATE_LIBDIR ${CMAKE_INSTALL_LIBDIR}/handview)
function(hv_program_defaults target)
  hv_target_defaults(${target})
  if(HV_TORCH_RUNTIME_DIR)
    set_property(TARGET ${target} APPEND PROPERTY BUILD_RPATH ${HV_TORCH_RUNTIME_DIR})
    set_property(TARGET ${target} PROPERTY INSTALL_RPATH "$ORIGIN/${_hv_private_lib_from_bindir}")
    target_link_options(${target} PRIVATE -Wl,--disable-new-dtags)
  endif()
endfunction()
