#!/bin/sh
# Fails, listing the files, when a C++ file of the repository differs from
# what clang-format (.clang-format at the root) makes of it. `--fix` rewrites them.
set -eu
cd "$(dirname "$0")/.."
format=$(command -v clang-format-14 || command -v clang-format)
if [ "${1:-}" = "--fix" ]; then
  git ls-files '*.cpp' '*.h' | xargs "$format" -i
  exit 0
fi
bad=$(git ls-files '*.cpp' '*.h' | while read -r f; do "$format" "$f" | cmp -s "$f" - || echo "$f"; done)
if [ -n "$bad" ]; then
  echo "not formatted (run scripts/check-format.sh --fix):"
  echo "$bad"
  exit 1
fi
echo "format: $(git ls-files '*.cpp' '*.h' | wc -l) files formatted"
