# Runs the old caller built against the v0.1.0 headers (OLD) and against the
# current headers (NEW); the numbers (all lines but the header line) must agree.
execute_process(COMMAND "${OLD}" OUTPUT_VARIABLE out_old RESULT_VARIABLE rc_old)
execute_process(COMMAND "${NEW}" OUTPUT_VARIABLE out_new RESULT_VARIABLE rc_new)
if(NOT rc_old EQUAL 0 OR NOT rc_new EQUAL 0)
  message(FATAL_ERROR "old caller failed: v0.1.0 headers rc=${rc_old}, current headers rc=${rc_new}\n${out_old}${out_new}")
endif()
string(REGEX REPLACE "^[^\n]*\n" "" num_old "${out_old}")
string(REGEX REPLACE "^[^\n]*\n" "" num_new "${out_new}")
message(STATUS "v0.1.0 headers:\n${out_old}current headers:\n${out_new}")
if(NOT num_old STREQUAL num_new)
  message(FATAL_ERROR "the v0.1.0 caller and the current caller disagree")
endif()
