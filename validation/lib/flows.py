"""Shared physics and reference data of the fluid validations (validation/defaults/run,
sloshing_2d/free_decay, sloshing_cube/run, dam_break/run):
  - the linear first sloshing mode of a rectangular tank, 2D or 3D:   omega_1, first_mode_speed,
                                                                       period_tolerance_percent
  - its viscous (Stokes-layer + interior) damping, 2D and 3D:         physical_damping_ratio,
                                                                       physical_damping_ratio_3d
  - the first-mode initial surface cut from a lattice of points and
    the mode's amplitude read from the centre of mass:                below_first_mode, modal_amplitude
  - Martin & Moyce's (1952) dam-break tables and their reproducibility: T_MM, Z_MM, TAU_MM, H_MM,
                                                                       reproducibility_percent
"""
import math

import numpy as np

G = 9.81
NU = 1.0e-6                      # water, m^2/s


def omega_1(l, h, g=G):
    """First antisymmetric mode of a rectangular tank of length l (the wave along it) and depth h,
    2D or 3D (the (1, 0) mode): k = pi / l, omega^2 = g k tanh(k h) (references.md 7.1)."""
    k = math.pi / l
    return math.sqrt(g * k * math.tanh(k * h))


def first_mode_speed(a, l, h):
    """Largest fluid speed of the linear first mode eta = a cos(kx) cos(wt): at the surface,
    u = a w coth(kh) sin(kx), w_z = a w cos(kx) (in phase), so a w max(coth kh, 1) = a w coth kh."""
    k = math.pi / l
    return a * omega_1(l, h) / math.tanh(k * h)


def period_tolerance_percent(l, h, l0):
    """Where the discrete walls and free surface sit is known to l0/2: the largest change of the
    linear T1 over l +- l0/2, h +- l0/2."""
    return 100 * max(abs(omega_1(l, h) / omega_1(l + dl, h + dh) - 1)
                     for dl in (-l0 / 2, l0 / 2) for dh in (-l0 / 2, l0 / 2))


def physical_damping_ratio(l, h, nu=NU):
    """Viscous damping ratio of the first mode of a 2D tank (clean surface, no contact-line loss).

    Linear mode eta = a cos(kx) cos(wt), k = pi/l; energy per unit width E = rho g a^2 l / 4.
    Laminar Stokes layers on the floor and both walls, the boundary-layer estimate that Keulegan
    (J. Fluid Mech. 6, 1959, 33-50) made for 3D basins (his formula itself not checked here): mean
    dissipation per unit wall area (rho/2) sqrt(nu w / 2) U^2 for a tangential slip velocity
    amplitude U (Landau & Lifshitz, Fluid Mechanics, sect. 24); here
    U_bottom = a w |sin kx| / sinh(kh), U_wall = a w sinh(k(z+h)) / sinh(kh) (g k / w = w / tanh kh).
    Interior (irrotational) dissipation: amplitude decay rate 2 nu k^2 (Lamb sect. 348).
    zeta = decay rate / w; returns (zeta_boundary_layer, zeta_interior)."""
    k = math.pi / l
    w = omega_1(l, h)
    amp = w / math.sinh(k * h)                                     # velocity scale per unit a
    bottom = amp ** 2 * l / 2                                      # int U^2 dx over the floor
    walls = 2 * amp ** 2 * (math.sinh(2 * k * h) / (4 * k) - h / 2)   # int U^2 dz, both walls
    dissipation = 0.5 * math.sqrt(nu * w / 2) * (bottom + walls)   # / rho, per unit a^2
    energy = G * l / 4                                             # / rho, per unit a^2
    return dissipation / (2 * energy) / w, 2 * nu * k ** 2 / w


def physical_damping_ratio_3d(l, width, h, nu=NU):
    """Viscous damping ratio of the first (1, 0) mode of a rectangular basin l x width x h, the
    wave along x (clean surface, no contact-line loss): physical_damping_ratio's estimate with
    the side walls y = 0, width added.

    Linear mode eta = a cos(kx) cos(wt), k = pi/l, uniform in y; energy E = rho g a^2 l width / 4.
    Laminar Stokes layers, mean dissipation (rho/2) sqrt(nu w / 2) U^2 per unit wall area for a
    tangential slip velocity amplitude U (its components in phase), on
      the floor:            U = a w |sin kx| / sinh(kh)                     (u),
      the end walls x = 0, l: U = a w sinh(k(z+h)) / sinh(kh)                 (w_z),
      the side walls:       U^2 = (a w / sinh kh)^2 (cosh^2(k(z+h)) sin^2 kx + sinh^2(k(z+h)) cos^2 kx)
                            (u and w_z both tangential), whose integral over x is l/2 cosh(2k(z+h)).
    Interior (irrotational) dissipation: amplitude decay rate 2 nu k^2 (Lamb sect. 348).
    zeta = decay rate / w; returns (zeta_boundary_layer, zeta_interior). As width grows the side
    walls' share vanishes and the 2D estimate is left."""
    k = math.pi / l
    w = omega_1(l, h)
    amp = w / math.sinh(k * h)                                            # velocity scale per unit a
    floor = amp ** 2 * l / 2 * width                                      # int U^2 dA, floor
    ends = 2 * amp ** 2 * (math.sinh(2 * k * h) / (4 * k) - h / 2) * width  # both end walls
    sides = 2 * amp ** 2 * l / 2 * math.sinh(2 * k * h) / (2 * k)         # both side walls
    dissipation = 0.5 * math.sqrt(nu * w / 2) * (floor + ends + sides)    # / rho, per unit a^2
    energy = G * l * width / 4                                            # / rho, per unit a^2
    return dissipation / (2 * energy) / w, 2 * nu * k ** 2 / w


def below_first_mode(points, l, h, a):
    """The points (N x dim, the vertical last) below eta = h + a cos(pi x / l), as rows of a
    csv_file body (x, y[, z], kind)."""
    keep = points[:, -1] < h + a * np.cos(math.pi * points[:, 0] / l)
    return [",".join(repr(float(c)) for c in p) + ",fluid" for p in points[keep]]


def modal_amplitude(x_centroid, l, h):
    """Amplitude of the first mode from the fluid's horizontal centre of mass (2D and 3D): for
    eta = a cos(pi x / l), X_c - l/2 = int (x - l/2) eta dx / (l h) = -2 l a / (pi^2 h)."""
    return -(np.asarray(x_centroid) - l / 2) * math.pi ** 2 * h / (2 * l)


# Martin & Moyce (1952), n^2 = 2, a = 2 1/4 in: Tables 2 and 6 (references.md 9.1 (a)): the surge
# front Z = x / a at T = t sqrt(2 g / a), the residual height H = h / 2a at tau = t sqrt(g / a).
T_MM = np.array([0.41, 0.84, 1.19, 1.43, 1.63, 1.83, 1.98, 2.20, 2.32, 2.51, 2.65, 2.83, 2.98, 3.11, 3.33])
Z_MM = np.array([1.11, 1.22, 1.44, 1.67, 1.89, 2.11, 2.33, 2.56, 2.78, 3.00, 3.22, 3.44, 3.67, 3.89, 4.11])
TAU_MM = np.array([0.56, 0.77, 0.93, 1.08, 1.28, 1.46, 1.66, 1.84, 2.00, 2.21, 2.45, 2.70, 3.06, 3.44, 4.20,
                   5.25, 7.40])
H_MM = np.array([0.94, 0.89, 0.83, 0.78, 0.72, 0.67, 0.61, 0.56, 0.50, 0.44, 0.39, 0.33, 0.28, 0.22, 0.17,
                 0.11, 0.06])
# The same experiment digitised from M&M Fig. 3 for two column sizes (references.md 9.1 (b)), (T, Z).
FIG3_A225 = np.array([(0.832, 1.217), (1.219, 1.474), (1.997, 2.292), (2.547, 2.995), (3.345, 4.134),
                      (4.034, 4.944), (4.418, 5.881)])
FIG3_A1125 = np.array([(0.849, 1.245), (1.212, 1.443), (1.602, 1.884), (2.283, 2.689), (2.950, 3.728),
                       (3.598, 4.528), (3.905, 4.999)])


def reproducibility_percent():
    """The experiment's own reproducibility, the dam-break tolerance (validation/dam_break/README.md):
    largest |Z(a = 1.125 in) - Z(a = 2.25 in)| / Z(2.25 in) over T <= 4 (Fig. 3 data), percent."""
    z_large = np.interp(FIG3_A1125[:, 0], FIG3_A225[:, 0], FIG3_A225[:, 1])
    return float(100 * np.max(np.abs(FIG3_A1125[:, 1] - z_large) / z_large))
