# Validation cases: every validation/<case>/ with a CMakeLists.txt builds its drivers into
# <build>/validation/<case>/ and registers its quick run with ryushi_validation_case(<case>).
# Its `run` script finds the drivers through RYUSHI_BUILD_DIR (docs/validation.md).

# validation.<case>.quick: `validation/<case>/run --quick`, CTest label `validation`.
function(ryushi_validation_case name)
  add_test(NAME validation.${name}.quick
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run --quick --out ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(validation.${name}.quick PROPERTIES
    LABELS "validation"
    ENVIRONMENT "RYUSHI_BUILD_DIR=${PROJECT_BINARY_DIR}")
endfunction()

file(GLOB case_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${case_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# validation.fits: the sloshing fits against signals whose answer is known (label unit).
add_test(NAME validation.fits COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lib/fits_test.py)
set_tests_properties(validation.fits PROPERTIES LABELS "unit")
