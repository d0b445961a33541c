#!/usr/bin/env bash
# The repository cites no file outside itself: no tracked file names the developers'
# private folder (the parent directory's `shared`), and no file outside docs/ names the
# private physics specification (the manual's own page is docs/model.md). Names every
# offending file.
# Usage: no_outside_citations.sh SOURCE_DIR
set -uo pipefail
cd "$1" || exit 2
# The patterns are assembled so that this file does not match itself.
shared="\.\./"'shared'
spec='MODEL'"\.md"
offenders=$(git ls-files -z | xargs -0 grep -lE "$shared" -- 2>/dev/null)
outside_docs=$(git ls-files -z | xargs -0 grep -lE "$spec" -- 2>/dev/null | grep -v '^docs/')
status=0
for file in $offenders; do
  echo "no_outside_citations: $file cites $(echo "$shared" | tr -d '\\') (the developers' private folder)" >&2
  status=1
done
for file in $outside_docs; do
  echo "no_outside_citations: $file cites $(echo "$spec" | tr -d '\\') outside docs/ (cite docs/model.md)" >&2
  status=1
done
count=$(printf '%s\n' $offenders $outside_docs | grep . | sort -u | wc -l)
echo "no_outside_citations: $count files cite outside the repository"
exit "$status"
