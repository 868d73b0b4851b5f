# Writes OUTPUT from version.cpp.in with the project version and the git
# commit of SOURCE_DIR, only when they changed (so a build without a new
# commit recompiles nothing). Run by this folder's CMakeLists.txt at every build.
# -DCOOP_GIT_COMMIT=... overrides the commit (a build from a tarball).
if(NOT COOP_GIT_COMMIT)
  find_package(Git QUIET)
  set(COOP_GIT_COMMIT unknown)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                    OUTPUT_VARIABLE commit RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    if(rc EQUAL 0)
      set(COOP_GIT_COMMIT ${commit})
      execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} diff-index --quiet HEAD --
                      RESULT_VARIABLE dirty ERROR_QUIET)
      if(NOT dirty EQUAL 0)
        string(APPEND COOP_GIT_COMMIT "+dirty")
      endif()
    endif()
  endif()
endif()
configure_file(${TEMPLATE} ${OUTPUT}.tmp @ONLY)
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
