#!/usr/bin/env bash
# Regenerate both API clients from the committed spec openapi/openapi.json (export it first with
# `python3 -m uv run --frozen gear-rattle export-openapi`). Nothing generated is edited by hand.
#   python:     openapi-python-client, in its own uv tool environment (it pins its own httpx),
#               settings in python-config.yaml -> clients/python/
#   typescript: openapi-typescript types for openapi-fetch (Node 20, versions pinned in
#               package-lock.json) -> clients/typescript/src/schema.d.ts
set -euo pipefail
cd "$(dirname "$0")"
SPEC=../openapi/openapi.json
OPENAPI_PYTHON_CLIENT=openapi-python-client==0.26.1
# the generator orders some imports by set iteration: a fixed hash seed makes its output stable
export PYTHONHASHSEED=0

python3 -m uv tool run --from "$OPENAPI_PYTHON_CLIENT" openapi-python-client generate \
  --path "$SPEC" --output-path python --overwrite --config python-config.yaml

cd typescript
[ -x node_modules/.bin/openapi-typescript ] || npm ci --no-audit --no-fund --loglevel=error
npm run -s generate
echo "clients regenerated from $SPEC" >&2
