#!/usr/bin/python3
"""Unit test of the sloshing fits (CTest `validation.fits`, label unit): the forced amplitude of
validation/sloshing_2d/run with its first free mode fitted (free_mode) against signals whose
answer is known. Exit status 0 when every check holds."""
import importlib.machinery
import importlib.util
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
loader = importlib.machinery.SourceFileLoader("sloshing_2d_run", str(ROOT / "sloshing_2d" / "run"))
spec = importlib.util.spec_from_loader(loader.name, loader)
run = importlib.util.module_from_spec(spec)
loader.exec_module(run)

L, H, A = 0.4, 0.2382, 0.002
W0 = run.omega_n(0, L, H)[1]
failures = []


def check(name, value, limit):
    ok = abs(value) <= limit
    print(f"{'ok  ' if ok else 'FAIL'} {name}: {value:+.4g} (limit {limit:g})")
    if not ok:
        failures.append(name)


def samples(omega):
    return np.arange(0.0, run.PERIODS * 2 * math.pi / omega, 0.005)


# 1. The linear solution itself (transient at theory's frequencies, undamped): the free mode is
# found at theory's frequency, undamped, and the forced amplitude is the steady one.
omega = 0.6 * W0
t = samples(omega)
eta = run.linear_wall_elevation(t, omega, L, H, amplitude=A)
mode = run.free_mode(t, eta, omega, L, H)
steady = run.steady_wall_amplitude(omega, L, H, amplitude=A)
check("linear solution: fitted free frequency / omega_1 - 1", mode[0] / W0 - 1, 1e-3)
check("linear solution: fitted damping ratio", mode[1], 1e-3)
check("linear solution: forced amplitude error", run.forced_amplitude(t, eta, omega, L, H, mode) / steady - 1, 2e-3)

# 2. A run whose first mode rings 1.9 % below theory and decays (zeta ~0.02, as the scheme's
# damping measured in free_decay), its amplitude equal to the forced one's: holding the mode at
# theory's frequency leaks it into the forcing harmonic; fitting it recovers the forcing.
w_run, zeta_run, forced = 0.9813 * W0, 0.0187, 1.6e-3
y = (forced * np.sin(omega * t + 0.3) + forced * np.exp(-zeta_run * w_run * t) * np.sin(w_run * t + 1.1)
     + 2e-5 + 1e-5 * t)
mode = run.free_mode(t, y, omega, L, H)
check("detuned mode: fitted free frequency error", mode[0] / w_run - 1, 1e-3)
check("detuned mode: fitted damping ratio error", mode[1] - zeta_run, 2e-3)
check("detuned mode: forced amplitude error, fitted mode", run.forced_amplitude(t, y, omega, L, H, mode) / forced - 1, 2e-3)
leak = run.forced_amplitude(t, y, omega, L, H, (W0, 0.0, False)) / forced - 1
print(f"     detuned mode: forced amplitude error with the mode held at theory's: {leak:+.4g}")
if abs(leak) < 0.01:
    failures.append("the held mode should leak by over 1 % here (the check above would not tell the fits apart)")

# 3. Near resonance the forcing cannot be told from the free mode in 5 periods, and above it the
# higher modes are near: theory's frequency stands in; at 0.7 omega_1 the mode is still fitted.
for ratio, fitted in ((0.7, True), (0.8, False), (0.9, False), (1.4, False)):
    ts = samples(ratio * W0)
    mode = run.free_mode(ts, run.linear_wall_elevation(ts, ratio * W0, L, H, amplitude=A), ratio * W0, L, H)
    if mode[2] != fitted or (not fitted and mode[:2] != (W0, 0.0)):
        failures.append(f"{ratio} omega_1: free_mode should {'fit the mode' if fitted else 'fall back to theory'}, got {mode}")

if failures:
    print("FAILED: " + "; ".join(failures))
    sys.exit(1)
print("all checks hold")
