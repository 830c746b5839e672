#!/usr/bin/env bash
# Fails if any C++ file of the project differs from what clang-format makes of it.
# Each folder's .clang-format applies (lammps-plugin/ follows LAMMPS's own style).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.h' '*.hpp')
[[ ${#files[@]} -gt 0 ]] || { echo "no C++ files found" >&2; exit 1; }
clang-format --dry-run --Werror "${files[@]}"
echo "clang-format: ${#files[@]} files clean"
