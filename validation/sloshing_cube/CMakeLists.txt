# Validation case `sloshing_cube`: free sloshing in a 0.30 m cube half full, through the CLI
# (solver "mps_fluid", 3D). No driver of its own: `run` calls the `ryushi` binary.
# Quick: l0 = 20 mm, dt = 2 ms, pressure_gradient "symmetric_relative" (README.md, sixth slice):
# the modal period against T1 = 0.6473 s, tolerance 3.23 %. It was DISABLED through the fifth
# slice, when the converged period was 5-7 % fast.
ryushi_validation_case(sloshing_cube)
