# Read by ctest before it runs any test (TEST_INCLUDE_FILES): no test uses the
# persistent JIT compile cache in the user's home; the cache's own tests set
# AILS_JIT_CACHE to a temporary directory themselves.
set(ENV{AILS_JIT_CACHE} "off")
