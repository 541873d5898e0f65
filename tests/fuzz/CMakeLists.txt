# libFuzzer harnesses (-DIDAPBC_FUZZ=ON, clang only): the spec loader and the
# expression parser, with ASan and UBSan. scripts/fuzz.sh builds and runs them
# on the seed corpus tests/fuzz/corpus plus the shipped specs and
# tests/data/**.toml; what they find goes to tests/data/bad/ with a test.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "IDAPBC_FUZZ needs clang (configure with CXX=clang++ CC=clang)")
endif()
foreach(harness fuzz_spec_loader fuzz_expression)
  add_executable(${harness} ${harness}.cpp)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${harness} PRIVATE idapbc_spec idapbc_warnings)
endforeach()
