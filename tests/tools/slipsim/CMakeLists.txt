# The CLI end to end: exit codes, one-line errors, JSON, --help on every subcommand.
set(SLIPSIM $<TARGET_FILE:slipsim>)
set(CLI_TEST ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh)
add_test(NAME slipsim_cli COMMAND bash ${CLI_TEST} ${SLIPSIM} ${CMAKE_SOURCE_DIR})
set_tests_properties(slipsim_cli PROPERTIES LABELS scene)
