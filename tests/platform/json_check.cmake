# Runs CMD_A and CMD_B ("|"-separated), which write the JSON documents A and B,
# then checks: every dotted path in KEYS ("|"-separated, e.g. tree.prim_visits)
# has the same value in A and B; every "x=y" in SAME_IN_B has path x equal to
# path y within B; every "x=y" in ACROSS has path x of A equal to path y of B
# (objects compared whole). With A_FROM_STDOUT, A is what CMD_A prints (as
# --print-config does) and is written to A. Array elements are numbered
# (hardware.0.cycles).
function(json_get out doc path)
  string(REPLACE "." ";" parts "${path}")
  string(JSON v ERROR_VARIABLE err GET "${doc}" ${parts})
  if(err)
    message(FATAL_ERROR "${path}: ${err}")
  endif()
  set(${out} "${v}" PARENT_SCOPE)
endfunction()

foreach(which A B)
  string(REPLACE "|" ";" cmd "${CMD_${which}}")
  file(REMOVE "${${which}}")
  execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${cmd}: exit ${rc}\n${out}${err}")
  endif()
  if(A_FROM_STDOUT AND which MATCHES "^A$")
    file(WRITE "${A}" "${out}")
  endif()
  file(READ "${${which}}" doc_${which})
endforeach()
# Every "x=y" of `pairs`: path x of the document in variable `doc_x` (the
# file `name_x`) equals path y of the one in `doc_y`.
function(check_pairs pairs doc_x name_x doc_y name_y)
  string(REPLACE "|" ";" pairs "${pairs}")
  foreach(p IN LISTS pairs)
    string(REPLACE "=" ";" xy "${p}")
    list(GET xy 0 x)
    list(GET xy 1 y)
    json_get(vx "${${doc_x}}" ${x})
    json_get(vy "${${doc_y}}" ${y})
    if(NOT vx STREQUAL vy)
      message(FATAL_ERROR "${x} is ${vx} in ${name_x}, ${y} is ${vy} in ${name_y}")
    endif()
    message(STATUS "${x} in ${name_x} = ${y} in ${name_y} = ${vx}")
  endforeach()
endfunction()
string(REGEX REPLACE "([^|]+)" "\\1=\\1" same_paths "${KEYS}")  # KEYS: the same path in A and B
check_pairs("${same_paths}" doc_A "${A}" doc_B "${B}")
check_pairs("${SAME_IN_B}" doc_B "${B}" doc_B "${B}")
check_pairs("${ACROSS}" doc_A "${A}" doc_B "${B}")
