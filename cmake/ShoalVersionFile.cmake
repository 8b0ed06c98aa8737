# Writes the version source file shoal::version is built from: the project
# version and, when the source is a git tree, `git describe --tags --always
# --dirty`. Included at configure time and run again (cmake -P) before every
# build, so --version names the commit that was built, not the one that was
# configured; configure_file leaves the file untouched while the text stays
# the same, so nothing is recompiled or relinked then.
#   in:  SHOAL_SOURCE_DIR, SHOAL_PROJECT_VERSION, SHOAL_VERSION_TEMPLATE, SHOAL_VERSION_OUT
#   out: SHOAL_GIT_DESCRIBE
set(SHOAL_GIT_DESCRIBE "")
if(NOT GIT_EXECUTABLE)
  find_program(GIT_EXECUTABLE git)
endif()
if(GIT_EXECUTABLE AND EXISTS ${SHOAL_SOURCE_DIR}/.git)
  execute_process(
    COMMAND ${GIT_EXECUTABLE} describe --tags --always --dirty
    WORKING_DIRECTORY ${SHOAL_SOURCE_DIR}
    OUTPUT_VARIABLE SHOAL_GIT_DESCRIBE
    OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET)
endif()
set(PROJECT_VERSION ${SHOAL_PROJECT_VERSION})
configure_file(${SHOAL_VERSION_TEMPLATE} ${SHOAL_VERSION_OUT} @ONLY)
