#!/usr/bin/env bash
# The generated references of the manual equal what the binary prints now:
# docs/reference/params.md (`hydroride params --format markdown`) and
# docs/reference/metrics.md (`hydroride metrics --format markdown`).
# Usage: docs_reference.sh HYDRORIDE SOURCE_DIR
set -uo pipefail
binary="$1"
source_dir="$2"
status=0
generated="$(mktemp)"
trap 'rm -f "$generated"' EXIT
for command in params metrics; do
  committed="$source_dir/docs/reference/$command.md"
  if ! "$binary" "$command" --format markdown >"$generated"; then
    echo "docs_reference: hydroride $command --format markdown failed" >&2
    status=1
    continue
  fi
  if ! diff -u "$committed" "$generated" >&2; then
    echo "docs_reference: $committed differs from \`hydroride $command --format markdown\`;" \
         "regenerate it: build/app/hydroride $command --format markdown > docs/reference/$command.md" >&2
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "docs_reference: params.md and metrics.md match the binary"
exit "$status"
