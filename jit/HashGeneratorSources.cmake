# Writes OUTPUT, a header defining AILS_JIT_GENERATOR_HASH: the SHA-256 over the
# names and contents of SOURCES (a ;-list, relative to ROOT), so that any change
# to the code generator gives the persistent compile cache a new key. The
# header is rewritten only when the hash changes.
set(digests "")
foreach(source IN LISTS SOURCES)
  file(SHA256 "${ROOT}/${source}" digest)
  string(APPEND digests "${source} ${digest}\n")
endforeach()
string(SHA256 hash "${digests}")
file(WRITE "${OUTPUT}.new" "#pragma once\n#define AILS_JIT_GENERATOR_HASH \"${hash}\"\n")
configure_file("${OUTPUT}.new" "${OUTPUT}" COPYONLY)
file(REMOVE "${OUTPUT}.new")
