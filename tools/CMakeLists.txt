# The upanel command and the bench command.
file(GLOB UPANEL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
if(UPANEL_CLI_SOURCES)
  add_executable(upanel ${UPANEL_CLI_SOURCES})
  target_link_libraries(upanel PRIVATE upanel::solver upanel_build_options CLI11::CLI11 OpenMP::OpenMP_CXX)
endif()

add_executable(upanel-bench bench/upanel_bench.cc)
target_link_libraries(upanel-bench PRIVATE upanel::solver upanel_build_options OpenMP::OpenMP_CXX)
