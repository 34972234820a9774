#!/usr/bin/env bash
# The test format.clang_format: every C++ file git tracks is as clang-format
# (.clang-format, Debian 12's clang-format 14) writes it. On a failure it lists
# the files; `clang-format -i FILE` formats one. Exit 77 (skipped) without git
# metadata or clang-format, e.g. in an exported source tree.
set -uo pipefail
cd "$1" || exit 1
command -v clang-format >/dev/null || { echo "format: clang-format not found"; exit 77; }
git rev-parse --is-inside-work-tree >/dev/null 2>&1 || { echo "format: not a git checkout"; exit 77; }
bad=()
while IFS= read -r f; do
  [ -f "$f" ] || continue  # deleted but not yet committed
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done < <(git ls-files '*.cpp' '*.h')
if [ ${#bad[@]} -gt 0 ]; then
  echo "format: ${#bad[@]} file(s) not as .clang-format writes them (clang-format -i FILE):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "format: every tracked .cpp and .h file as .clang-format writes it"
