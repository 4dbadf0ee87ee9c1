# Validation case `creep_smooth`: creep to rupture of a smooth specimen against references.md 4.3
# through the CLI (solver "static_solid", material "creep"). No driver of its own.
ryushi_validation_case(creep_smooth)
