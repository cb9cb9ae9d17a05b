# `ails evolve report` and `export` on a read-only archive (the file and its
# folder without write bits) read it and write nothing: the archive's bytes and
# mtime stay, and no -wal or -shm file appears. Tests run as root in CI, and
# root writes through missing write bits, so there the commands also run as
# the user nobody (setpriv), for whom the permissions hold; where that cannot
# be done the test says so and checks the rest.
set(RO ${WORK}/readonly-archive)
if(EXISTS ${RO})
  file(CHMOD_RECURSE ${RO} DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE FILE_PERMISSIONS OWNER_READ
       OWNER_WRITE)
endif()
file(REMOVE_RECURSE ${RO} ${WORK}/readonly-export)
file(MAKE_DIRECTORY ${RO} ${WORK}/readonly-export)
file(COPY_FILE ${SRC}/docs/evolve-train10/train.sqlite ${RO}/train.sqlite)
file(CHMOD ${WORK}/readonly-export PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_WRITE
     GROUP_EXECUTE WORLD_READ WORLD_WRITE WORLD_EXECUTE)
file(CHMOD ${RO}/train.sqlite PERMISSIONS OWNER_READ GROUP_READ WORLD_READ)
file(CHMOD ${RO} PERMISSIONS OWNER_READ OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
file(SHA256 ${RO}/train.sqlite hash_before)
file(TIMESTAMP ${RO}/train.sqlite mtime_before "%s" UTC)

set(as_user "")
execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(uid STREQUAL "0")
  find_program(SETPRIV setpriv)
  set(nobody ${SETPRIV} --reuid=65534 --regid=65534 --clear-groups)
  if(SETPRIV)
    execute_process(COMMAND ${nobody} ${AILS} --help RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(SETPRIV AND rc EQUAL 0)
    set(as_user ${nobody})
  else()
    message(STATUS "running as root and cannot run ails as nobody here: the write bits are not checked, only that "
                   "nothing is written")
  endif()
endif()

include(${CMAKE_CURRENT_LIST_DIR}/ExpectCommand.cmake)

expect_ok(${as_user} ${AILS} evolve report ${RO}/train.sqlite)
if(NOT out MATCHES "## Answers per operator")
  message(FATAL_ERROR "the report of the read-only archive is incomplete: ${out}")
endif()
expect_ok(${as_user} ${AILS} evolve export ${RO}/train.sqlite --top 2 --out ${WORK}/readonly-export)
file(GLOB exported ${WORK}/readonly-export/rank*.rh)
list(LENGTH exported count)
if(NOT count EQUAL 2)
  message(FATAL_ERROR "expected 2 exported heuristics, got ${exported}")
endif()

file(SHA256 ${RO}/train.sqlite hash_after)
file(TIMESTAMP ${RO}/train.sqlite mtime_after "%s" UTC)
if(NOT hash_after STREQUAL hash_before OR NOT mtime_after STREQUAL mtime_before)
  message(FATAL_ERROR "reading the archive changed it")
endif()
file(GLOB side_files ${RO}/*-wal ${RO}/*-shm ${RO}/*-journal)
if(side_files)
  message(FATAL_ERROR "reading the archive left ${side_files}")
endif()
