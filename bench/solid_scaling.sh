#!/usr/bin/env bash
# Scaling of the static solid solve (issue 3): cantilever lattices (bench_solid.cpp) in 2D from
# 1e3 to 1e6 particles and in 3D from 1e3 to 2e5, per solver: assembly, elimination, solver
# setup + solve, iterations, peak memory; then the table and the fitted exponent p of
# total time ~ N^p (least squares in log-log over the sizes each solver ran).
#
#   bench/solid_scaling.sh [BUILD_DIR] [quick]   (default build-bench; quick: up to 1e5 / 5e4)
# One process per case (the peak memory is the case's own). Cases listed in CASES_2D/CASES_3D
# below as "particles solver eliminate"; the 1e6 case only with the best solver.
set -euo pipefail
# OpenMP threads sleep while they wait (libgomp's default spins): on a 2-core machine shared
# with other processes (ctest -j, a compile) spinning threads cost 10x (issue 4: the dam break
# 602 s spinning vs 42.5 s passive). libgomp reads this at start-up only, hence here.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-bench}"
mode="${2:-full}"
bin="$build/bench/bench_solid"
[ -x "$bin" ] || { echo "solid_scaling: $bin not built (cmake --build $build --target bench_solid)"; exit 1; }
out="${OUT_CSV:-$build/solid_scaling.csv}"
echo "dim,particles,unknowns,nnz,solver,eliminate,bonds_s,assembly_s,elimination_s,setup_s,solve_s,iterations,residual,total_s,cpu_s,peak_mib" > "$out"

cases=()
# 2D AMG: forward GS down / backward up and strength threshold 0.4 (README, "Static solid 2D 1e6:
# solver configurations": same iterations, a V-cycle 21 % cheaper at 1e6), passed as overrides
# until the static solid's defaults take them.
amg2d="smoother=fb strong_threshold=0.4"
[ "$mode" = quick ] || cases+=("2 1000000 gmres_amg 1 $amg2d")
for n in 1000 10000 30000; do
  cases+=("2 $n umfpack 0" "2 $n umfpack 1" "2 $n bicgstab_ilut 0" "2 $n bicgstab_ilut 1")
done
for n in 1000 10000 100000; do cases+=("2 $n gmres_amg 1 $amg2d" "2 $n bicgstab_amg 1 $amg2d"); done
[ "$mode" = quick ] || cases+=("2 300000 gmres_amg 1 $amg2d")
for n in 1000 10000 30000; do cases+=("3 $n umfpack 0" "3 $n bicgstab_ilut 1"); done
# 3D AMG at re = 2.1 l0 with traction rows: BoomerAMG on K itself makes no progress (the traction
# rows make the symmetric part of K indefinite and the V-cycle divergent; bench/solid_3d_amg.md),
# so GMRES iterates on K with the hierarchy built from the springs matrix of the same lattice
# (amg_preconditioner=auto: springs in 3D with traction rows below re = 3 l0; solid_solve.hpp).
for n in 1000 10000 50000; do cases+=("3 $n gmres_amg 1"); done
# Peak memory ~64 MiB per 1e3 particles (1e5: 6.4 GiB, 2e5: 12.9 GiB): check what is free first.
[ "$mode" = quick ] || cases+=("3 100000 gmres_amg 1" "3 200000 gmres_amg 1")

for c in "${cases[@]}"; do
  # shellcheck disable=SC2086
  if line=$("$bin" $c 2>&1 | tail -1) && [[ "$line" == [23],* ]]; then echo "$line" | tee -a "$out"
  else echo "solid_scaling: case '$c' failed: $line" >&2; fi
done

/usr/bin/python3 - "$out" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(f"\n{'dim':>3} {'N':>8} {'unknowns':>9} {'solver':>13} {'elim':>4} {'assem':>7} {'elim_s':>7} "
      f"{'setup':>7} {'solve':>7} {'its':>4} {'total':>7} {'cpu':>7} {'MiB':>6}")
for r in rows:
    print(f"{r['dim']:>3} {r['particles']:>8} {r['unknowns']:>9} {r['solver']:>13} {r['eliminate']:>4} "
          f"{float(r['assembly_s']):7.2f} {float(r['elimination_s']):7.2f} {float(r['setup_s']):7.2f} "
          f"{float(r['solve_s']):7.2f} {r['iterations']:>4} {float(r['total_s']):7.2f} {float(r['cpu_s']):7.2f} "
          f"{float(r['peak_mib']):6.0f}")
def fit(pts):
    xs = [math.log(n) for n, _ in pts]; ys = [math.log(t) for _, t in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
print("\nfitted exponent p of time ~ N^p (sizes >= 1e4; total = assembly + elimination + setup + solve)")
groups = {}
for r in rows:
    groups.setdefault((r['dim'], r['solver'], r['eliminate']), []).append(r)
for (dim, solver, elim), rs in sorted(groups.items()):
    rs = [r for r in rs if int(r['particles']) >= 10000]
    if len(rs) < 2: continue
    n = [int(r['particles']) for r in rs]
    tot = fit([(a, float(r['total_s'])) for a, r in zip(n, rs)])
    cpu = fit([(a, float(r['cpu_s'])) for a, r in zip(n, rs)])
    sol = fit([(a, float(r['setup_s']) + float(r['solve_s'])) for a, r in zip(n, rs)])
    print(f"  {dim}D {solver:>13} elim={elim}: total {tot:.2f}, cpu {cpu:.2f}, setup+solve {sol:.2f} "
          f"({min(n)}..{max(n)})")
PY
