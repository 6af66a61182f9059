# Instrumented builds, each in its own build folder:
#   JOINTSIM_SANITIZE=ON  ASan + UBSan, every error fatal (scripts/test --sanitize, build-sanitize/)
#   JOINTSIM_FUZZ=ON      the same plus libFuzzer's coverage, clang only (scripts/fuzz, build-fuzz/)
#   JOINTSIM_TSAN=ON      ThreadSanitizer (scripts/test --tsan, build-tsan/)
option(JOINTSIM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(JOINTSIM_TSAN "Build with -fsanitize=thread" OFF)
option(JOINTSIM_FUZZ "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)

if(JOINTSIM_SANITIZE OR JOINTSIM_FUZZ)
  set(JOINTSIM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
                               -fno-omit-frame-pointer)
  add_compile_options(${JOINTSIM_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

if(JOINTSIM_TSAN)
  if(JOINTSIM_SANITIZE OR JOINTSIM_FUZZ)
    message(FATAL_ERROR "JOINTSIM_TSAN cannot be combined with ASan (JOINTSIM_SANITIZE, JOINTSIM_FUZZ)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(JOINTSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "JOINTSIM_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
