cmake_minimum_required(VERSION 3.25)
project(upanel VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the solver is numerical code and the tests run real cases.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
option(UPANEL_NATIVE "Tune for the build machine (-march=native); off for portable binaries" OFF)
option(UPANEL_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
# The libFuzzer harnesses of tests/fuzz, in a build tree of their own (tools/fuzz.sh makes
# build-fuzz/): every object is compiled with coverage instrumentation, AddressSanitizer and
# UndefinedBehaviorSanitizer, which only clang provides. Such a tree builds the solver, the fit
# library and the harnesses, not the command, the renderer or the GoogleTest suites.
option(UPANEL_FUZZ "Build the libFuzzer harnesses (needs CMAKE_CXX_COMPILER=clang++)" OFF)
# Everything (libraries, command, tests) with AddressSanitizer and UndefinedBehaviorSanitizer,
# in a build tree of its own (tools/sanitize.sh makes build-asan/). GCC or clang.
option(UPANEL_SANITIZE "Build with -fsanitize=address,undefined" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

# Options every upanel target shares: C++20, warnings, optional native tuning.
add_library(upanel_build_options INTERFACE)
target_compile_features(upanel_build_options INTERFACE cxx_std_20)
target_compile_options(upanel_build_options INTERFACE -Wall -Wextra)
if(UPANEL_NATIVE)
  target_compile_options(upanel_build_options INTERFACE -march=native)
endif()

if(UPANEL_SANITIZE AND NOT UPANEL_FUZZ)
  # Directory-wide, so every target is checked; a report aborts the test that made it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Hidden symbols, so that the libraries' and tests' Eigen instantiations are not exported to
  # libgmsh, which was built with the same Eigen but without a sanitizer. Under ASan Eigen gives
  # up trusting malloc's alignment (__SANITIZE_ADDRESS__) and offsets its blocks; a libgmsh call
  # bound to our instantiation then freed one such block with plain free(), a bad-free ASan caught
  # in the tests that mesh with the Gmsh library (GmshMadeMesh.*). Builds without a sanitizer
  # allocate alike on both sides.
  add_compile_options(-fvisibility=hidden -fvisibility-inlines-hidden)
endif()

if(UPANEL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "UPANEL_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++, or run tools/fuzz.sh")
  endif()
  # Directory-wide, so the libraries the harnesses call are instrumented too. A sanitizer
  # report aborts (no recovery), which is what makes libFuzzer keep the input.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  set(UPANEL_BUILD_TESTS OFF)
endif()

if(UPANEL_BUILD_TESTS OR UPANEL_FUZZ)
  enable_testing()
endif()

add_subdirectory(solver)
add_subdirectory(fit)     # before tools: the upanel command links it when present
if(UPANEL_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(render)  # likewise
add_subdirectory(tools)
add_subdirectory(gallery)

if(UPANEL_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
