# Validation case `conforming_shapes`: shape-generated boundary-conforming bodies (a quarter
# ring, a slanted quadrilateral, a pentagon) against Lame and Kirsch through the CLI. No driver
# of its own: `run` calls the `ryushi` binary of the build directory.
ryushi_validation_case(conforming_shapes)
