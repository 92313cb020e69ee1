# Fuzz smoke test for the case loader (tests/io/fuzz_case_loader.cpp).
# libFuzzer needs clang, while the main build may use gcc, so the harness and the io sources are
# compiled by a separate clang++ command rather than as a normal CMake target. The ctest entry
# runs a bounded session (20000 inputs or 60 s, whichever comes first) seeded from the shipped
# cases and the loader's test data; it is skipped when clang++ or its fuzzer runtime is missing.
find_program(TCSIM_CLANGXX NAMES clang++ clang++-14 clang++-15 clang++-16)
set(_fuzz_exe ${CMAKE_BINARY_DIR}/fuzz_case_loader)
set(_fuzz_work ${CMAKE_BINARY_DIR}/fuzz)

if(TCSIM_CLANGXX)
  # Probe once at configure time: clang without libclang-rt-*-dev cannot link -fsanitize=fuzzer.
  set(_probe ${CMAKE_BINARY_DIR}/CMakeFiles/fuzz_probe.cpp)
  file(WRITE ${_probe} "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${TCSIM_CLANGXX} -fsanitize=fuzzer ${_probe} -o ${CMAKE_BINARY_DIR}/CMakeFiles/fuzz_probe
                  RESULT_VARIABLE _probe_rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT _probe_rc EQUAL 0)
    set(TCSIM_CLANGXX "")
  endif()
endif()

if(TCSIM_CLANGXX)
  file(GLOB _fuzz_io_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/*.cpp)
  file(GLOB _fuzz_io_hdrs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/*.hpp)
  add_custom_command(
    OUTPUT ${_fuzz_exe}
    COMMAND ${TCSIM_CLANGXX} -std=c++20 -O1 -g -fno-omit-frame-pointer
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -I${PROJECT_SOURCE_DIR}/src
            ${PROJECT_SOURCE_DIR}/tests/io/fuzz_case_loader.cpp ${_fuzz_io_srcs}
            -lyaml-cpp -lfmt -o ${_fuzz_exe}
    DEPENDS ${PROJECT_SOURCE_DIR}/tests/io/fuzz_case_loader.cpp ${_fuzz_io_srcs} ${_fuzz_io_hdrs}
    COMMENT "Building fuzz_case_loader with clang (libFuzzer + ASan/UBSan)"
    VERBATIM)
  add_custom_target(fuzz_case_loader ALL DEPENDS ${_fuzz_exe})
  file(MAKE_DIRECTORY ${_fuzz_work}/corpus ${_fuzz_work}/artifacts)
  # The first corpus directory is writable scratch; the seed directories are only read.
  add_test(NAME io.fuzz_case_loader_smoke
           COMMAND ${_fuzz_exe} -runs=20000 -max_total_time=60 -max_len=4096 -timeout=10 -rss_limit_mb=2048
                   -artifact_prefix=${_fuzz_work}/artifacts/ -print_final_stats=1
                   ${_fuzz_work}/corpus ${PROJECT_SOURCE_DIR}/tests/io/data ${PROJECT_SOURCE_DIR}/cases)
  set_tests_properties(io.fuzz_case_loader_smoke PROPERTIES TIMEOUT 180)
else()
  message(STATUS "clang++ with libFuzzer not found: the case-loader fuzz smoke test is skipped")
  add_test(NAME io.fuzz_case_loader_smoke COMMAND ${CMAKE_COMMAND} -E echo "skipped: no clang++ with libFuzzer")
  set_tests_properties(io.fuzz_case_loader_smoke PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endif()
