# libFuzzer harnesses (UPANEL_FUZZ=ON only; the top-level CMakeLists.txt instruments every
# object). Each harness NAME_fuzzer is built from NAME_fuzzer.cc and registered with CTest
# (label fuzz) as a bounded run from its seed corpus tests/data/fuzz/NAME; new inputs go to
# build-fuzz/corpus/NAME, crashes to build-fuzz/findings/NAME. UPANEL_FUZZ_SECONDS bounds each.
set(UPANEL_FUZZ_SECONDS 60 CACHE STRING "Seconds each harness runs under CTest")
math(EXPR upanel_fuzz_timeout "${UPANEL_FUZZ_SECONDS} * 3 + 60")  # a slow start, a long last input

foreach(name case_loader airfoil motion_table history_table)
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  target_include_directories(${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name}_fuzzer PRIVATE upanel::solver upanel_build_options)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  set(corpus ${PROJECT_BINARY_DIR}/corpus/${name})
  set(findings ${PROJECT_BINARY_DIR}/findings/${name})
  file(MAKE_DIRECTORY ${corpus} ${findings})
  # -rss_limit_mb/-malloc_limit_mb: a reader that lets a small file ask for gigabytes is a
  # finding too. The seed corpus is read only; the first directory receives new inputs.
  add_test(NAME fuzz.${name}
           COMMAND ${name}_fuzzer -max_total_time=${UPANEL_FUZZ_SECONDS} -timeout=10
                   -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1
                   -artifact_prefix=${findings}/ ${corpus}
                   ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz
                       TIMEOUT ${upanel_fuzz_timeout})
endforeach()
target_link_libraries(history_table_fuzzer PRIVATE upanel::fit)
