# Every case under cases/ runs through the CLI (coarse) and must finish with exit code 0.
file(GLOB case_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/cases/*)
foreach(dir ${case_dirs})
  if(EXISTS ${dir}/case.toml)
    get_filename_component(name ${dir} NAME)
    add_test(NAME regression.${name}
             COMMAND $<TARGET_FILE:ryushi> run ${dir}/case.toml -o ${CMAKE_CURRENT_BINARY_DIR}/${name}
                     --quiet)
    set_tests_properties(regression.${name} PROPERTIES LABELS "regression")
  endif()
endforeach()
