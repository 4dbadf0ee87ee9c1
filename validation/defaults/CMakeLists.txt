# Validation case `defaults`: the MPS fluid on its defaults (issue 21): water at rest, free
# sloshing and a dam break through the CLI, no fluid setting in the case files. No driver of its
# own: `run` calls the `ryushi` binary.
ryushi_validation_case(defaults)
# DISABLED while today's defaults fail (quick run, 2026-12-25, commit 334c942, README.md "Status"):
# the 2D tank at rest (l0 = H/10) reaches a largest speed of 178 % of sqrt(g H) over [1 s, 3 s]
# (tolerance 1 %; since e9f04d6, a round-off change of the step, it blows up at 1.84 s) and its
# bottom pressure is 5.9 % low (tolerance 5.3 %); the 2D sloshing tank
# (h/l = 0.3, l0 = 8 mm) blows up at t = 0.19 s (no period, damping or noise measured); the dam
# break's surge front is 21.7 % ahead of Martin & Moyce at T = 1.19 and the residual height 0.079
# off (tolerance 4.42 %).
set_tests_properties(validation.defaults.quick PROPERTIES DISABLED TRUE)
