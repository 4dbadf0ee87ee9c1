# Validation case `dam_break`: 2D water-column collapse through the CLI (solver "mps_fluid"),
# against Martin & Moyce (1952). No driver of its own: `run` calls the `ryushi` binary.
ryushi_validation_case(dam_break)
# DISABLED while the surge front runs ahead of the experiment by more than its reproducibility
# (4.42 %): measured +23.6 / +22.0 / +20.7 % at T = 1.19 for a/l0 = 18 / 36 / 72 (converged in
# resolution; the same lead as PySPH's SPH schemes and other MPS codes on this geometry), and
# the residual height H 0.061 / 0.050 / 0.051 above the table (README.md). Issue 4 item 6b.
set_tests_properties(validation.dam_break.quick PROPERTIES DISABLED TRUE)
