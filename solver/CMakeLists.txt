# upanel::solver — geometry, kinematics, kernels, wake, linear system, loads, simulation, case files.
# Sources are picked up per module folder; one class per file, named after it.
# nlohmann-json is public: case_io/json_text.h hands out its Json type (summary.json, fit reports).
find_package(nlohmann_json 3 REQUIRED)
file(GLOB UPANEL_SOLVER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cc)
add_library(upanel_solver ${UPANEL_SOLVER_SOURCES})
add_library(upanel::solver ALIAS upanel_solver)
target_include_directories(upanel_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(upanel_solver
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE upanel_build_options OpenMP::OpenMP_CXX yaml-cpp)
target_compile_definitions(upanel_solver PUBLIC UPANEL_VERSION="${PROJECT_VERSION}")
# The SIMD kernels are dispatched at run time (kernels/target_lanes.h). Without contraction into
# FMA every dispatched version rounds alike, so a run gives the same bits on any x86-64 CPU;
# without errno from sqrt (never read) and floating-point traps (never enabled) the square roots
# and the guarded division vectorise.
set_source_files_properties(kernels/vortex_segment_arrays.cc influence/taylor_coefficients.cc
  influence/tree_evaluator.cc
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")
# Gmsh (Debian libgmsh-dev, no CMake package of its own) reads imported .msh meshes
# (case_io/msh_reader.h); without it a case's `mesh:` entry is refused with a message.
find_path(UPANEL_GMSH_INCLUDE_DIR gmsh.h)
find_library(UPANEL_GMSH_LIBRARY gmsh)
if(UPANEL_GMSH_INCLUDE_DIR AND UPANEL_GMSH_LIBRARY)
  target_compile_definitions(upanel_solver PUBLIC UPANEL_HAVE_GMSH)
  target_include_directories(upanel_solver PRIVATE ${UPANEL_GMSH_INCLUDE_DIR})
  target_link_libraries(upanel_solver PRIVATE ${UPANEL_GMSH_LIBRARY})
  message(STATUS "upanel: Gmsh mesh import with ${UPANEL_GMSH_LIBRARY}")
else()
  message(STATUS "upanel: no Gmsh (libgmsh-dev): mesh import off")
endif()
