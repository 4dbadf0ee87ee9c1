# Validation case `viscoplastic_bar`: the viscoplastic bar of references.md 4.1 through the CLI
# (solver "static_solid", material "viscoplastic"), by both methods. No driver of its own.
ryushi_validation_case(viscoplastic_bar)
