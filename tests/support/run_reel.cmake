# run_reel(args...): runs "${REEL}" args... and stops the script with reel's output if it
# fails. Included by the bench smoke scripts (cmake -P), which pass REEL.
function(run_reel)
    execute_process(COMMAND "${REEL}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                    ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        list(JOIN ARGN " " args)
        message(FATAL_ERROR "reel ${args} failed (${rc}): ${out}${err}")
    endif()
endfunction()
