# SPDX-License-Identifier: BSD-3-Clause
# NRTRACK_FUZZ: instrument the whole build for libFuzzer, with AddressSanitizer and
# UndefinedBehaviorSanitizer (docs/fuzzing.md). The libraries need the coverage instrumentation
# too, not only the fuzz targets: it is their branches the fuzzer steers by. tests/fuzz then
# builds one fuzz_<name> executable per target. Clang only (GCC has no libFuzzer); anything
# missing is a warning and a build without fuzz targets. Sets NRTRACK_FUZZ_ENABLED.
set(NRTRACK_FUZZ_ENABLED OFF)
if(NOT NRTRACK_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(WARNING "NRTRACK_FUZZ needs clang (CC=clang CXX=clang++; the Debian packages clang and "
                  "libfuzzer-14-dev), not ${CMAKE_CXX_COMPILER_ID}: no fuzz targets are built")
  return()
endif()
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }
]] NRTRACK_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT NRTRACK_HAVE_LIBFUZZER)
  message(WARNING "NRTRACK_FUZZ: clang cannot link -fsanitize=fuzzer; install the Debian package "
                  "libfuzzer-14-dev (then delete NRTRACK_HAVE_LIBFUZZER from the cache): no fuzz targets are built")
  return()
endif()
set(NRTRACK_FUZZ_ENABLED ON)
# -fno-sanitize-recover: every UBSan report aborts, so libFuzzer keeps it as a crash.
# _GLIBCXX_ASSERTIONS: libstdc++ checks operator[], front() and back() on empty containers,
# which ASan cannot see inside a vector's spare capacity.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                    -fno-omit-frame-pointer -D_GLIBCXX_ASSERTIONS)
add_link_options(-fsanitize=address,undefined)
