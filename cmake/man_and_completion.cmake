# The man pages and the shell completion, written at build time by the full program from its option table
# (apps/binnacle/man_pages.cpp, completion.cpp: `binnacle options --man DIR`, `--completion bash|zsh`), so
# they hold the very options, descriptions and examples --help prints. Included at the end of the top-level
# CMakeLists.txt. Everything here is installed with the program (COMPONENT runtime).
#
#   ${PROJECT_BINARY_DIR}/man/man1/*.1.gz              binnacle.1 and one page per command, gzip -9n (Debian
#                                                       policy: compressed, no name or time in the header)
#   ${PROJECT_BINARY_DIR}/completion/binnacle          bash  → <datadir>/bash-completion/completions/binnacle
#   ${PROJECT_BINARY_DIR}/completion/_binnacle         zsh   → <datadir>/zsh/vendor-completions/_binnacle
#
# The pages' names come from the table (one per command), so the rule's output is a stamp file: it runs
# again whenever binnacle-full changes, and writes the whole directory afresh.
find_program(BINNACLE_GZIP gzip REQUIRED)
set(binnacle_man_dir ${PROJECT_BINARY_DIR}/man/man1)
set(binnacle_completion_dir ${PROJECT_BINARY_DIR}/completion)
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/man/man_pages.stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${binnacle_man_dir}
  COMMAND $<TARGET_FILE:binnacle_cli_full> options --man ${binnacle_man_dir}
  COMMAND sh -c "${BINNACLE_GZIP} -9nf \"$0\"/*.1" ${binnacle_man_dir}
  COMMAND ${CMAKE_COMMAND} -E touch ${PROJECT_BINARY_DIR}/man/man_pages.stamp
  DEPENDS binnacle_cli_full
  COMMENT "Writing the man pages from the option table (binnacle options --man)"
  VERBATIM)
add_custom_command(
  OUTPUT ${binnacle_completion_dir}/binnacle ${binnacle_completion_dir}/_binnacle
  COMMAND ${CMAKE_COMMAND} -E make_directory ${binnacle_completion_dir}
  COMMAND $<TARGET_FILE:binnacle_cli_full> options --completion bash -o ${binnacle_completion_dir}/binnacle
  COMMAND $<TARGET_FILE:binnacle_cli_full> options --completion zsh -o ${binnacle_completion_dir}/_binnacle
  DEPENDS binnacle_cli_full
  COMMENT "Writing the bash and zsh completion from the option table (binnacle options --completion)"
  VERBATIM)
add_custom_target(binnacle_man_and_completion ALL
  DEPENDS ${PROJECT_BINARY_DIR}/man/man_pages.stamp ${binnacle_completion_dir}/binnacle ${binnacle_completion_dir}/_binnacle)

install(DIRECTORY ${binnacle_man_dir}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime
  FILES_MATCHING PATTERN "*.1.gz")
install(FILES ${binnacle_completion_dir}/binnacle DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
  COMPONENT runtime)
install(FILES ${binnacle_completion_dir}/_binnacle DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions
  COMPONENT runtime)
