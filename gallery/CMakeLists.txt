# Gallery: one folder per paper figure (NN_name/case.yaml + README.md saying what it regenerates
# and what it is compared with). The `gallery` target runs every case at its default resolution
# into build/gallery/NN_name/, then its fit where the figure yields a derivative; CTest runs every
# case at a coarse resolution (the COARSE --set overrides), and the fit where the coarse run has
# enough data (COARSE_FIT), so a gallery case that stops working fails CI.
set(UPANEL_GALLERY_OUT ${PROJECT_BINARY_DIR}/gallery)
set(UPANEL_GALLERY_DIRS)

function(upanel_gallery_case dir)
  cmake_parse_arguments(G "COARSE_FIT" "" "COARSE;FIT;RUN;REFERENCES" ${ARGN})
  set(case ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/case.yaml)
  set(out ${UPANEL_GALLERY_OUT}/${dir})
  set(fit_command)
  if(G_FIT)
    set(fit_command COMMAND $<TARGET_FILE:upanel> fit ${G_FIT} ${out} --out ${out})
  endif()
  set(render_command)
  if(TARGET upanel::render)
    set(refs)
    foreach(r IN LISTS G_REFERENCES)
      list(APPEND refs --reference ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${r})
    endforeach()
    set(render_command COMMAND $<TARGET_FILE:upanel> render ${out} ${refs})
  endif()
  add_custom_target(gallery_${dir}
    COMMAND $<TARGET_FILE:upanel> run ${case} --out ${out} ${G_RUN}
    ${fit_command}
    ${render_command}
    DEPENDS upanel
    COMMENT "gallery: ${dir}"
    VERBATIM)
  set(UPANEL_GALLERY_DIRS ${UPANEL_GALLERY_DIRS} ${dir} PARENT_SCOPE)
  if(UPANEL_BUILD_TESTS)
    set(sets)
    foreach(s IN LISTS G_COARSE)
      list(APPEND sets --set ${s})
    endforeach()
    set(coarse_out ${PROJECT_BINARY_DIR}/gallery_coarse/${dir})
    add_test(NAME gallery.${dir}.coarse
      COMMAND $<TARGET_FILE:upanel> run ${case} --out ${coarse_out} --quiet ${sets})
    set_tests_properties(gallery.${dir}.coarse PROPERTIES LABELS gallery TIMEOUT 300
      FIXTURES_SETUP gallery_${dir})
    if(G_FIT AND G_COARSE_FIT)
      add_test(NAME gallery.${dir}.coarse_fit
        COMMAND $<TARGET_FILE:upanel> fit ${G_FIT} ${coarse_out} --out ${coarse_out})
      set_tests_properties(gallery.${dir}.coarse_fit PROPERTIES LABELS gallery TIMEOUT 120
        FIXTURES_REQUIRED gallery_${dir})
    endif()
  endif()
endfunction()

if(TARGET upanel)
  set(vtk)
  if(TARGET upanel::render)
    set(vtk --vtk --every 10)  # 3-D cases: a VTK series for ParaView and the Cp/wake view
  endif()
  upanel_gallery_case(03_impulsive_start_2d
    COARSE simulation.steps=100 simulation.time_step=0.1 geometry.panels=60
    FIT indicial --s-min 1 COARSE_FIT
    REFERENCES reference_wagner_cl.csv)
  upanel_gallery_case(03_impulsive_start_ar6
    COARSE simulation.steps=12 geometry.0.wing.chordwise_panels=6 geometry.0.wing.spanwise_panels=4
    FIT indicial --s-min 2
    RUN ${vtk}
    REFERENCES reference_tuck_steady.csv reference_wagner_phi.csv reference_jones_ar6.csv)
  # Figs. 4-5: the canard-wing-body aircraft. Fig. 4, the impulsive start (per-component CL in
  # the history charts, frames a wing chord apart); Fig. 5, its panel model from three sides
  # (one step of the same case) and the mesh for Gmsh and ParaView (`upanel mesh`).
  set(aircraft_views)
  if(TARGET upanel::render)
    set(aircraft_views --vtk --every 20 --images)
  endif()
  # 04's case is the aircraft of 05, 11 and 13 too; its coarse mesh is theirs.
  set(aircraft_case ${CMAKE_CURRENT_SOURCE_DIR}/04_aircraft_impulsive_start/case.yaml)
  set(aircraft_coarse_mesh geometry.0.fuselage.axial_panels=8
    geometry.0.fuselage.circumferential_panels=12 geometry.1.wing.chordwise_panels=4
    geometry.1.wing.spanwise_panels=3 geometry.2.wing.chordwise_panels=4
    geometry.2.wing.spanwise_panels=3)
  upanel_gallery_case(04_aircraft_impulsive_start
    COARSE simulation.steps=6 ${aircraft_coarse_mesh}
    RUN ${aircraft_views})
  set(dir 05_aircraft_geometry)
  set(case ${aircraft_case})
  set(out ${UPANEL_GALLERY_OUT}/${dir})
  set(view_commands)
  if(TARGET upanel::render)
    set(view_commands
      COMMAND $<TARGET_FILE:upanel> run ${case} --out ${out}/views --quiet
        --set simulation.steps=1 --vtk --every 1
      COMMAND $<TARGET_FILE:upanel> render ${out}/views --vtk --view top
      COMMAND $<TARGET_FILE:upanel> render ${out}/views --vtk --view front
      COMMAND $<TARGET_FILE:upanel> render ${out}/views --vtk --view side
      COMMAND $<TARGET_FILE:upanel> render ${out}/views --vtk --view iso
      # The transpiration patches by v_N: the inlet from ahead, the exhaust from behind.
      COMMAND $<TARGET_FILE:upanel> render ${out}/views --vtk --colour-by vn --view front
      COMMAND $<TARGET_FILE:upanel> render ${out}/views --vtk --colour-by vn
        --camera 14,-5,3.5,3,0,0)
    set(UPANEL_GALLERY_INDEX_${dir} ${dir}/views)
  endif()
  add_custom_target(gallery_${dir}
    COMMAND $<TARGET_FILE:upanel> mesh ${case} --out ${out}/mesh
    ${view_commands}
    DEPENDS upanel
    COMMENT "gallery: ${dir}"
    VERBATIM)
  list(APPEND UPANEL_GALLERY_DIRS ${dir})
  if(UPANEL_BUILD_TESTS)
    add_test(NAME gallery.${dir}.mesh
      COMMAND $<TARGET_FILE:upanel> mesh ${case} --out ${PROJECT_BINARY_DIR}/gallery_coarse/${dir})
    set_tests_properties(gallery.${dir}.mesh PROPERTIES LABELS gallery TIMEOUT 120
      PASS_REGULAR_EXPRESSION "closed surface fuselage \\+ canard \\+ wing")
  endif()

  # Figs. 11 and 13: the same aircraft in heave (h/c = 0.1, k = 0.5, 28 steps a cycle as the
  # paper) and pitching about its assumed centre of gravity (the moment point, x = 4.2 m;
  # 10 +- 2 deg, k = 0.2, 112 steps a cycle: at 56, V dt = 0.57 m is twice the 0.27 m from the
  # wing's root trailing edge to the shedding base, and the wing's and the base's first rows
  # meet behind it, a node flung at step 1), five and four cycles, with their fits.
  set(heave_sets --set "motion.heave={amplitude: 0.2039, reduced_frequency: 0.5}"
    --set simulation.steps=140 --set simulation.time_step=0.45755053004782775)
  set(pitch_sets --set "motion.pitch={mean_deg: 0, amplitude_deg: 2, reduced_frequency: 0.2}"
    --set "motion.pivot=[4.2, 0, 0]" --set simulation.steps=450
    --set simulation.time_step=0.28596908127989235)
  set(aircraft_coarse --set simulation.steps=8)
  foreach(s IN LISTS aircraft_coarse_mesh)
    list(APPEND aircraft_coarse --set ${s})
  endforeach()
  set(aircraft_columns --column CL_wind --column CL_wind[wing] --column CL_wind[canard]
    --column CL_wind[fuselage])
  foreach(figure 11_aircraft_heave 13_aircraft_pitch)
    set(out ${UPANEL_GALLERY_OUT}/${figure})
    if(figure STREQUAL 11_aircraft_heave)
      set(sets ${heave_sets})
      set(fit_command COMMAND $<TARGET_FILE:upanel> fit heave ${out} ${aircraft_columns}
        --cycles-skip 2 --out ${out})
    else()
      set(sets ${pitch_sets})
      set(fit_command COMMAND $<TARGET_FILE:upanel> fit pitch-damping ${out} --cycles-skip 1
        --out ${out})
    endif()
    set(render_command)
    set(views)
    if(TARGET upanel::render)
      set(views --vtk --every 28 --images)
      set(render_command COMMAND $<TARGET_FILE:upanel> render ${out})
      # Fig. 11 sets the wake picture into the lift history (the paper's inset).
      if(figure STREQUAL 11_aircraft_heave)
        list(APPEND render_command --inset)
      endif()
    endif()
    add_custom_target(gallery_${figure}
      COMMAND $<TARGET_FILE:upanel> run ${aircraft_case} --out ${out} --quiet ${sets} ${views}
      ${fit_command}
      ${render_command}
      DEPENDS upanel
      COMMENT "gallery: ${figure}"
      VERBATIM)
    list(APPEND UPANEL_GALLERY_DIRS ${figure})
    if(UPANEL_BUILD_TESTS)
      add_test(NAME gallery.${figure}.coarse
        COMMAND $<TARGET_FILE:upanel> run ${aircraft_case}
          --out ${PROJECT_BINARY_DIR}/gallery_coarse/${figure} --quiet ${sets} ${aircraft_coarse})
      set_tests_properties(gallery.${figure}.coarse PROPERTIES LABELS gallery TIMEOUT 300)
    endif()
  endforeach()

  upanel_gallery_case(06_rotor_start
    COARSE simulation.steps=9 simulation.time_step=0.0013333333333333333
    geometry.0.rotor.chordwise_panels=6 geometry.0.rotor.spanwise_panels=6
    RUN --vtk --every 9)
  # Figs. 7-9: the Caradonna-Tung rotor in developed hover (ten revolutions, about 30 s each on
  # two cores); coarse: one revolution on 6 x 6 panels a blade.
  set(rotor_coarse simulation.steps=36 geometry.0.rotor.chordwise_panels=6
    geometry.0.rotor.spanwise_panels=6)
  upanel_gallery_case(07_rotor_spanwise_cl
    COARSE ${rotor_coarse}
    REFERENCES reference_caradonna_tung_cl.csv)
  set(wake_views)
  if(TARGET upanel::render)
    set(wake_views --vtk --every 36 --images --view front)  # a front-view frame each revolution
  endif()
  upanel_gallery_case(08_rotor_hover_wake
    COARSE ${rotor_coarse}
    RUN ${wake_views}
    REFERENCES reference_caradonna_tung_ct.csv)
  set(forward_views)
  if(TARGET upanel::render)
    set(forward_views --vtk --every 36 --images --view top)  # a frame from above each revolution
  endif()
  upanel_gallery_case(08_rotor_forward_flight
    COARSE simulation.steps=36 geometry.0.rotor.chordwise_panels=4
    geometry.0.rotor.spanwise_panels=6
    RUN ${forward_views})
  upanel_gallery_case(09_rotor_chordwise_cp
    COARSE ${rotor_coarse}
    REFERENCES reference_caradonna_tung_table17_cp.csv)
  upanel_gallery_case(10_heave_ar4 COARSE simulation.steps=20
    geometry.0.wing.chordwise_panels=6 geometry.0.wing.spanwise_panels=4
    RUN ${vtk}
    REFERENCES reference_theodorsen_2d.csv)
  upanel_gallery_case(12_pitch_naca0012_2d
    COARSE simulation.steps=361 simulation.time_step=0.2644438 geometry.panels=60
    FIT pitch-damping --cycles-skip 1 COARSE_FIT
    REFERENCES reference_experiment_CL.csv reference_experiment_Cm.csv)

  # Figs. 14-15: slender delta wings with leading-edge separation.
  set(delta_views)
  if(TARGET upanel::render)
    set(delta_views --vtk --every 20 --images --view front)  # a front-view frame each root chord
  endif()
  upanel_gallery_case(14_delta_le_separation
    COARSE simulation.steps=20 simulation.time_step=0.1 geometry.0.wing.spanwise_panels=6
    simulation.wake.core_radius=0.04
    RUN ${delta_views})
  # Fig. 15: `upanel sweep` of the case over alpha 5-40 deg, with the leading-edge sheets
  # (separated/) and without (attached/), each sweep's lift curve fitted (polhamus, linear) from
  # its table and drawn against alpha with Polhamus' data.
  set(dir 15_delta_lift_curve)
  set(case ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/case.yaml)
  set(out ${UPANEL_GALLERY_OUT}/${dir})
  set(alphas --vary motion.alpha_deg=5:40:5 --jobs 2 --quiet)
  set(figure_commands)
  if(TARGET upanel::render)
    set(refs --reference ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/reference_polhamus_experiment.csv
      --reference ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/reference_polhamus_theory.csv)
    set(figure_commands
      COMMAND $<TARGET_FILE:upanel> render ${out}/separated ${refs}
      COMMAND $<TARGET_FILE:upanel> render ${out}/attached ${refs})
  endif()
  add_custom_target(gallery_${dir}
    COMMAND $<TARGET_FILE:upanel> sweep ${case} --out ${out}/separated ${alphas}
    COMMAND $<TARGET_FILE:upanel> sweep ${case} --out ${out}/attached ${alphas}
      --set geometry.0.wing.shedding=[trailing_edge]
    COMMAND $<TARGET_FILE:upanel> fit lift-curve --model polhamus --alpha-max 30 ${out}/separated
    # Polhamus' own split: Kp from the attached sweep's smallest alpha, Kv alone (held/).
    COMMAND $<TARGET_FILE:upanel> fit lift-curve --model polhamus --alpha-max 30
      --kp-from ${out}/attached ${out}/separated --out ${out}/held
    COMMAND $<TARGET_FILE:upanel> fit lift-curve --model linear --alpha-max 15 ${out}/attached
    ${figure_commands}
    DEPENDS upanel
    COMMENT "gallery: ${dir}"
    VERBATIM)
  list(APPEND UPANEL_GALLERY_DIRS ${dir})
  set(UPANEL_GALLERY_INDEX_${dir} ${dir}/separated ${dir}/attached)  # its figure folders
  if(UPANEL_BUILD_TESTS)
    set(coarse_out ${PROJECT_BINARY_DIR}/gallery_coarse/${dir})
    add_test(NAME gallery.${dir}.coarse
      COMMAND $<TARGET_FILE:upanel> sweep ${case} --out ${coarse_out} --quiet --jobs 2
        --vary motion.alpha_deg=10:30:10 --set simulation.steps=20 --set simulation.time_step=0.1
        --set geometry.0.wing.spanwise_panels=6 --set simulation.wake.core_radius=0.04)
    set_tests_properties(gallery.${dir}.coarse PROPERTIES LABELS gallery TIMEOUT 300
      FIXTURES_SETUP gallery_${dir} PROCESSORS 2)
    add_test(NAME gallery.${dir}.coarse_fit
      COMMAND $<TARGET_FILE:upanel> fit lift-curve --model polhamus ${coarse_out})
    set_tests_properties(gallery.${dir}.coarse_fit PROPERTIES LABELS gallery TIMEOUT 120
      FIXTURES_REQUIRED gallery_${dir})
  endif()

  # Fig. 16: the spanwise Cp on both sides at x/c 0.5 (and 0.8) on the paper's two grids (the
  # case: 16 spanwise panels at V dt / c 0.05; coarse/: 12 at 0.1) and a finer one (finer/: 24 at
  # 0.025), drawn on one chart per station from the case's own folder.
  set(dir 16_delta_spanwise_cp)
  set(case ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/case.yaml)
  set(out ${UPANEL_GALLERY_OUT}/${dir})
  set(figure_commands)
  set(spanwise_vtk)
  if(TARGET upanel::render)
    set(spanwise_vtk --vtk --every 40)  # Cp_upper and Cp_lower on the wing for ParaView
    set(figure_commands
      COMMAND $<TARGET_FILE:upanel> render ${out} --reference ${out}/coarse/spanwise.csv
        --reference ${out}/finer/spanwise.csv)
  endif()
  add_custom_target(gallery_${dir}
    COMMAND $<TARGET_FILE:upanel> run ${case} --out ${out}/coarse --quiet
      --set name=delta_12_spanwise_dt_0-1 --set geometry.0.wing.spanwise_panels=6
      --set simulation.time_step=0.1 --set simulation.steps=80
    COMMAND $<TARGET_FILE:upanel> run ${case} --out ${out}/finer --quiet
      --set name=delta_24_spanwise_dt_0-025 --set geometry.0.wing.spanwise_panels=12
      --set simulation.time_step=0.025 --set simulation.steps=320
    COMMAND $<TARGET_FILE:upanel> run ${case} --out ${out} ${spanwise_vtk}
    ${figure_commands}
    DEPENDS upanel
    COMMENT "gallery: ${dir}"
    VERBATIM)
  list(APPEND UPANEL_GALLERY_DIRS ${dir})
  if(UPANEL_BUILD_TESTS)
    add_test(NAME gallery.${dir}.coarse
      COMMAND $<TARGET_FILE:upanel> run ${case} --out ${PROJECT_BINARY_DIR}/gallery_coarse/${dir}
        --quiet --set simulation.steps=20 --set simulation.time_step=0.1
        --set geometry.0.wing.spanwise_panels=6)
    set_tests_properties(gallery.${dir}.coarse PROPERTIES LABELS gallery TIMEOUT 300)
  endif()

  # Fig. 17: one `upanel sweep` of the AR 0.71 delta coning about the wind, alpha 10, 20, 30 deg
  # by Omega b / (2V) = 0.15 .. -0.15 (rate_deg_s = -Omega b/(2V) x 2V/b in deg/s: the motion
  # turns about the wind vector, which points aft); each alpha's rolling moment fitted against the
  # rate from the sweep's table (--where), and the table drawn as Cl against the rate, a line per
  # alpha (the paper's figure).
  set(dir 17_delta_coning)
  set(case ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/case.yaml)
  set(out ${UPANEL_GALLERY_OUT}/${dir})
  set(coning_fits)
  foreach(alpha 10 20 30)
    list(APPEND coning_fits
      COMMAND $<TARGET_FILE:upanel> fit rate-slope ${out} --where motion.alpha_deg=${alpha}
        --out ${out}/alpha_${alpha})
  endforeach()
  set(figure_commands)
  if(TARGET upanel::render)
    set(figure_commands COMMAND $<TARGET_FILE:upanel> render ${out})
  endif()
  add_custom_target(gallery_${dir}
    COMMAND $<TARGET_FILE:upanel> sweep ${case} --out ${out} --jobs 2 --quiet
      --vary motion.alpha_deg=10,20,30
      --vary motion.coning.rate_deg_s=48.419,32.279,16.140,0,-16.140,-32.279,-48.419
    ${coning_fits}
    ${figure_commands}
    DEPENDS upanel
    COMMENT "gallery: ${dir}"
    VERBATIM)
  list(APPEND UPANEL_GALLERY_DIRS ${dir})
  if(UPANEL_BUILD_TESTS)
    set(coarse_out ${PROJECT_BINARY_DIR}/gallery_coarse/${dir})
    add_test(NAME gallery.${dir}.coarse
      COMMAND $<TARGET_FILE:upanel> sweep ${case} --out ${coarse_out} --quiet --jobs 2
        --vary motion.coning.rate_deg_s=32.279,0,-32.279 --set motion.alpha_deg=20
        --set simulation.steps=20 --set simulation.time_step=0.1
        --set geometry.0.wing.spanwise_panels=6 --set simulation.wake.core_radius=0.04)
    set_tests_properties(gallery.${dir}.coarse PROPERTIES LABELS gallery TIMEOUT 300
      FIXTURES_SETUP gallery_${dir} PROCESSORS 2)
    add_test(NAME gallery.${dir}.coarse_fit
      COMMAND $<TARGET_FILE:upanel> fit rate-slope ${coarse_out})
    set_tests_properties(gallery.${dir}.coarse_fit PROPERTIES LABELS gallery TIMEOUT 120
      FIXTURES_REQUIRED gallery_${dir})
  endif()

  # Not a case but a study: the chordwise convergence of thick and thin wings (issue 7), a
  # program of its own until `upanel sweep` can run it (issue 13).
  if(TARGET upanel::render)
    set(dir chordwise_convergence)
    add_executable(upanel-gallery-chordwise ${dir}/chordwise_convergence.cc)
    target_link_libraries(upanel-gallery-chordwise PRIVATE upanel::solver upanel::render
      upanel_build_options)
    add_custom_target(gallery_${dir}
      COMMAND upanel-gallery-chordwise ${UPANEL_GALLERY_OUT}/${dir}
      DEPENDS upanel-gallery-chordwise
      COMMENT "gallery: ${dir}"
      VERBATIM)
    list(APPEND UPANEL_GALLERY_DIRS ${dir})
    if(UPANEL_BUILD_TESTS)
      add_test(NAME gallery.${dir}.coarse
        COMMAND upanel-gallery-chordwise ${PROJECT_BINARY_DIR}/gallery_coarse/${dir} --coarse)
      set_tests_properties(gallery.${dir}.coarse PROPERTIES LABELS gallery TIMEOUT 300)
    endif()
  endif()

  # The main job's last step: one index page of every gallery figure with its caption.
  set(index_dirs)
  set(case_targets)
  foreach(d IN LISTS UPANEL_GALLERY_DIRS)
    if(DEFINED UPANEL_GALLERY_INDEX_${d})
      foreach(f IN LISTS UPANEL_GALLERY_INDEX_${d})
        list(APPEND index_dirs ${UPANEL_GALLERY_OUT}/${f})
      endforeach()
    else()
      list(APPEND index_dirs ${UPANEL_GALLERY_OUT}/${d})
    endif()
    list(APPEND case_targets gallery_${d})
  endforeach()
  if(TARGET upanel::render)
    add_custom_target(gallery
      COMMAND $<TARGET_FILE:upanel> index ${UPANEL_GALLERY_OUT} ${index_dirs}
      COMMENT "gallery: index page ${UPANEL_GALLERY_OUT}/index.html"
      VERBATIM)
  else()
    add_custom_target(gallery)
  endif()
  add_dependencies(gallery ${case_targets})
endif()
