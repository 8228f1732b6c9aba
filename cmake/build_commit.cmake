# Writes OUTPUT, a C++ file defining binnacle::cli::build_commit: the commit the program is built from
# (12 hex digits of `git rev-parse HEAD`, "-dirty" when tracked files differ from it), or the cache
# variable BINNACLE_COMMIT when given (a source tarball has no .git), else "unknown". Run at every build
# (the target binnacle_build_commit); the file is rewritten only when its text changes, so an unchanged
# commit recompiles nothing. The version itself is project(VERSION) in CMakeLists.txt, its one place.
#   cmake -DSOURCE_DIR=… -DOUTPUT=… [-DCOMMIT=…] -P build_commit.cmake
set(commit "${COMMIT}")
if(commit STREQUAL "")
  find_package(Git QUIET)
  if(GIT_FOUND AND EXISTS "${SOURCE_DIR}/.git")
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                    OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      set(commit "")
    else()
      execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" diff-index --quiet HEAD --
                      RESULT_VARIABLE dirty ERROR_QUIET)
      if(NOT dirty EQUAL 0)
        string(APPEND commit "-dirty")
      endif()
    endif()
  endif()
endif()
if(commit STREQUAL "")
  set(commit "unknown")
endif()
set(text "// Generated at build time by cmake/build_commit.cmake: do not edit.\nnamespace binnacle::cli {\nextern const char* const build_commit;\nconst char* const build_commit = \"${commit}\";\n}\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
else()
  set(old "")
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
