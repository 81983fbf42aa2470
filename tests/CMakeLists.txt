# Every test runs shism on a scene and checks what it reports (check.py).
# Verification scenes live in prm/verification/, test-only scenes in
# tests/prm/, malformed scenes in tests/bad-input/ (each ends with the
# expected message as '# expect: <regex>').
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(CHECK ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check.py --shism $<TARGET_FILE:shism>)
set(VERIFICATION ${CMAKE_SOURCE_DIR}/prm/verification)

function(shism_test name)
  add_test(NAME ${name} COMMAND ${CHECK} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# Elastic wave in a bar (d'Alembert): second order in L2
shism_test(elastic_bar_plane_strain_convergence
  convergence ${VERIFICATION}/elastic-bar-plane-strain.prm --levels 5 --min-rate 1.8)
shism_test(elastic_bar_3d_convergence
  convergence ${VERIFICATION}/elastic-bar-3d.prm --levels 4 --min-rate 1.8)
shism_test(elastic_bar_band_convergence
  convergence ${VERIFICATION}/elastic-bar-band.prm --levels 5 --min-rate 1.5)
set_tests_properties(elastic_bar_band_convergence PROPERTIES FIXTURES_SETUP band)
shism_test(elastic_bar_band_reflection
  reflection ${CMAKE_CURRENT_SOURCE_DIR}/prm/elastic-bar-band-reflection.prm
  --amplitude 1e-6 --convergence-csv output/elastic-bar-band/convergence.csv --level 3)
set_tests_properties(elastic_bar_band_reflection PROPERTIES FIXTURES_REQUIRED band)

# Axisymmetric element: patch test and the Lame cylinder
shism_test(axisymmetric_patch
  single ${VERIFICATION}/axisymmetric-patch.prm --max-error 1e-10)
shism_test(lame_cylinder_convergence
  convergence ${VERIFICATION}/lame-cylinder.prm --levels 5 --decreasing --max-error 0.01)

# Cylindrical cavity expansion in an elastic-perfectly plastic solid (Hill
# 1950): the wall pressure within 3 % of the exact solution at two meshes,
# and within 1.5 % between them. Its limit is the sigma_s of the Forrestal
# model (doc/verification.md).
shism_test(cavity_expansion_hill
  cavity ${VERIFICATION}/cavity-expansion.prm --body target --inner-radius 1e-3
  --thickness 2e-3 --velocity 20 --ramp 1e-5 --yield-stress 276e6 --shear-modulus 27.6e9
  --window 4e-6 --from-ratio 1.25 --rel-tol 0.03 --max-energy-error 1e-10)

# Energy conservation and hourglass energy
shism_test(elastic_block_energy
  history ${VERIFICATION}/elastic-block-energy.prm --min-steps 1000
  --max-energy-error 1e-3 --max-hourglass-fraction 0.01)
# The stiffness hourglass control holds a pure hourglass mode as a spring
# of omega = c sqrt(8 epsilon) / a (prm/verification/hourglass-stiffness-mode.prm)
shism_test(hourglass_stiffness_mode
  hourglass-mode ${VERIFICATION}/hourglass-stiffness-mode.prm --stiffness 0.1
  --cell-size 0.25 --density 7850 --youngs-modulus 200e9 --poisson-ratio 0.3
  --rel-tol 1e-2 --max-energy-error 1e-12)

# The same answer on 1 and 2 MPI ranks
shism_test(mpi_elastic_bar_band
  mpi ${VERIFICATION}/elastic-bar-band.prm --rel-tol 1e-10)
shism_test(mpi_lame_cylinder
  mpi ${VERIFICATION}/lame-cylinder.prm --rel-tol 1e-10)
shism_test(mpi_elastic_bar_3d
  mpi ${VERIFICATION}/elastic-bar-3d.prm --rel-tol 1e-10)

# Materials: the elastic-plastic piston (Mie-Gruneisen + J2, exact Riemann
# states); L1 errors decrease at every level, wave positions within 1 %
foreach(field velocity density stress)
  if(field STREQUAL velocity)
    set(scene ${VERIFICATION}/piston-aluminium.prm)
  else()
    set(scene ${VERIFICATION}/piston-aluminium-${field}.prm)
  endif()
  shism_test(piston_aluminium_${field}_convergence
    convergence ${scene} --levels 4 --decreasing)
endforeach()
# exact fronts at t = 5 us: X_el = D_el t, X_pl = (D_pl - u_y) t / (1 - u_y / D_el)
shism_test(piston_aluminium_wave_positions
  fronts ${CMAKE_CURRENT_SOURCE_DIR}/prm/piston-aluminium-fine.prm
  --thresholds 14.786 64.786 --exact 0.0326035 0.0275043750 --rel-tol 0.01
  --max-energy-error 0.005)

# Noh (ideal gas, strength off): L1 density error at observed order >= 0.8,
# wall-heating zone excluded; the post-shock plateau within 5 %
foreach(geometry planar cylindrical)
  shism_test(noh_${geometry}_convergence
    convergence ${VERIFICATION}/noh-${geometry}.prm --levels 4 --min-rate 0.8)
  shism_test(noh_${geometry}_plateau
    single ${CMAKE_CURRENT_SOURCE_DIR}/prm/noh-${geometry}-plateau.prm --max-error 0.05)
endforeach()

# Sedov, cylindrical (axisymmetric line source): L1 density error at
# observed order >= 0.8 against the exact solution in the reference radius
shism_test(sedov_cylindrical_convergence
  convergence ${VERIFICATION}/sedov-cylindrical.prm --levels 3 --min-rate 0.8 --last 2)

# Spall: the plane where the release waves meet (X = 4 mm, +- 2 cells of
# 0.05 mm), and no failure when p_frac exceeds the tension
shism_test(spall_plane
  spall ${VERIFICATION}/spall-plate.prm --at 0.004 --tol 0.0001)
shism_test(spall_plane_level_1
  spall ${CMAKE_CURRENT_SOURCE_DIR}/prm/spall-plate-level-1.prm --at 0.004 --tol 0.00005)
shism_test(spall_none_below_fracture_pressure
  spall ${CMAKE_CURRENT_SOURCE_DIR}/prm/spall-plate-strong.prm --none)

# Taylor bar (axisymmetric): Richardson-extrapolated final length and
# impact-face radius against the converged references 21.42 mm and 7.22 mm
shism_test(taylor_bar_axisymmetric
  richardson ${CMAKE_CURRENT_SOURCE_DIR}/prm/taylor-bar-level-1.prm
  ${CMAKE_CURRENT_SOURCE_DIR}/prm/taylor-bar-level-2.prm
  ${CMAKE_CURRENT_SOURCE_DIR}/prm/taylor-bar-level-3.prm
  --length 0.02142 --length-tol 0.01 --radius 0.00722 --radius-tol 0.02
  --max-energy-error 0.005)

# the copper set
shism_test(piston_copper_velocity_convergence
  convergence ${VERIFICATION}/piston-copper.prm --levels 4 --decreasing)
shism_test(piston_copper_wave_positions
  fronts ${CMAKE_CURRENT_SOURCE_DIR}/prm/piston-copper-fine.prm
  --thresholds 2.3599 12.3599 --exact 0.708327 0.5964322 --rel-tol 0.01
  --max-energy-error 0.005)

# Several bodies in one scene evolve independently
shism_test(two_bodies
  same ${CMAKE_CURRENT_SOURCE_DIR}/prm/two-bodies.prm ${VERIFICATION}/elastic-bar-plane-strain.prm
  --rel-tol 1e-12)

# The elastic rod on a wall runs and conserves energy
shism_test(elastic_rod_wall_energy
  history ${VERIFICATION}/elastic-rod-wall.prm --min-steps 400
  --max-energy-error 1e-3 --max-hourglass-fraction 0.01)

# Contact (prm/contact; numbers in doc/verification.md). Every iterative-
# projection check also asserts, from history.csv, that the largest
# penetration after the iteration stays below the tolerance at every step.
set(CONTACT ${CMAKE_SOURCE_DIR}/prm/contact)
set(CHECK_CONTACT ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_contact.py
    --shism $<TARGET_FILE:shism>)
function(contact_test name)
  add_test(NAME ${name} COMMAND ${CHECK_CONTACT} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# Two bars colliding: pressure rho c v / 2 within 2 %, momentum to 1e-12,
# velocities exchanged within 2 %, contact time 2 L / c within one step, at
# the finest of 4 levels; both methods.
set(BARS --speed 0.01 --area 0.125 --pressure 0.005 --pressure-tol 0.02
    --duration 2 --momentum-tol 1e-12 --exchange-tol 0.02 --levels 4)
contact_test(contact_bars_iterative_projection
  bars ${CONTACT}/bars-colliding.prm ${BARS} --duration-steps 1 --iterative)
contact_test(contact_bars_penalty
  bars ${CONTACT}/bars-colliding-penalty.prm ${BARS} --duration-steps 1)
# in 3D (bilinear master faces), matching faces and unlike faces with
# hanging nodes (their level jump reflects part of the step wave, so the
# contact time is reported, not bounded: doc/verification.md)
foreach(scene bars-colliding-3d bars-colliding-3d-hanging)
  contact_test(contact_${scene}
    bars ${CONTACT}/${scene}.prm --speed 0.01 --area 0.015625 --pressure 0.005
    --pressure-tol 0.02 --duration 2 --momentum-tol 1e-12 --exchange-tol 0.02
    --levels 3 --iterative)
endforeach()
shism_test(contact_bars_3d_mpi
  mpi ${CONTACT}/bars-colliding-3d-hanging.prm --ranks 2 --rel-tol 1e-10)
shism_test(contact_bars_mpi
  mpi ${CONTACT}/bars-colliding.prm --ranks 2 --rel-tol 1e-10)
shism_test(contact_bars_penalty_mpi
  mpi ${CONTACT}/bars-colliding-penalty.prm --ranks 2 --rel-tol 1e-10)

# A penalty stiffness requested 3500 times the stability bound: clipped,
# reported, stable
contact_test(contact_penalty_clipped
  penalty-clip ${CONTACT}/bars-colliding-stiff-penalty.prm --min-ratio 1000
  --max-energy-error 1e-12)

# Coulomb friction: deceleration mu_k g_eff and friction dissipation =
# kinetic-energy loss within 1 %; below mu_s the block sticks (sliding
# < 1e-6 of its elastic displacement) and moves with the plane
contact_test(contact_block_sliding
  sliding ${CONTACT}/block-sliding.prm --mass 0.5 --deceleration 0.6
  --after 0.15 --tol 0.01)
# A thermal limit on the friction stress, tau <= K / sqrt(v l) (Ettles
# 1986; doc/contact.md): the block's velocity follows its equation of
# motion within 1 % of the speed lost once every point is at the limit
# (Coulomb friction alone would be 96 % off at t = 0.4); friction
# dissipation = kinetic-energy loss within 1 %
contact_test(contact_block_sliding_thermal_limit
  thermal-sliding ${CONTACT}/block-sliding-thermal.prm --mass 0.5 --width 1
  --mu 0.3 --ramp 0.1 --effusivity 1 --rise 0.0677 --times 0.1 0.2 0.3 0.4
  --check-after 0.25 --tol 0.01)
contact_test(contact_block_sticking
  stick ${CONTACT}/block-sticking.prm --scale 2.5e-5 --velocity 0.1
  --velocity-tol 0.05)

# Hertz, sphere (axisymmetric) and cylinder (plane strain) on a half-space:
# half-width and peak pressure within 5 % at the finest of three levels,
# each level changing them less than the one before
foreach(shape sphere cylinder)
  if(shape STREQUAL "sphere")
    set(geometry axisymmetric)
  else()
    set(geometry plane)
  endif()
  contact_test(contact_hertz_${shape}
    hertz ${CMAKE_CURRENT_SOURCE_DIR}/prm/hertz-${shape}-level-0.prm
    ${CONTACT}/hertz-${shape}.prm ${CMAKE_CURRENT_SOURCE_DIR}/prm/hertz-${shape}-level-2.prm
    --geometry ${geometry} --radius 1 --e-star 7.5e6 --tol 0.05)
endforeach()

# Taylor bar on a deformable (mirror-image) anvil through contact: final
# length within 1 % of the rigid-wall run at the same resolution
contact_test(contact_taylor_bar_anvil
  compare-extent ${CONTACT}/taylor-bar-anvil.prm
  ${CMAKE_CURRENT_SOURCE_DIR}/prm/taylor-bar-level-2.prm --body rod --axis 1 --tol 0.01)

# ALE body, Eulerian mesh motion (doc/ale.md): the elastic wave remapped
# every step keeps second order; a large pulse moving the material through
# the mesh conserves mass, momentum and the energy balance to round-off
shism_test(ale_elastic_bar_eulerian_convergence
  convergence ${CMAKE_SOURCE_DIR}/prm/ale/elastic-bar-eulerian.prm --levels 5 --min-rate 1.9)
shism_test(ale_eulerian_cell_emptied_stops
  failure ${CMAKE_SOURCE_DIR}/prm/ale/elastic-bar-eulerian-emptying.prm
  --expect "run stopped at step [0-9]+, t = .*cell emptied by the remap at x = .*material has left the Eulerian mesh")
add_test(NAME ale_elastic_bar_eulerian_conservation
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  conservation ${CMAKE_SOURCE_DIR}/prm/ale/elastic-bar-eulerian-large.prm --tol 1e-12
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# a heated block beside void: heat becomes no more work than the isentrope
# to zero pressure gives. Its mixed cells' material expands to zero pressure
# before void opens (relaxed only to rho0, they made 19 times as much); with
# a traction-free interface and rho0, the layered closure holds it (void
# first made 8.4 times as much)
add_test(NAME ale_heated_block_void
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  heated-block ${CMAKE_SOURCE_DIR}/prm/ale/heated-block-void.prm --body block
  --density 2703 --sound-speed 5240 --gruneisen 1.97 --energy 1e5 --volume 3.7636e-4 --tol 1e-12
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME ale_heated_block_void_layered
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  heated-block ${CMAKE_SOURCE_DIR}/prm/ale/heated-block-void.prm --body block
  --density 2703 --sound-speed 5240 --gruneisen 1.97 --energy 1e5 --volume 3.7636e-4 --tol 1e-12
  --set "Body block/ALE/Mixed-cell relaxation=reference density"
  --set "Body block/ALE/Mixed-cell stress=traction-free interface"
  --set "Body block/ALE/Traction-free closure=layered"
  --set "Output/Directory=output/heated-block-void-layered"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# void and mixed cells: a block advected 100.5 cells through void keeps its
# mass and momentum, a sharp interface and its shape's centroid
add_test(NAME ale_block_translation
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  translation ${CMAKE_SOURCE_DIR}/prm/ale/block-translation.prm --body block
  --centroid 20 20 --velocity 0.5 0 --perimeter 80 --cell 1 --width 3
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# obliquely: mass and momentum asserted; the interface width, centroid and
# velocity range are printed (doc/ale.md: wider than 3 cells so far)
add_test(NAME ale_block_translation_oblique
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  translation ${CMAKE_SOURCE_DIR}/prm/ale/block-translation-oblique.prm --body block
  --centroid 20 20 --velocity 0.4 0.2 --perimeter 80 --cell 1 --width 3 --conservation-only
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# a block at rest under an Eulerian mesh that tracks the centre of mass of
# another body flying at (0.4, 0.2) c: mesh offset = its displacement, the
# block's mass exact, centroid within 0.1 cell, velocity still zero
add_test(NAME ale_block_at_rest_tracked
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  tracking ${CMAKE_SOURCE_DIR}/prm/ale/block-at-rest-tracked.prm --body block
  --centroid 120 70 --velocity 0.4 0.2 --cell 1
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# the same block under an ALE mesh whose prescribed left face and Eulerian
# far field move rigidly at (0.4, 0.2) c: the smoothed band must follow to
# round-off (the last version of the smoother lagged by cells)
add_test(NAME ale_block_at_rest_band
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  tracking ${CMAKE_SOURCE_DIR}/prm/ale/block-at-rest-band.prm --body block
  --centroid 120 70 --velocity 0.4 0.2 --cell 1 --band-departure 1e-6
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# SHISM on a coarse mesh (1 mm at the rod), 12 us of shot 1831: mass and
# axial momentum with the outflow, and the energy balance, through contact,
# remap and tracking; in both frames, whose speeds must agree to 1e-7 of the
# speed the rod lost (Galilean invariance; 1.8e-9 measured with the
# traction-free interface, whose fitted normals differ by round-off between
# the frames, 1.0e-10 with the mixture stress, 1.0e-3 before the time
# step's Q stopped switching on the sign of a round-off divergence);
# the mass lost to contact overlap stays below 0.1 % of the plate.
add_test(NAME shism_coarse_conservation
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  conservation ${CMAKE_CURRENT_SOURCE_DIR}/prm/shism-coarse.prm --axis y --tol 1e-10
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME shism_coarse_frames
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  frames ${CMAKE_CURRENT_SOURCE_DIR}/prm/shism-coarse.prm --tol 1e-10 --rel-tol 1e-7
  --max-overlap 1e-3
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The same with the rod's columns three of the hole's faces wide: the
# hole's nodes between the rod's start on its faces and return to points
# of them. Their gaps are then round-off, not the zeros of a node on a
# node, and differ between the frames from the first steps; the plate's
# mixed cells at its front face amplify that to 1.5e-7 of the speed lost
# at 12 us (node for node the frames agree to the bit).
add_test(NAME shism_coarse_frames_coarsened_rod
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  frames ${CMAKE_CURRENT_SOURCE_DIR}/prm/shism-coarse-coarsened-rod.prm --tol 1e-10 --rel-tol 1e-6
  --max-overlap 1e-3
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# SHISM/Stop when decided on 1 mm cells: shot 2048 perforates and shot
# 1829's scene at 120 m/s is stopped (end time 300 us) as in a run to the
# end time; the residual velocity to 1e-3, and the run ends at least 10 % of
# the end time earlier. (At its 220 m/s the rod perforates on 1 mm cells,
# whose V50 is 147.5 m/s: 150 m/s, the case until the twenty-seventh
# session, is now in the hole at 300 us, undecided.)
add_test(NAME shism_coarse_stop_when_decided_perforated
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  decided ${CMAKE_SOURCE_DIR}/prm/forrestal/shot-2048.prm
  --set "SHISM/Geometry/Cell size=1e-3" --set "SHISM/Geometry/Outer cell size=2e-3"
  --set "Output/Write fields=false" --rel-tol 1e-3 --min-saving 0.1
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME shism_coarse_stop_when_decided_stopped
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  decided ${CMAKE_SOURCE_DIR}/prm/forrestal/shot-1829.prm
  --set "SHISM/Geometry/Cell size=1e-3" --set "SHISM/Geometry/Outer cell size=2e-3"
  --set "SHISM/Striking velocity=120"
  --set "Time/End time=300e-6" --set "Output/Write fields=false"
  --rel-tol 1e-3 --min-saving 0.1
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# Shot 1831 (479 m/s, measured 412 m/s) on 1 mm and 0.8 mm cells with the
# traction-free interface (ALE/Mixed-cell stress): within 5 % of the
# measurement (issue 6's bound from 479 m/s up) and 1.5 % of each other
# (427.24 and 424.42 m/s; 412.98 and 415.96 with the remap's averaging in
# every cell holding void, before the twenty-fifth session, when this test
# held them to 3 %). Under that old rule: with the mixture stress the
# mixed cells the flow leaves behind the nose's shoulder press on the
# shank, and friction turns that into 359.10 and 368.08 m/s (doc/shism.md,
# seventeenth session); the test keeps the friction's coefficients alone,
# as found, for the block's thermal limit takes friction off the shank and
# moves both up (420.32 and 424.62 m/s).
add_test(NAME shism_coarse_traction_free_meshes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  meshes ${CMAKE_SOURCE_DIR}/prm/forrestal/shot-1831.prm --cell-sizes 1e-3 8e-4 --outer 2e-3
  --measured 412 --rel-tol 0.05 --mesh-tol 0.015
  --set "Body plate/ALE/Mixed-cell stress=traction-free interface"
  --set "Contact nose/Friction/Thermal limit/Rise to melting=0"
  --set "Output/Write fields=false"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# the aluminium piston on an Eulerian mesh tracking the piston: the fronts
# in the lab frame, X_el = D_el t and X_pl = D_pl t at t = 5 us, within 2 %
shism_test(ale_piston_aluminium_eulerian_wave_positions
  fronts ${CMAKE_SOURCE_DIR}/prm/ale/piston-aluminium-eulerian.prm
  --thresholds 14.786 64.786 --exact 0.0326035 0.0275275 --rel-tol 0.02
  --max-energy-error 0.005)
# and on an ALE mesh: Lagrangian piston face, a 20 mm band placed by
# equipotential smoothing, Eulerian beyond; the same exact fronts
shism_test(ale_piston_aluminium_ale_wave_positions
  fronts ${CMAKE_SOURCE_DIR}/prm/ale/piston-aluminium-ale.prm
  --thresholds 14.786 64.786 --exact 0.0326035 0.0275275 --rel-tol 0.02
  --max-energy-error 0.005)
# and with the piston face 'prescribed': its nodes go to x = u_p t and slide
# along the face by up to 0.8 cell at each remap; the same exact fronts
shism_test(ale_piston_aluminium_sliding_wave_positions
  fronts ${CMAKE_SOURCE_DIR}/prm/ale/piston-aluminium-sliding.prm
  --thresholds 14.786 64.786 --exact 0.0326035 0.0275275 --rel-tol 0.02
  --max-energy-error 0.005)
# the copper Taylor bar on an Eulerian mesh with void around it, against the
# converged Lagrangian radius and length 7.225 mm and 21.425 mm (Foulk et al.
# 2021, ../shared/validation/benchmarks.md). The default closure (equal strain
# in tension) at 0.2 and 0.1 mm cells: within 1.5 % at 0.1 mm, the largest
# error falling by at least 2 per halving (it is -3.97 % at 0.2 mm); void
# first at 0.2 mm within 3 %.
add_test(NAME ale_taylor_bar_eulerian
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  chords ${CMAKE_SOURCE_DIR}/prm/ale/taylor-bar-eulerian.prm --body rod
  --expect 0.007225 0.021425 --levels 0 1 --tol 0.015 --min-error-ratio 2
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# the longest test (about 5 min): start it first
set_tests_properties(ale_taylor_bar_eulerian PROPERTIES COST 1000)
# The remap's momentum hand-out with the averaging kept to the slivers
# (ALE/Momentum averaging fraction, default 0.1): remapping every step
# dissipates no more than every fourth step (measured 1.01 times as much,
# 5.0e-3 of the initial kinetic energy; 0.84 and 3.2e-3 with 0.01). With 1
# (the rule before the twenty-fifth session) every cell holding void
# averages its nodes' velocities at each remap: 1.50 times as much, 3.3e-2
# (doc/ale.md).
add_test(NAME ale_taylor_bar_eulerian_remap_frequency
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  remap-frequency ${CMAKE_SOURCE_DIR}/prm/ale/taylor-bar-eulerian-coarse.prm --body rod
  --intervals 1 4 --tol 1e-10 --max-ratio 1.1 --max-fraction 0.01
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME ale_taylor_bar_eulerian_void_first
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  chords ${CMAKE_SOURCE_DIR}/prm/ale/taylor-bar-eulerian.prm --body rod
  --set "Body rod/ALE/Mixed-cell closure=void first"
  --set "Output/Directory=output/ale/taylor-bar-eulerian-void-first"
  --expect 0.007225 0.021425 --tol 0.03
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The traction-free interface with the layered closure, whose material
# takes the rate of deformation its exerted stress works on: the chords at
# 0.2 mm within 1 % (-0.47 % and -0.13 %; -0.80 % and -1.07 % when the
# material took the full rate), and at 0.4 mm the plate-like bound: the
# internal energy at least the plastic work Y ep + H ep^2 / 2 of the strain
# field (229.2 J against 223.2 J; with the full rate 233.5 J against
# 280.4 J, plastic flow without work; doc/ale.md)
add_test(NAME ale_taylor_bar_eulerian_traction_free
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  chords ${CMAKE_SOURCE_DIR}/prm/ale/taylor-bar-eulerian.prm --body rod
  --set "Body rod/ALE/Mixed-cell stress=traction-free interface"
  --set "Body rod/ALE/Traction-free closure=layered"
  --set "Output/Directory=output/ale/taylor-bar-eulerian-traction-free"
  --expect 0.007225 0.021425 --tol 0.01
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME ale_taylor_bar_eulerian_traction_free_plastic_work
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_ale.py --shism $<TARGET_FILE:shism>
  plastic-work ${CMAKE_SOURCE_DIR}/prm/ale/taylor-bar-eulerian-coarse.prm --body rod
  --yield-stress 400e6 --hardening 100e6
  --set "Body rod/ALE/Mixed-cell stress=traction-free interface"
  --set "Body rod/ALE/Traction-free closure=layered"
  --set "Output/Directory=output/ale/taylor-bar-eulerian-traction-free-work"
  --set "Output/Write fields=true" --set "Output/Field output interval=80e-6"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The stability matrix (doc/stability.md; ctest -L stability): scenes that
# push an operator to its limits. Every row asserts (check_stability.py):
# the run completes, no NaN, mass within 1e-10, the energy balance within the
# row's bound, no inverted cell, and for the iterative projection the
# penetration below its tolerance at every step; some rows add their own.
set(STABILITY ${CMAKE_SOURCE_DIR}/prm/stability)
set(CHECK_STABILITY ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_stability.py
  --shism $<TARGET_FILE:shism>)
function(stability_test name)
  add_test(NAME stability_${name} COMMAND ${CHECK_STABILITY} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(stability_${name} PROPERTIES LABELS stability)
endfunction()
# stiff contact
stability_test(contact_tight_tolerance ${STABILITY}/contact-tight-tolerance.prm
  --pair impact --iterative --max-energy-error 1e-12)
stability_test(contact_stiff_penalty ${CONTACT}/bars-colliding-stiff-penalty.prm
  --pair impact --max-energy-error 1e-12)
stability_test(contact_grazing ${STABILITY}/contact-grazing.prm
  --pair graze --iterative --max-energy-error 1e-12 --min-contact-changes 3)
# the rigid-projectile limit: a striker 10^4 times stiffer than its target
stability_test(contact_rigid_striker ${STABILITY}/contact-rigid-striker.prm
  --pair impact --iterative --max-energy-error 1e-12 --min-contact-changes 1)
# long run: 10^5 steps of an elastic block, the balance bounded
stability_test(long_run_elastic ${STABILITY}/long-run-elastic.prm
  --max-energy-error 1e-12 --min-steps 100000)
# tiny cells: a band 4 levels finer; the piston's error near the uniform
# mesh's 2.9 %
stability_test(tiny_cells ${STABILITY}/tiny-cells.prm
  --max-energy-error 1e-12 --max-error 0.035)
# bad numerical settings, allowed with a warning: no artificial viscosity on a
# shock; a smoothing band wider than the ALE domain (CFL > 1 and negative
# coefficients are rejected: tests/bad-input/)
stability_test(piston_without_viscosity ${STABILITY}/piston-without-viscosity.prm
  --max-energy-error 1e-12 --max-error 0.05
  --expect-output "artificial viscosity: off .warning")
# extreme density and stiffness ratio: the tungsten rod through a polymer
# (PMMA, no strength) plate
stability_test(shism_tungsten_on_polymer ${STABILITY}/shism-tungsten-on-polymer.prm
  --iterative --max-energy-error 1e-10 --expect-output "residual velocity: [1-9]")
# near-incompressible plastic flow: plastic strain above 2 without locking or
# hourglass growth (below 1 % of the internal energy), on a Lagrangian mesh
# and in an Eulerian (ALE) mesh with void around the rod
stability_test(taylor_bar_plastic_flow ${VERIFICATION}/taylor-bar.prm
  --max-energy-error 1e-12 --min-plastic-strain rod 2 --max-hourglass-fraction 0.01)
stability_test(taylor_bar_eulerian_plastic_flow ${CMAKE_SOURCE_DIR}/prm/ale/taylor-bar-eulerian-coarse.prm
  --max-energy-error 1e-12 --min-plastic-strain rod 2 --max-hourglass-fraction 0.01)
# the same with the other mixed-cell closure (void first: the void takes
# every volume change first; doc/stability.md, the debris film)
stability_test(taylor_bar_eulerian_plastic_flow_void_first
  ${CMAKE_SOURCE_DIR}/prm/ale/taylor-bar-eulerian-coarse.prm
  --set "Body rod/ALE/Mixed-cell closure=void first"
  --set "Output/Directory=output/taylor-bar-eulerian-coarse-void-first"
  --max-energy-error 1e-12 --min-plastic-strain rod 2 --max-hourglass-fraction 0.01)
# spall and void opening, repeated, in a remapped (Eulerian) target
stability_test(spall_ale ${STABILITY}/spall-ale.prm
  --max-energy-error 1e-12 --expect-output "failed cells of plate = [1-9]")
# a crushed tip at breakout: shot 2048 at the Forrestal resolution, the tip
# 2.3 mm past the back face (the rod's hourglass coefficient 0.1 failed
# here); the tip yields, ten times its yield strain (measured 0.140; 1.22
# with the remap's averaging in every cell holding void, which loaded the
# tip harder: doc/stability.md, twenty-fifth session)
stability_test(shism_crushed_tip ${STABILITY}/shism-crushed-tip.prm
  --iterative --max-energy-error 1e-10 --min-plastic-strain rod 0.1)
# erosion: the Taylor bar against a rigid wall, eroded at a plastic strain of
# 1.5 (mass and energy with the eroded share to round-off); and the crushed
# tip of shot 2048 eroded inside SHISM (its partners go to the hull of the
# new surface, and no remap is held back from a folding target)
stability_test(erosion_taylor_bar ${STABILITY}/erosion-taylor-bar.prm
  --iterative --max-energy-error 1e-12 --expect-output "eroded cells of rod = [1-9]")
stability_test(shism_eroded_tip ${STABILITY}/shism-eroded-tip.prm
  --iterative --max-energy-error 1e-10 --expect-output
  "eroded cells of rod = [1-9].*remaps of plate held back from a folding target = 0")
# hypervelocity: 2500 m/s, the rod's tip held by the stiffness hourglass
# control, at 0.4 mm and on 1 mm cells; rod cells fracture at both, and the
# tip flows plastically, twenty times its yield strain (measured 0.42 at
# 2500 m/s and 0.88 at 4000 m/s; 1.80 and above 1 with the remap's
# averaging in every cell holding void: doc/stability.md)
stability_test(shism_hypervelocity ${STABILITY}/shism-hypervelocity.prm
  --iterative --max-energy-error 1e-10 --min-plastic-strain rod 0.2 --expect-output
  "penetrator rod: .*: perforated"
  --expect-output "failed cells of rod = [1-9]"
  --second-resolution
  "SHISM/Geometry/Cell size=1e-3|SHISM/Geometry/Outer cell size=2e-3|Output/Directory=output/stability/shism-hypervelocity-coarse"
  --max-residual-change 0.01)
# and 4000 m/s (the rod's epsilon 0.5), at 0.4 mm and on 1 mm cells: the
# void target nodes at the rod's rear face follow their partners (they fell
# behind, and the band folded), and on 1 mm cells the band untangles the
# cells at the crushed tip, whose flank passes its apex (held back instead,
# the contact-surface nodes there fell behind their partners and bunched
# until a cell inverted at 3.6 us; doc/stability.md)
stability_test(shism_hypervelocity_4000 ${STABILITY}/shism-hypervelocity-4000.prm
  --iterative --max-energy-error 1e-10 --min-plastic-strain rod 0.2 --expect-output
  "penetrator rod: .*: perforated"
  --expect-output "failed cells of rod = [1-9]"
  --second-resolution
  "SHISM/Geometry/Cell size=1e-3|SHISM/Geometry/Outer cell size=2e-3|Output/Directory=output/stability/shism-hypervelocity-4000-coarse"
  --max-residual-change 0.01)
# and eroding (2500 m/s, the rod's epsilon 0.5, at a plastic strain of 0.3:
# 4 cells at both), at 0.4 mm and on 1 mm cells: the crater the eroded axis
# cells leave is bridged by the partners' hull, and no remap is held back
# (before, 5.5 us on 1 mm cells)
stability_test(shism_hypervelocity_eroding ${STABILITY}/shism-hypervelocity-eroding.prm
  --iterative --max-energy-error 1e-10 --expect-output
  "penetrator rod: .*: perforated"
  --expect-output "eroded cells of rod = [1-9].*remaps of plate held back from a folding target = 0"
  --second-resolution
  "SHISM/Geometry/Cell size=1e-3|SHISM/Geometry/Outer cell size=2e-3|Output/Directory=output/stability/shism-hypervelocity-eroding-coarse"
  --max-residual-change 0.01)
# and at 4000 m/s with the rod's columns three of the hole's faces wide
# (epsilon 0.2), eroding at a plastic strain of 0.4: 4 cells erode at
# 0.4 mm (the hole's partners on faces follow them), none on 1 mm cells;
# node for node the 4000 m/s eroding runs stopped at 2.4-3.4 us. On 1 mm
# cells the band folds behind the rod's rear corner and the fold guard
# holds remaps back (30): a held-back remap sweeps a donor's faces beyond
# its volume, and its material budget must still hold (mass and energy to
# 1e-10; before the second cap, 1.4e-4 and 2.2e-5). With 0.01 of averaging
# fraction the 0.4 mm run inverted a sliver at the crater at 11.3 us.
stability_test(shism_hypervelocity_4000_eroding ${STABILITY}/shism-hypervelocity-4000-eroding.prm
  --iterative --max-energy-error 1e-10 --expect-output
  "penetrator rod: .*: perforated"
  --expect-first-output "eroded cells of rod = [1-9].*remaps of plate held back from a folding target = 0"
  --second-resolution
  "SHISM/Geometry/Cell size=1e-3|SHISM/Geometry/Outer cell size=2e-3|Output/Directory=output/stability/shism-hypervelocity-4000-eroding-coarse"
  --expect-second-output "remaps of plate held back from a folding target = [1-9]"
  --max-residual-change 0.01)
# and node for node at 4000 m/s, eroding at 0.3 (the rod's epsilon 0.2):
# the eroded cells cut the rod's axis cell off at about 2 us, and erosion
# takes the fragment along (before, it carried hole nodes into the plate and
# a plate cell inverted at 2.2 us); a cell the remap fills from the void
# sets the next time step (before, a sliver at the eroded tip inverted at
# 4.4 us); perforates at 0.4 mm and on 1 mm cells
stability_test(shism_eroding_fragment ${STABILITY}/shism-eroding-fragment.prm
  --iterative --max-energy-error 1e-10 --expect-output
  "penetrator rod: .*: perforated"
  --expect-first-output
  "eroded cells of rod = [1-9].* [1-9][0-9]* cells cut off by the others"
  --second-resolution
  "SHISM/Geometry/Cell size=1e-3|SHISM/Geometry/Outer cell size=2e-3|Output/Directory=output/stability/shism-eroding-fragment-coarse"
  --max-residual-change 0.01)
# and on 1 mm cells eroding at 1: the hole's partners take the hull of the
# rod's surface as it is at each remap (a kept cell's corner bent out past
# the hull taken when the tip eroded poked through the hole's cells, and a
# plate cell inverted at 4.3 us)
stability_test(shism_eroding_coarse ${STABILITY}/shism-eroding-coarse.prm
  --iterative --max-energy-error 1e-10 --expect-output
  "penetrator rod: .*: perforated" --expect-output "eroded cells of rod = [1-9]")
# near the ballistic limit, without friction, at 0.4 mm: the limit depends
# on the mesh (202.5, 190.9 and above 196 m/s on cells of 0.8, 0.4 and
# 0.2 mm), so the rows are 5 m/s below the lowest (186 m/s) and above the
# 0.8 mm mesh's bracket (208 m/s); the 0.2 mm half, up to an hour a run, is
# in bench/stability-matrix.sh (doc/stability.md). A clean decision, the
# contact (a force above 1 % of its peak, until it falls below 0.1 %)
# ending at most once (at 196 m/s, 0.4 mm, it was made again once). The balance
# is held to 1e-12 (round-off: 9e-14): 215 m/s gave 2.6e-12 while the remap
# left the void's velocity extension out of its booking
set(NEAR_LIMIT_CHECKS
  --iterative --max-energy-error 1e-12 --pair nose --contact-force-fraction 1e-2
  --max-contact-changes 1)
stability_test(shism_near_limit_below ${STABILITY}/shism-near-limit-below.prm
  ${NEAR_LIMIT_CHECKS} --expect-verdict stopped)
stability_test(shism_near_limit_above ${STABILITY}/shism-near-limit-above.prm
  ${NEAR_LIMIT_CHECKS} --expect-verdict perforated)
# the longest rows (about 2 and 5 min): start them early
set_tests_properties(stability_shism_near_limit_below stability_shism_near_limit_above
  PROPERTIES COST 900)
stability_test(shism_band_wider_than_mesh ${STABILITY}/shism-band-wider-than-mesh.prm
  --iterative --max-energy-error 1e-10
  --expect-output "covering every interior node .warning: 'Band width' is wider than the mesh")

# An unstable run stops with a diagnostic and keeps the last good state
shism_test(unstable_run_stops
  failure ${CMAKE_CURRENT_SOURCE_DIR}/prm/crushed-block.prm
  --expect "run stopped at step [0-9]+, t = .* inverted cell .* at x = .*last good state written")

# Parameters: the documented set is complete and parses again
shism_test(print_parameters parameters)

# Bad input: a clear message naming file, line, entry and accepted values
file(GLOB BAD_SCENES ${CMAKE_CURRENT_SOURCE_DIR}/bad-input/*.prm)
foreach(scene ${BAD_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  shism_test(bad_input_${name} bad-input ${scene})
endforeach()
shism_test(bad_input_unreadable_file
  bad-input /nonexistent/scene.prm --expect "/nonexistent/scene.prm: cannot open the scene file")
shism_test(bad_input_convergence_levels
  bad-input x --args "--convergence many ${VERIFICATION}/elastic-bar-plane-strain.prm"
  --expect "N = 'many' is not a number of levels.*accepted: 1..12")
shism_test(bad_input_convergence_without_exact_solution
  bad-input x --args "--convergence 2 ${CMAKE_CURRENT_SOURCE_DIR}/prm/crushed-block.prm"
  --expect "entry 'Field' in subsection 'Exact solution': a refinement study needs an exact solution")
shism_test(bad_input_set_unknown_entry
  bad-input x --args "--set 'Time/End tme=1' --validate ${VERIFICATION}/lame-cylinder.prm"
  --expect "--set 'Time/End tme=1' .*lame-cylinder.prm.*no entry 'End tme' in subsection 'Time'. accepted: .*End time")
shism_test(bad_input_set_value_outside_pattern
  bad-input x --args "--set 'Time/CFL=-1' --validate ${VERIFICATION}/lame-cylinder.prm"
  --expect "--set 'Time/CFL=-1' .*The string <-1> does not match the given pattern")
# --validate makes every check of a run's set-up (here the CFL range, past
# the pattern), and names the command-line setting, not the file's line
shism_test(bad_input_validate_checks_set_up
  bad-input x --args "--set 'Time/CFL=1.5' --validate ${VERIFICATION}/lame-cylinder.prm"
  --expect "^shism: input error: --set 'Time/CFL=1.5' .*lame-cylinder.prm.*CFL = 1.5 is outside the explicit stability range. accepted: 0 < CFL <= 1")

set_tests_properties(mpi_elastic_bar_band mpi_lame_cylinder mpi_elastic_bar_3d PROPERTIES PROCESSORS 2)
# The V50 fit of bench/outcome_map.py (the ballistic limit where the verdict
# scatters) on verdicts whose answer is known
add_test(NAME bench_outcome_map_v50
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_v50.py)

add_subdirectory(analysis)
add_subdirectory(material_point)
add_subdirectory(contact)
add_subdirectory(ale)
add_subdirectory(coupling)
