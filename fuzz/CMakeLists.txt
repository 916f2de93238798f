# libFuzzer harnesses (BULLGEAR_FUZZ=ON, clang only; see scripts/fuzz.sh). Every library of the build
# is instrumented with -fsanitize=fuzzer-no-link,address,undefined by the top-level CMakeLists.txt.
function(bullgear_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES UNITY_BUILD OFF)  # fuzz_cli_options adds the CLI's options.cpp
  target_compile_definitions(fuzz_${name} PRIVATE BULLGEAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()
bullgear_fuzzer(json common)
bullgear_fuzzer(bearing bearing_fd)
bullgear_fuzzer(case gear_dyn)
bullgear_fuzzer(table tables)
bullgear_fuzzer(checkpoint gear_dyn)
bullgear_fuzzer(cli_options common)
bullgear_fuzzer(vary_free design)
target_sources(fuzz_cli_options PRIVATE ${PROJECT_SOURCE_DIR}/tools/bullgear/options.cpp)
