#!/usr/bin/env bash
# Builds the Mesh_gradation manual (user manual and reference manual) with
# doxygen, as HTML, into the directory given as argument (default build-doc/,
# relative to the current directory). Runs from any working directory.
# Fails, with the warnings on stderr, if doxygen prints any warning.
# The formulas are rendered by MathJax 2, copied into the output from Debian's
# libjs-mathjax (or from $MATHJAX_DIR), so that the manual needs no network.
# doc/check_manual_render.sh checks in a browser that they render.
#
#   bash doc/build_manual.sh [output directory]     # then open <output>/index.html
set -euo pipefail

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
output_dir=${1:-build-doc}
command -v doxygen > /dev/null || { echo "build_manual.sh: doxygen not found (apt-get install doxygen)" >&2; exit 2; }
mathjax_dir=${MATHJAX_DIR:-/usr/share/javascript/mathjax}
[ -f "$mathjax_dir/MathJax.js" ] ||
  { echo "build_manual.sh: MathJax 2 not found in $mathjax_dir (apt-get install libjs-mathjax, or set MATHJAX_DIR)" >&2; exit 2; }
mkdir -p "$output_dir"
output_dir=$(cd "$output_dir" && pwd)

# The manual cites the examples as Mesh_gradation/<file>, as CGAL's manuals do:
# they are in examples/Mesh_gradation/, and the Doxyfile's EXAMPLE_PATH is examples/.
work_dir=$(mktemp -d)
trap 'rm -rf "$work_dir"' EXIT

log="$output_dir/doxygen_warnings.log"   # WARN_LOGFILE of the Doxyfile
messages="$work_dir/doxygen_messages.log"
rm -f "$log"
status=0
(cd "$source_dir" &&
  MG_SOURCE_DIR="$source_dir" MG_OUTPUT_DIR="$output_dir" \
    doxygen doc/Doxyfile) > "$messages" 2>&1 || status=$?

# WARN_AS_ERROR=FAIL_ON_WARNINGS makes doxygen exit non-zero on a warning; the
# warning log and everything else doxygen printed (QUIET=YES: nothing, unless
# the configuration itself is faulty) are checked as well, so that nothing
# doxygen reports can pass unnoticed.
if [ -s "$log" ] || [ -s "$messages" ]; then
  echo "build_manual.sh: doxygen warnings:" >&2
  [ ! -s "$log" ] || cat "$log" >&2
  [ ! -s "$messages" ] || cat "$messages" >&2
  [ "$status" -ne 0 ] || status=1
fi
if [ "$status" -ne 0 ]; then
  echo "build_manual.sh: FAILED (status $status)" >&2
  exit "$status"
fi

# MathJax 2 where the Doxyfile's MATHJAX_RELPATH points: the loader, the TeX input, the
# HTML-CSS output with its TeX fonts, and the extensions (tex2jax, menus); not the
# other fonts, the unpacked sources or the translations. Links are followed (Debian
# links the fonts from fonts-mathjax).
rm -rf "$output_dir/mathjax"
for part in MathJax.js extensions jax/element jax/input/TeX jax/output/HTML-CSS/config.js \
            jax/output/HTML-CSS/jax.js jax/output/HTML-CSS/imageFonts.js jax/output/HTML-CSS/autoload \
            jax/output/HTML-CSS/fonts/TeX fonts/HTML-CSS/TeX; do
  mkdir -p "$(dirname "$output_dir/mathjax/$part")"
  cp -rL "$mathjax_dir/$part" "$output_dir/mathjax/$part"
done
echo "build_manual.sh: manual written to $output_dir/index.html"
