#!/usr/bin/env bash
# Runs the demo benchmark (benchmark_configs/demo.yaml) with the programs of BUILD_DIR, then the report:
#   scripts/run_demo.sh BUILD_DIR
# Results go to BUILD_DIR/demo_results (made anew on every run); prints where the table and plots are.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:?usage: run_demo.sh BUILD_DIR}" && pwd)"
out="$build/demo_results"
rm -rf "$out"
"$build/bin/mgs_benchmark" "$root/benchmark_configs/demo.yaml" --out "$out" --problems 5
/usr/bin/python3 "$root/scripts/benchmark_report.py" "$out/results.db" --out "$out" >/dev/null
echo
echo "Table (Markdown):       $out/report.md"
echo "Plots (PNG):            $out/success_rate.png planning_time.png cost.png relative_cost.png consistency.png"
echo "OMPL's plots (PDF):     $out/results.pdf"
echo "Database (SQLite):      $out/results.db   (OMPL logs in $out/logs)"
echo
sed -n '/^## Table I/,/^## Consistency/p' "$out/report.md" | sed '$d'
