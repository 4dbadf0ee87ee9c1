#!/usr/bin/env bash
# Cost of an elastic-plastic load increment against an elastic solve of the same body (issue 20,
# item 7), one process per run (wall times and statistics from its summary.json):
#   2D: the thick cylinder of validation/thick_cylinder (plane strain, a quarter on mirror planes)
#       at spacings (b - a)/10 .. /160. Per spacing: the elastic solve (the material made elastic,
#       one step), then the pressure ramped to 180 MPa (yield starts at 104 MPa, the limit is
#       192 MPa) in 5 increments by the return mapping (Newton; up to /40 also the fixed point
#       and the seed's springs).
#   3D: the cantilever of bench/cases/plastic_cantilever_3d.toml (first yield at 2/3 of the
#       load: the last two of 5 increments are plastic) at depths d = 4 .. 16 (l0 = 1/d).
# Prints wall times, iterations per increment and ratio = (wall / 5) / elastic wall; both runs
# include one factorisation (the return mapping reuses it; the springs refactorise every
# iteration) or one AMG set-up.
#
#   bench/plastic_increment.sh [BUILD_DIR] [quick|full] [SOLVER]
#     quick: 2D /10 .. /40, 3D d = 4, 6, 10; full: 2D to /160, 3D to d = 16
#     SOLVER: static_solid.linear_solver (default: the build's default in 2D, umfpack where built;
#             in 3D umfpack to d = 10 and gmres_amg)
set -euo pipefail
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
mode="${2:-full}"
solver="${3:-}"
bin="$build/ryushi"
[ -x "$bin" ] || { echo "plastic_increment: $bin not built"; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
common=(--quiet --set output.picture=false --set output.interval=10 --set static_solid.eliminate=true)
[ -n "$solver" ] && common+=(--set static_solid.linear_solver="$solver")
py() { /usr/bin/python3 -c "$@"; }
stat() { py "import json,sys; s=json.load(open(sys.argv[1])); print(s['wall_time_s'] if sys.argv[2]=='wall' else s['particles'] if sys.argv[2]=='particles' else s['statistics'].get(sys.argv[2], 0))" "$1" "$2"; }
elastic_of() { sed -e 's/^model = "elastic_plastic"/model = "elastic"/' -e '/^yield_stress/d' -e '/^hardening/d' "$1" | sed '/^\[probes.yielded\]/,$d'; }
header() { printf "%-6s %9s %9s | %-26s %9s %7s %8s %7s %s\n" "$1" particles elastic_s method wall_s its/inc gmres/inc ratio status; }
# row LABEL ELASTIC_WALL METHOD SUMMARY
row() {
  local wp its kry n st
  wp=$(stat "$4" wall); its=$(stat "$4" plastic_iterations); kry=$(stat "$4" krylov_iterations); n=$(stat "$4" particles)
  st=$(py "import json; print(json.load(open('$4'))['status'])")
  printf "%-6s %9s %9.3f | %-26s %9.3f %7.1f %8.1f %7.2f %s\n" "$1" "$n" "$2" "$3" "$wp" \
    "$(py "print($its/5)")" "$(py "print($kry/5)")" "$(py "print($wp/5/$2)")" "$st"
}

cylinder="$root/validation/thick_cylinder/cylinder.toml"
elastic_of "$cylinder" > "$work/elastic.toml"
divisions=(10 20 40)
[ "$mode" = quick ] || divisions+=(80 160)
header spacing
for d in "${divisions[@]}"; do
  l0=$(py "print(0.1/$d)")
  "$bin" run "$work/elastic.toml" -o "$work/e" "${common[@]}" --set simulation.particle_spacing="$l0" \
    --set boundary.pressure.pressure="100 MPa" --set static_solid.increments=1
  we=$(stat "$work/e/summary.json" wall)
  methods=("return_mapping newton")
  [ "$d" -gt 40 ] || methods+=("return_mapping fixed_point" "springs newton")
  for m in "${methods[@]}"; do
    set -- $m
    "$bin" run "$cylinder" -o "$work/p" "${common[@]}" --set simulation.particle_spacing="$l0" \
      --set boundary.pressure.pressure="180 MPa" --set static_solid.increments=5 \
      --set static_solid.plasticity="$1" --set static_solid.plastic_solver="$2" || true
    row "/$d" "$we" "$1 $([ "$1" = springs ] || echo "$2")" "$work/p/summary.json"
  done
done

beam="$root/bench/cases/plastic_cantilever_3d.toml"
elastic_of "$beam" > "$work/beam_elastic.toml"
depths=(4 6 10)
[ "$mode" = quick ] || depths+=(16)
header depth
for d in "${depths[@]}"; do
  l0=$(py "print(1/$d)")
  # Both a direct and an AMG solver unless one is named; the direct one to d = 10 (its factors
  # grow as N^2 in 3D).
  solvers=("$solver")
  [ -n "$solver" ] || { solvers=(gmres_amg); [ "$d" -gt 10 ] || solvers=(umfpack gmres_amg); }
  for s in "${solvers[@]}"; do
    "$bin" run "$work/beam_elastic.toml" -o "$work/e" "${common[@]}" --set simulation.particle_spacing="$l0" \
      --set static_solid.increments=1 --set static_solid.linear_solver="$s"
    we=$(stat "$work/e/summary.json" wall)
    "$bin" run "$beam" -o "$work/p" "${common[@]}" --set simulation.particle_spacing="$l0" \
      --set static_solid.linear_solver="$s" || true
    row "d=$d" "$we" "newton, $s" "$work/p/summary.json"
  done
done
