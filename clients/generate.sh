#!/usr/bin/env bash
# Regenerate both API clients from the committed spec openapi/openapi.json (export it first with
# `python3 -m uv run --frozen gear-rattle export-openapi`), each generator with its DEFAULT
# options, exactly as a user would run it. Nothing generated is edited by hand.
#   python:     openapi-python-client 0.29.0, in its own uv tool environment -> clients/python/
#   typescript: openapi-typescript 7.13.0 (typescript 5.9, pinned in package-lock.json)
#               -> clients/typescript/src/schema.d.ts, for openapi-fetch
set -euo pipefail
cd "$(dirname "$0")"
SPEC=../openapi/openapi.json
OPENAPI_PYTHON_CLIENT=openapi-python-client==0.29.0
# the generator orders some imports by set iteration: a fixed hash seed makes its output stable
export PYTHONHASHSEED=0

python3 -m uv tool run --from "$OPENAPI_PYTHON_CLIENT" openapi-python-client generate \
  --path "$SPEC" --output-path python --overwrite
rm -rf python/.ruff_cache  # left by the generator's own ruff post-hooks

cd typescript
[ -x node_modules/.bin/openapi-typescript ] || npm ci --no-audit --no-fund --loglevel=error
npx openapi-typescript ../../openapi/openapi.json -o src/schema.d.ts
echo "clients regenerated from $SPEC" >&2
