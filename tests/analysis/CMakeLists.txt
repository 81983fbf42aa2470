# Unit tests of the exact reference solutions: plain executables that print
# every measured value against its reference and exit non-zero on a failure.
foreach(name noh_solution sedov_solution elastic_plastic_piston cavity_expansion_perforation)
  add_executable(analysis_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc)
  target_link_libraries(analysis_${name} shism_lib)
  deal_ii_setup_target(analysis_${name})
  add_test(NAME analysis_${name} COMMAND analysis_${name})
endforeach()
