# The start every table wrapper shares (sourced, not run): strict mode, the repository root as
# the working folder, the binary ($DUET, else the build's) and a scratch folder ($work) removed
# on exit.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[1]}")/../.."
duet=${DUET:-./build/app/duet}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
