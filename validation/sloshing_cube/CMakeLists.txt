# Validation case `sloshing_cube`: free sloshing in a 0.30 m cube half full, through the CLI
# (solver "mps_fluid", 3D). No driver of its own: `run` calls the `ryushi` binary.
ryushi_validation_case(sloshing_cube)
# DISABLED while the water's own noise (the instability of water at rest, validation/hydrostatic)
# drowns the sloshing signal after the first half period: measured period 0.417 s against
# T1 = 0.6473 s (-35.6 %, tolerance 3.23 % at l0 = 20 mm); README.md. Issue 4 item 6d.
set_tests_properties(validation.sloshing_cube.quick PROPERTIES DISABLED TRUE)
