# Validation case `operators`: MPS lattice constants and operator convergence on a lattice.
add_executable(operators_driver operators_driver.cpp)
target_link_libraries(operators_driver PRIVATE ryushi_lib)
ryushi_validation_case(operators)
