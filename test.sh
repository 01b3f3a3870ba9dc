#!/usr/bin/env bash
# The whole test suite: unit, integration, property, CLI and doc tests.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
. "$here/scripts/ensure-m4.sh"
cd "$here"
exec cargo test --release "$@"
