# upanel::fit — least-squares fits of run histories (stability derivatives, lift curves, indicial
# responses) with Ceres. Ceres headers are confined to least_squares_fit.cc: every public header
# takes plain std::vector data or a HistoryTable, so consumers compile without Ceres.
find_package(Ceres 2.1 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

file(GLOB UPANEL_FIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(upanel_fit ${UPANEL_FIT_SOURCES})
add_library(upanel::fit ALIAS upanel_fit)
# Headers are included as "fit/...", like "solver/..." elsewhere in the project.
target_include_directories(upanel_fit PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(upanel_fit PRIVATE Ceres::ceres Eigen3::Eigen yaml-cpp)
if(TARGET upanel_build_options)
  target_link_libraries(upanel_fit PRIVATE upanel_build_options)
else()
  target_compile_features(upanel_fit PUBLIC cxx_std_20)
  target_compile_options(upanel_fit PRIVATE -Wall -Wextra)
endif()
