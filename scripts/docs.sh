#!/usr/bin/env bash
# Builds the manual (docs/, MkDocs) into build/site/, or into SITE_DIR.
# Usage: scripts/docs.sh [SITE_DIR]
#
# The figures a page shows are the committed results' (results/**/*.png), not copies in
# docs/: the pages and those figures are staged together under SITE_DIR's sibling
# directory <SITE_DIR>-stage/ and the site is built from there, strictly (a warning,
# such as a link to a missing page, fails the build), then every internal link and
# anchor of the built site is checked (scripts/check_site_links.py).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
scripts/setup.sh
site="$(realpath -m "${1:-build/site}")"
stage="$site-stage"
rm -rf "$stage"
mkdir -p "$stage"
cp -r docs "$stage/docs"

# Every results/ figure a page names, copied beside the pages under the same path.
missing=0
while IFS= read -r figure; do
  if [ ! -f "$figure" ]; then
    echo "docs: a page shows $figure, which does not exist" >&2
    missing=1
    continue
  fi
  mkdir -p "$stage/docs/$(dirname "$figure")"
  cp "$figure" "$stage/docs/$figure"
done < <(grep -ohE 'results/[A-Za-z0-9_./-]+\.(png|svg)' docs/*.md | sort -u)
[ "$missing" -eq 0 ] || exit 1

# The project's mkdocs.yml, reading the staged pages and writing to the site directory.
sed -e "s|^docs_dir:.*|docs_dir: $stage/docs|" -e "s|^site_dir:.*|site_dir: $site|" mkdocs.yml >"$stage/mkdocs.yml"
mkdocs build --strict --quiet --clean --config-file "$stage/mkdocs.yml"
/usr/bin/python3 scripts/check_site_links.py "$site"
echo "docs: wrote $site/index.html"
