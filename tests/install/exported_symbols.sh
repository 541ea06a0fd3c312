#!/usr/bin/env bash
# Checks what a shared library of hrt exports (nm -D --defined-only, demangled): hrt's API and the
# C++ standard library's template instances only. Fails on anything of what the libraries are
# built from: stb_image (stbi_*), pugixml, libzip, polyclipping (ClipperLib), the XML readers'
# insides (hrt::xml::detail), or any other symbol outside the allow-list. Prints the count.
#
#   exported_symbols.sh LIBRARY.so
set -euo pipefail
lib=$1
symbols=$(nm -D --defined-only --demangle "$lib" | cut -d' ' -f3-)
[[ -n "$symbols" ]] || { echo "$lib exports nothing" >&2; exit 1; }
forbidden=$(grep -E 'stbi|stbrp|pugi|(^|[^a-z_])zip_|ClipperLib|hrt::xml::detail|hrt::io::' <<<"$symbols" || true)
if [[ -n "$forbidden" ]]; then
  echo "$lib exports what it is built from:" >&2
  head -20 <<<"$forbidden" >&2
  exit 1
fi
# hrt:: and hrt_ (the API, and the few HRT_INTERNAL_API functions libhrt_import calls), then what
# the compiler emits for them and for std:: templates they instantiate.
allowed='^((typeinfo( name)?|vtable|VTT|guard variable|construction vtable) for )?((hrt::|hrt_)|std::|__gnu_cxx::|void std::|bool std::|unsigned long std::|char\* std::)'
other=$(grep -Ev "$allowed" <<<"$symbols" | grep -Ev '^_(init|fini|edata|end|_bss_start)$|^__bss_start$|^_edata$|^_end$' || true)
if [[ -n "$other" ]]; then
  echo "$lib exports symbols outside the allow-list:" >&2
  head -20 <<<"$other" >&2
  exit 1
fi
echo "$(basename "$lib"): $(wc -l <<<"$symbols") exported symbols ($(grep -c '^hrt_' <<<"$symbols") C functions)"
