#!/usr/bin/env bash
# Checks (or with --fix, applies) .clang-format on the C++ sources git knows about or would add.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

fix=0
case "${1:-}" in
  "") ;;
  --fix) fix=1 ;;
  *) echo "usage: $0 [--fix]" >&2; exit 2 ;;
esac

clang_format="$(command -v clang-format || command -v clang-format-14 || true)"
if [[ -z "$clang_format" ]]; then
  echo "check-format: clang-format not found (run scripts/setup.sh)" >&2
  exit 1
fi

dirs=()
for d in core native-tests bench bindings; do [[ -d "$d" ]] && dirs+=("$d"); done

files=()
if ((${#dirs[@]})); then
  # -c lists tracked files that may have been deleted in the worktree, hence the -f test.
  while IFS= read -r -d '' f; do
    [[ -f "$f" ]] && files+=("$f")
  done < <(git ls-files -z -co --exclude-standard -- "${dirs[@]}" |
    grep -zE '\.(h|hh|hpp|hxx|c|cc|cpp|cxx|ipp|inl)$' || true)
fi

echo "check-format: $("$clang_format" --version | head -1), ${#files[@]} files in ${dirs[*]:-(none)}"
((${#files[@]})) || exit 0

if ((fix)); then
  "$clang_format" -i "${files[@]}"
  echo "check-format: formatted ${#files[@]} files"
  exit 0
fi

offenders=()
for f in "${files[@]}"; do
  "$clang_format" --dry-run --Werror "$f" >/dev/null 2>&1 || offenders+=("$f")
done

if ((${#offenders[@]})); then
  echo "check-format: ${#offenders[@]} file(s) not formatted:"
  printf '  %s\n' "${offenders[@]}"
  echo "check-format: fix with 'npm run format' (bash scripts/check-format.sh --fix)"
  exit 1
fi
echo "check-format: ok"
