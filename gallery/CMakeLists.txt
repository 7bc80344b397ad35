# Gallery: one folder per paper figure (NN_name/case.yaml + README.md saying what it regenerates
# and what it is compared with). The `gallery` target runs every case at its default resolution
# into build/gallery/NN_name/; CTest runs every case at a coarse resolution (the --set overrides
# below), so a gallery case that stops working fails CI.
set(UPANEL_GALLERY_OUT ${PROJECT_BINARY_DIR}/gallery)
add_custom_target(gallery)

function(upanel_gallery_case dir)
  cmake_parse_arguments(G "" "" "COARSE" ${ARGN})
  set(case ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/case.yaml)
  add_custom_target(gallery_${dir}
    COMMAND $<TARGET_FILE:upanel> run ${case} --out ${UPANEL_GALLERY_OUT}/${dir}
    DEPENDS upanel
    COMMENT "gallery: ${dir}"
    VERBATIM)
  add_dependencies(gallery gallery_${dir})
  if(UPANEL_BUILD_TESTS)
    set(sets)
    foreach(s IN LISTS G_COARSE)
      list(APPEND sets --set ${s})
    endforeach()
    add_test(NAME gallery.${dir}.coarse
      COMMAND $<TARGET_FILE:upanel> run ${case} --out ${PROJECT_BINARY_DIR}/gallery_coarse/${dir}
              --quiet ${sets})
    set_tests_properties(gallery.${dir}.coarse PROPERTIES LABELS gallery TIMEOUT 300)
  endif()
endfunction()

if(TARGET upanel)
  upanel_gallery_case(03_impulsive_start_2d COARSE simulation.steps=60 geometry.panels=60)
  upanel_gallery_case(03_impulsive_start_ar6 COARSE simulation.steps=12
    geometry.0.wing.chordwise_panels=6 geometry.0.wing.spanwise_panels=4)
  upanel_gallery_case(10_heave_ar4 COARSE simulation.steps=20
    geometry.0.wing.chordwise_panels=6 geometry.0.wing.spanwise_panels=4)
  upanel_gallery_case(12_pitch_naca0012_2d COARSE simulation.steps=80 geometry.panels=60)
endif()
