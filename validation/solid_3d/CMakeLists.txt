# Validation case `solid_3d`: 3D block under uniaxial tension and square cantilever under tip
# shear through the CLI (solver "static_solid"). No driver of its own: `run` calls the `ryushi`
# binary of the build directory on cases/block_tension_3d and cases/cantilever_3d. The quick run
# takes 1-4 min here; its cantilever metric (b/l0 = 12) uses gmres_amg, so it needs hypre.
ryushi_validation_case(solid_3d)
