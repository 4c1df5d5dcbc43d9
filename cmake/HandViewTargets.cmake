# Compile settings shared by every HandView target: warnings as errors for our own code only.
function(hv_target_defaults target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Werror -Wno-unused-parameter>)
  if(HV_FUZZ)
    # libFuzzer's coverage, ASan and UBSan in every library, not only in the targets: the parsers live in
    # hv_core and hv_io. UBSan must not recover, or the fuzzer would not see its reports as findings. The
    # fuzz targets add the fuzzer's main (tests/fuzz).
    target_compile_options(${target} PRIVATE
      $<$<COMPILE_LANGUAGE:CXX>:-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer>)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(HV_SANITIZE)
    # GCC's maybe-uninitialized analysis misfires on ASan-instrumented code (libstdc++'s <regex>, at -O1);
    # the release build keeps the warning.
    target_compile_options(${target} PRIVATE
      $<$<COMPILE_LANGUAGE:CXX>:-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined>
      $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU>>:-Wno-maybe-uninitialized>)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
