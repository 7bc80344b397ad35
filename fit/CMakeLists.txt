# upanel::fit — least-squares fits of run histories (stability derivatives, lift curves, indicial
# responses) with Ceres. Ceres headers are confined to least_squares_fit.cc: every public header
# takes plain std::vector data or a HistoryTable, so consumers compile without Ceres.
# Run folders are read through upanel::solver: case.yaml by its case loader, history.csv by its
# CSV reader, the column names from its output schema; reports go through its JSON writer.
find_package(Ceres 2.1 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

file(GLOB UPANEL_FIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(upanel_fit ${UPANEL_FIT_SOURCES})
add_library(upanel::fit ALIAS upanel_fit)
# Headers are included as "fit/...", like "solver/..." elsewhere in the project.
target_include_directories(upanel_fit PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(upanel_fit PUBLIC upanel::solver PRIVATE Ceres::ceres Eigen3::Eigen upanel_build_options)
