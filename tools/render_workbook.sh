#!/usr/bin/env bash
# Renders a result workbook as PNG pages through LibreOffice, to check that it opens and to
# look at the colour code. Not part of .ci/run (LibreOffice is large and slow to start).
#
#   apt-get install -y --no-install-recommends libreoffice-calc poppler-utils   # once
#   tools/render_workbook.sh out/short_term_fast_ferry.results.xlsx docs/img/short_term 1 4
#
# Arguments: workbook, output prefix, first page, last page (one page per sheet width).
set -euo pipefail
book=$1
prefix=$2
first=${3:-1}
last=${4:-99}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$book" "$work/book.xlsx"
(cd "$work" && timeout 180 libreoffice --headless --convert-to pdf book.xlsx >/dev/null 2>&1)
test -s "$work/book.pdf" || { echo "LibreOffice did not convert $book" >&2; exit 1; }
mkdir -p "$(dirname "$prefix")"
pdftoppm -r 70 -png -f "$first" -l "$last" "$work/book.pdf" "$prefix"
ls -1 "$prefix"*.png
