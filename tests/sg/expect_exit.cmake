# Runs a program and checks its exact exit status and, optionally, its output (stdout and
# stderr together) against a regular expression: ctest itself can only tell zero from nonzero,
# and ignores the status when it matches output. Run as
#   cmake -DPROGRAM=path "-DARGS=a|b|c" -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=regex" -P expect_exit.cmake
# ARGS is '|'-separated because ';' would split the -D argument. -DINPUT=file, where given, is
# the program's standard input.
string(REPLACE "|" ";" args "${ARGS}")
set(input "")
if(DEFINED INPUT)
    set(input INPUT_FILE "${INPUT}")
endif()
execute_process(COMMAND ${PROGRAM} ${args} ${input}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT "${status}" STREQUAL "${EXPECT_EXIT}")
    message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_EXIT}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT "${out}${err}" MATCHES "${EXPECT_OUTPUT}")
    message(FATAL_ERROR "output does not match: ${EXPECT_OUTPUT}")
endif()
