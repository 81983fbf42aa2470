# Unit tests of the contact impulse solver on hand-made constraints with
# closed-form answers.
add_executable(contact_impulse_solver ${CMAKE_CURRENT_SOURCE_DIR}/impulse_solver.cc)
target_link_libraries(contact_impulse_solver shism_lib)
deal_ii_setup_target(contact_impulse_solver)
add_test(NAME contact_impulse_solver COMMAND contact_impulse_solver)
