#!/usr/bin/env bash
# The style check of the test command (ctest: style/clang-format): every C++ file of the tree
# (third_party/ aside) is as `.clang-format` formats it. On failure it names the files and shows
# the start of the change; `scripts/check-format.sh --fix` reformats them in place.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null ||
  { echo "check-format: clang-format missing (scripts/install-deps.sh installs it)" >&2; exit 1; }
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  # Tracked and untracked-but-not-ignored files: a new file is checked (and fixed) before its
  # `git add`; a deleted one that git still lists is skipped.
  mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.h' |
    grep -v '^third_party/' | sort -u | while read -r f; do [ -f "$f" ] && echo "$f"; done)
else
  mapfile -t files < <(find app bench core fuzz graph passes tests -name '*.cpp' -o -name '*.h' | sort)
fi
if [ "${1:-}" = --fix ]; then
  clang-format -i "${files[@]}"
  echo "check-format: formatted ${#files[@]} files"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files differ from .clang-format (scripts/check-format.sh --fix):" >&2
  for f in "${bad[@]}"; do
    echo "  $f" >&2
  done
  clang-format "${bad[0]}" | diff -u "${bad[0]}" - | head -20 >&2 || true
  exit 1
fi
echo "check-format: ${#files[@]} files follow .clang-format ($(clang-format --version | sed 's/.*version //'))"
