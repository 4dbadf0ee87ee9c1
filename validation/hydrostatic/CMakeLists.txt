# Validation case `hydrostatic`: water at rest in a 2D tank through the CLI (solver "mps_fluid").
# No driver of its own: `run` calls the `ryushi` binary of the build directory. Its defaults are
# the configuration that keeps the water at rest (README.md, sixth slice: hexagonal packing,
# symmetric pressure gradient, mixed source, re_gradient 3.1, settle_steps 1000,
# dynamic_stabilization 1.0): max speed 0.0075 m/s to 3 s against 1 % of sqrt(g H) = 0.0099 m/s,
# and the 50 x 30 pool of full mode 0.0020 m/s. The library defaults (square lattice, minimum
# gradient, no settling, no stabilization) still fail (0.25-0.39 m/s at 1-3 s).
ryushi_validation_case(hydrostatic)
