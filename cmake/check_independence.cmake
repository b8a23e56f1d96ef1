# The build's check that no reference code can inherit the solver's mistakes: nothing under
# references/ may include a solver or harness header or name the solver's namespace. A reference
# takes its inputs from the scenario's physics through references/parameterisation, written apart
# from the solver. Run with: cmake -DSOURCE_DIR=<repository> -P check_independence.cmake
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "check_independence.cmake: pass -DSOURCE_DIR=<the repository>")
endif()
# The test kinds' closed forms (harness/kinds/<kind>/predict.cpp) are held to the same rule.
file(GLOB_RECURSE sources LIST_DIRECTORIES false
     "${SOURCE_DIR}/references/*.h" "${SOURCE_DIR}/references/*.hpp" "${SOURCE_DIR}/references/*.cpp"
     "${SOURCE_DIR}/references/*.cc" "${SOURCE_DIR}/references/*.py")
file(GLOB kind_closed_forms LIST_DIRECTORIES false "${SOURCE_DIR}/harness/kinds/*/predict.cpp")
list(APPEND sources ${kind_closed_forms})
set(violations "")
foreach(file IN LISTS sources)
  file(STRINGS "${file}" lines)
  set(number 0)
  foreach(line IN LISTS lines)
    math(EXPR number "${number} + 1")
    if(line MATCHES "demcheck/solver|[\"<]harness/|solver::")
      file(RELATIVE_PATH relative "${SOURCE_DIR}" "${file}")
      string(APPEND violations "\n  ${relative}:${number}: ${line}")
    endif()
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR "references/ and the kinds' closed forms must not use the solver or the harness (a cross-check that shares "
                      "the solver's formulas inherits its mistakes; take inputs from "
                      "references/parameterisation instead):${violations}")
endif()
