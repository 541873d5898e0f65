# libFuzzer harnesses (-DIDAPBC_FUZZ=ON, clang only): the spec loader and the
# expression parser, with ASan and UBSan. They are built in the sanitizer
# build (IDAPBC_FUZZ implies IDAPBC_SANITIZE); scripts/fuzz.sh runs them on the
# seed corpus tests/fuzz/corpus plus the shipped specs and tests/data/**.toml;
# what they find goes to tests/data/bad/ with a test.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "IDAPBC_FUZZ needs clang (configure with CXX=clang++ CC=clang)")
endif()
# Coverage for the fuzzer's guidance in what the harnesses exercise: the spec
# stage (toml++ is compiled into it, header-only, in this build). The other
# stages stay as the sanitizer build makes them.
target_compile_options(idapbc_spec PRIVATE -fsanitize=fuzzer-no-link)
foreach(harness fuzz_spec_loader fuzz_expression)
  add_executable(${harness} ${harness}.cpp)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${harness} PRIVATE idapbc_spec idapbc_warnings)
endforeach()
