#!/usr/bin/env bash
# Cost of an elastic-plastic load increment against an elastic solve of the same body (issue 20,
# item 7): the thick cylinder of validation/thick_cylinder (plane strain, a quarter on mirror
# planes, sparse LU) at spacings (b - a)/10 .. /80. Per spacing: the elastic solve (the material
# made elastic, one step), then the pressure ramped to 180 MPa (yield starts at 104 MPa, the limit
# is 192 MPa) in 5 increments by the return mapping (Newton, fixed point) and by the seed's
# springs. Prints wall times, iterations per increment and (wall / 5) / elastic wall.
#
#   bench/plastic_increment.sh [BUILD_DIR] [quick]   (default build; quick: /10 .. /40)
set -euo pipefail
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
mode="${2:-full}"
bin="$build/ryushi"
[ -x "$bin" ] || { echo "plastic_increment: $bin not built"; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
case_file="$root/validation/thick_cylinder/cylinder.toml"
sed -e 's/^model = "elastic_plastic"/model = "elastic"/' -e '/^yield_stress/d' "$case_file" | sed '/^\[probes.yielded\]/,$d' > "$work/elastic.toml"
divisions=(10 20 40)
[ "$mode" = quick ] || divisions+=(80)
common=(--quiet --set output.picture=false --set output.interval=10)
stat() { /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['wall_time_s'] if sys.argv[2]=='wall' else s['statistics'].get(sys.argv[2], 0))" "$1" "$2"; }
printf "%-6s %9s %9s | %-26s %9s %7s %8s %7s\n" spacing particles elastic_s method wall_s its/inc gmres/inc ratio
for d in "${divisions[@]}"; do
  l0=$(/usr/bin/python3 -c "print(0.1/$d)")
  "$bin" run "$work/elastic.toml" -o "$work/e" "${common[@]}" --set simulation.particle_spacing="$l0" \
    --set boundary.pressure.pressure="100 MPa"
  we=$(stat "$work/e/summary.json" wall)
  n=$(/usr/bin/python3 -c "import json; print(json.load(open('$work/e/summary.json'))['particles'])")
  for m in "return_mapping newton" "return_mapping fixed_point" "springs newton"; do
    set -- $m
    "$bin" run "$case_file" -o "$work/p" "${common[@]}" --set simulation.particle_spacing="$l0" \
      --set boundary.pressure.pressure="180 MPa" --set static_solid.increments=5 \
      --set static_solid.plasticity="$1" --set static_solid.plastic_solver="$2" || true
    wp=$(stat "$work/p/summary.json" wall)
    its=$(stat "$work/p/summary.json" plastic_iterations)
    kry=$(stat "$work/p/summary.json" krylov_iterations)
    printf "%-6s %9s %9.3f | %-26s %9.3f %7.1f %8.1f %7.2f\n" "/$d" "$n" "$we" "$1 $([ "$1" = springs ] || echo "$2")" "$wp" \
      "$(/usr/bin/python3 -c "print($its/5)")" "$(/usr/bin/python3 -c "print($kry/5)")" "$(/usr/bin/python3 -c "print($wp/5/$we)")"
  done
done
