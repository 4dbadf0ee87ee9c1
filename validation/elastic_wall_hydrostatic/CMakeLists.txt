# Validation case `elastic_wall_hydrostatic`: water at rest against an elastic wall through the
# CLI (solver = ["mps_fluid", "static_solid"], coupling "fluid_solid"). No driver of its own.
ryushi_validation_case(elastic_wall_hydrostatic)
