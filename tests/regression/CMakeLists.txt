# Every case under cases/ runs through the CLI (coarse) and must finish with exit code 0 with
# the probe values of expected/<case>.csv (each within its tolerance, whose reason the file
# gives; probe_values.py). regression_args_<case>: extra arguments that keep a case's run short.
# dam_break_2d (mps_fluid, 1 s, ~4000 steps): the first 30 ms (30 steps: release and the
# start of the collapse), one thread (on a loaded 2-core machine OpenMP's spinning barriers
# make 2 threads 10x slower; also under ASan).
set(regression_args_dam_break_2d --set simulation.end_time=0.03 --threads 1)
# sloshing_2d: 20 ms after a settled start of 20 steps (the case's 1000 take ~10 s; under ASan minutes).
set(regression_args_sloshing_2d --set simulation.end_time=0.02 --set mps_fluid.settle_steps=20 --threads 1)
# elastic_wall_2d (mps_fluid + static_solid): 30 ms after a settled start of 50 steps.
set(regression_args_elastic_wall_2d --set simulation.end_time=0.03 --set mps_fluid.settle_steps=50 --threads 1)
file(GLOB case_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/cases/*)
foreach(dir ${case_dirs})
  if(EXISTS ${dir}/case.toml)
    get_filename_component(name ${dir} NAME)
    set(expected ${CMAKE_CURRENT_SOURCE_DIR}/expected/${name}.csv)
    if(NOT EXISTS ${expected})
      message(FATAL_ERROR "cases/${name} has no expected probe values: tests/regression/expected/${name}.csv "
                          "(tests/regression/probe_values.py write)")
    endif()
    add_test(NAME regression.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh ${expected} ${CMAKE_CURRENT_BINARY_DIR}/${name}
                     $<TARGET_FILE:ryushi> ${dir}/case.toml ${regression_args_${name}})
    add_test(NAME regression.${name}.check COMMAND $<TARGET_FILE:ryushi> check ${dir}/case.toml)
    set_tests_properties(regression.${name} regression.${name}.check PROPERTIES LABELS "regression")
  endif()
endforeach()

# Bad input: exit code 1 and one clear line naming the file, line, key or particle.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh)
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/bad)
function(ryushi_error_test name pattern)
  add_test(NAME regression.error.${name} COMMAND ${expect} "${pattern}" $<TARGET_FILE:ryushi> ${ARGN})
  set_tests_properties(regression.error.${name} PROPERTIES LABELS "regression")
endfunction()
ryushi_error_test(unknown_key "unknown_key.toml:4: key 'simulation.end_tme'.*end_time" check ${bad}/unknown_key.toml)
ryushi_error_test(wrong_unit "wrong_unit.toml:10: key 'materials.steel.young'.*mm" check ${bad}/wrong_unit.toml)
ryushi_error_test(syntax "syntax.toml:1:[0-9]+: TOML syntax error" check ${bad}/syntax.toml)
ryushi_error_test(outside_domain "body 'column'.*outside the domain" run ${bad}/outside_domain.toml -o ${CMAKE_CURRENT_BINARY_DIR}/bad_out)
ryushi_error_test(overlap "bodies 'a' and 'b' overlap" check ${bad}/overlap.toml)
ryushi_error_test(missing_file "no_such_case.toml" check ${bad}/no_such_case.toml)
ryushi_error_test(bad_override "--set" check ${PROJECT_SOURCE_DIR}/cases/dam_break_2d/case.toml --set simulation.dimension.x=1)
ryushi_error_test(unknown_solver "simulation.solver" check ${PROJECT_SOURCE_DIR}/cases/dam_break_2d/case.toml --set simulation.solver=magic)

# What run refuses before its first step, check refuses too (hostile input, issue 19).
ryushi_error_test(solid_cg "key 'static_solid.linear_solver': 'cg_jacobi' needs a symmetric" check ${bad}/solid_cg.toml)
ryushi_error_test(output_field "key 'output.fields': no field 'pressure' in this run" check ${bad}/output_field.toml)
ryushi_error_test(picture_field "key 'output.picture_field': no field 'pressure'" check ${bad}/picture_field.toml)
ryushi_error_test(probe_field "probe 'tip': no field 'velocity' in this run" check ${bad}/probe_field.toml)
ryushi_error_test(empty_region "boundary 'pull': its region selects no solid particle" check ${bad}/empty_region.toml)
ryushi_error_test(under_held "body 'bar' is not held.*free to translate along y;" check ${bad}/under_held.toml)
ryushi_error_test(free_floating "free to translate along x, translate along y, rotate about the point \\(0.5, 0.2\\)" check ${bad}/free_floating.toml)
ryushi_error_test(one_point_held "free to rotate about the point \\(0.05, 0.05\\)" check ${bad}/one_point_held.toml)
ryushi_error_test(name_parent "key 'simulation.name': '../escaped' must be one file name" check ${bad}/name_parent.toml)
ryushi_error_test(name_absolute "key 'simulation.name': '/tmp/escaped' must be one file name" check ${bad}/name_absolute.toml)
ryushi_error_test(name_dot "key 'simulation.name': '.' must be one file name" check ${bad}/name_dot.toml)
ryushi_error_test(name_long "key 'simulation.name': must be at most 200 characters" check ${bad}/name_long.toml)
ryushi_error_test(radius_huge "key 'mps.re_laplacian': must be at most 8" check ${bad}/radius_huge.toml)
ryushi_error_test(radius_overflow "key 'mps.re_laplacian': must be at most 8.*1e\\+300" check ${bad}/radius_overflow.toml)
ryushi_error_test(duplicate_particle "body 'bar': particles 13 at \\(0.35, 0.15\\) and 40 at \\(0.35, 0.15\\) are 0 m apart" check ${bad}/duplicate_particle.toml)
ryushi_error_test(csv_kind "csv_kind.csv:19: kind 'fluid' does not fit the body's kind 'solid'" check ${bad}/csv_kind.toml)
ryushi_error_test(blow_up "step [0-9]+ \\(t = .*\\): particle [0-9]+ of body 'water' at .* moves at .* m/s, faster than 47.6 m/s \\(20 times the case's speed scale\\): the run has blown up" run ${bad}/blow_up.toml -q -o ${CMAKE_CURRENT_BINARY_DIR}/blow_up)
add_test(NAME regression.warning.fixed_time_step COMMAND $<TARGET_FILE:ryushi> check ${bad}/blow_up.toml)
set_tests_properties(regression.warning.fixed_time_step PROPERTIES LABELS "regression" PASS_REGULAR_EXPRESSION
                     "warning: simulation.time_step = 0.01 s exceeds the stable estimate 0.000841 s of mps_fluid: Courant number 0.2 at 2.38 m/s")
# A wall_force probe on a wall thinner than the gradient's radius reads low: a warning at check
# (two layers at re_gradient = 3.1 l0), none with the case's own three layers.
add_test(NAME regression.warning.thin_wall_force COMMAND $<TARGET_FILE:ryushi> check
         ${PROJECT_SOURCE_DIR}/cases/dam_break_2d/case.toml --set bodies.tank.wall_layers=2)
set_tests_properties(regression.warning.thin_wall_force PROPERTIES LABELS "regression" PASS_REGULAR_EXPRESSION
                     "warning: .*probe 'far_wall_force' reads the force on body 'tank', whose 2 wall layer\\(s\\) are thinner than the pressure gradient's radius 3.1 l0.*wall_layers = 3 covers it")
add_test(NAME regression.warning.thick_wall_force COMMAND $<TARGET_FILE:ryushi> check ${PROJECT_SOURCE_DIR}/cases/dam_break_2d/case.toml)
set_tests_properties(regression.warning.thick_wall_force PROPERTIES LABELS "regression" FAIL_REGULAR_EXPRESSION "thinner than")
# SIGINT and SIGTERM: the run stops after its step, summary.json says "interrupted", exit 130/143.
foreach(sig INT TERM)
  if(sig STREQUAL "INT")
    set(code 130)
  else()
    set(code 143)
  endif()
  add_test(NAME regression.interrupt.${sig}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh ${sig} ${code} $<TARGET_FILE:ryushi>
                   ${PROJECT_SOURCE_DIR}/cases/dam_break_2d/case.toml ${CMAKE_CURRENT_BINARY_DIR}/interrupt_${sig})
  set_tests_properties(regression.interrupt.${sig} PROPERTIES LABELS "regression")
endforeach()
# Checkpoint and restart: a run stopped after its first checkpoint (KILL: a crash; INT: a
# graceful stop, which writes one more) and restarted ends with the files of the run that was
# not stopped, byte for byte: the fluid (1 and 2 threads), the fluid and a static solid, one
# way and two way.
set(restart_cases dam_break_2d dam_break_2d elastic_wall_2d elastic_wall_2d)
set(restart_names dam_break_2d dam_break_2d_2threads elastic_wall_2d elastic_wall_2d_two_way)
set(restart_args_dam_break_2d --set simulation.end_time=0.04 --set output.interval=0.01
    --set output.checkpoint_interval=0.01 --threads 1)
set(restart_args_dam_break_2d_2threads --set simulation.end_time=0.04 --set output.interval=0.01
    --set output.checkpoint_interval=0.01 --threads 2)
set(restart_args_elastic_wall_2d --set simulation.end_time=0.1 --set mps_fluid.settle_steps=20
    --set output.interval=0.02 --set output.checkpoint_interval=0.02 --threads 1)
set(restart_args_elastic_wall_2d_two_way ${restart_args_elastic_wall_2d} --set coupling.two_way=true)
foreach(k RANGE 3)
  list(GET restart_cases ${k} case)
  list(GET restart_names ${k} name)
  foreach(sig KILL INT)
    add_test(NAME regression.restart.${name}.${sig}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart.sh ${sig} $<TARGET_FILE:ryushi>
                     ${PROJECT_SOURCE_DIR}/cases/${case}/case.toml ${CMAKE_CURRENT_BINARY_DIR}/restart_${name}_${sig}
                     ${restart_args_${name}})
    set_tests_properties(regression.restart.${name}.${sig} PROPERTIES LABELS "regression")
  endforeach()
endforeach()
ryushi_error_test(restart_without_checkpoint "checkpoint '.*/no_such_run/checkpoint.ryushi': cannot be read"
                  run ${PROJECT_SOURCE_DIR}/cases/dam_break_2d/case.toml --restart ${CMAKE_CURRENT_BINARY_DIR}/no_such_run)
ryushi_error_test(restart_with_output "--restart DIR goes on in DIR: give no -o with it"
                  run ${PROJECT_SOURCE_DIR}/cases/dam_break_2d/case.toml --restart a -o b)
ryushi_error_test(too_many_particles "key 'simulation.particle_spacing': the bodies make more than [0-9.e+]+ particles, the most that fit in simulation.max_memory = 4 GB"
                  check ${bad}/too_many_particles.toml --set simulation.max_memory=4)
ryushi_error_test(too_many_particles_machine "key 'simulation.particle_spacing': the bodies make more than [0-9.e+]+ particles, the most that fit in the machine's memory"
                  check ${bad}/too_many_particles.toml)
ryushi_error_test(too_many_snapshots "key 'output.interval': 1e-06 s gives 1e\\+07 snapshots" check ${bad}/too_many_snapshots.toml)
ryushi_error_test(layers_overflow "key 'bodies.tank.wall_layers': must be in \\[0, 16\\] \\(got 2147483647\\)" check ${bad}/layers_overflow.toml)
# bad/run/: inputs check passes (they are valid) whose run fails for a numerical reason.
ryushi_error_test(iteration_budget "bicgstab_ilut did not converge: it reached its iteration budget \\(1 iterations\\) with relative residual .*static_solid.max_iterations = 1: raise it"
                  run ${bad}/run/iteration_budget.toml -q -o ${CMAKE_CURRENT_BINARY_DIR}/iteration_budget)
file(GLOB bad_cases ${bad}/*.toml)
add_test(NAME regression.check_agrees_with_run
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_agrees.sh $<TARGET_FILE:ryushi> ${CMAKE_CURRENT_BINARY_DIR}/agree ${bad_cases})
set_tests_properties(regression.check_agrees_with_run PROPERTIES LABELS "regression")

add_test(NAME regression.version COMMAND $<TARGET_FILE:ryushi> --version)
set_tests_properties(regression.version PROPERTIES LABELS "regression" PASS_REGULAR_EXPRESSION "ryushi [0-9]+\\.[0-9]+\\.[0-9]+")
