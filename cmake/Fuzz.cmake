# SPDX-License-Identifier: MIT
# PENUMBRA_FUZZ=ON (clang only): every C++ target of this build is compiled with coverage
# instrumentation for libFuzzer plus ASan and UBSan, so the engine libraries the fuzz targets in
# tests/fuzz link are instrumented too. UBSan aborts on the first report, so libFuzzer sees it.
if(PENUMBRA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PENUMBRA_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang (tools/fuzz.sh does)")
  endif()
  add_compile_options(
    "$<$<COMPILE_LANGUAGE:CXX>:-fsanitize=fuzzer-no-link,address,undefined>"
    "$<$<COMPILE_LANGUAGE:CXX>:-fno-sanitize-recover=undefined>"
    "$<$<COMPILE_LANGUAGE:CXX>:-fno-omit-frame-pointer>")
  add_link_options(-fsanitize=address,undefined)
endif()
