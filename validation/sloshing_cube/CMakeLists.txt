# Validation case `sloshing_cube`: free sloshing in a 0.30 m cube half full, through the CLI
# (solver "mps_fluid", 3D). No driver of its own: `run` calls the `ryushi` binary.
ryushi_validation_case(sloshing_cube)
# DISABLED (issue 4 item 6d; README.md, fourth slice): the quick metric (modal period, library
# defaults, automatic step) now gives 0.6571 s against T1 = 0.6473 s (+1.5 %, tolerance 3.23 %),
# but the same run at dt = 2 ms gives -6.0 % and the defaults blow up at l0 = 15 mm: a pass by
# coincidence of the time step, not a converged result. Water at rest is not (0.45 m/s).
# Fifth slice: with the density relaxation as a rate (relaxation_time) the sc configuration's
# period is step-converged at 1-2 ms, and there it is -5.8 % (20 mm) / -7.4 % (15 mm): fails.
set_tests_properties(validation.sloshing_cube.quick PROPERTIES DISABLED TRUE)
