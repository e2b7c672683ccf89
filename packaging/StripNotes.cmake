# Run by CPack (CPACK_PRE_BUILD_SCRIPTS) on its staging tree, after CPACK_STRIP_FILES: strip
# without arguments leaves the .comment and .note sections, which dh_strip removes (lintian:
# binary-has-unneeded-section).
file(GLOB programs "${CPACK_TEMPORARY_INSTALL_DIRECTORY}/usr/bin/*")
foreach(program IN LISTS programs)
    execute_process(
        COMMAND "${CPACK_MAGBENCH_STRIP}" --remove-section=.comment --remove-section=.note "${program}"
        RESULT_VARIABLE failed)
    if(failed)
        message(FATAL_ERROR "strip ${program} failed")
    endif()
endforeach()
