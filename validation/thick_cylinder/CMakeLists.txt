# Validation case `thick_cylinder`: the elastic-plastic thick cylinder of references.md 3.4 through
# the CLI (solver "static_solid", material "elastic_plastic"). No driver of its own.
ryushi_validation_case(thick_cylinder)
