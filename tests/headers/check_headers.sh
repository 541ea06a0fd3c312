#!/usr/bin/env bash
# Compiles each public header on its own, as the first and only include of a translation unit:
# a header that uses something it does not include fails here, whatever order users include in.
#   check_headers.sh CXX CC INCLUDE_DIR... -- [HEADER...]
# Without headers: every include/hrt/*.hpp (C++20) and capi/hrt.h (as C99 and as C++) of the tree
# this script is in.
set -euo pipefail
cxx=$1 cc=$2
shift 2
includes=()
while [[ $# -gt 0 && $1 != -- ]]; do includes+=("-I$1"); shift; done
[[ $# -gt 0 ]] && shift
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
headers=("$@")
if [[ ${#headers[@]} -eq 0 ]]; then
  headers=("$root"/include/hrt/*.hpp "$root/capi/hrt.h")
fi
failed=0
check() {   # compiler, flags..., header
  local header=${*: -1}
  if ! echo "#include \"$header\"" | "${@:1:$#-1}" -fsyntax-only -Wall -Wextra -Werror "${includes[@]}" - 2>"$tmp"; then
    echo "FAIL: $header does not compile on its own ($*)"
    sed 's/^/    /' "$tmp" | head -20
    failed=1
  fi
}
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
for h in "${headers[@]}"; do
  case $h in
    *.h)
      check "$cc" -std=c99 -pedantic -x c "$h"
      check "$cxx" -std=c++20 -x c++ "$h"
      ;;
    *) check "$cxx" -std=c++20 -x c++ "$h" ;;
  esac
done
[[ $failed -eq 0 ]] && echo "${#headers[@]} headers compile on their own"
exit $failed
