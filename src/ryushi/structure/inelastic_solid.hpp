#pragma once
// The equilibrium of elastic-plastic solids under one load step (method.md section 4; the static
// solid's time steps, static_solid_scheme.hpp). Two methods ([static_solid] plasticity):
//
// "return_mapping" (the default): incremental J2 plasticity (j2_plasticity.hpp) with the radial
//   return at each particle from its committed state (plastic strain, alpha; viscoplastic and
//   creep flows too). The load step solves v = G(v), G below, by Newton-Krylov ([static_solid]
//   plastic_solver = "newton", the default): GMRES on (I - G'(v)) dv = G(v) - v with G' by a
//   difference of G (the return's consistent tangent, plane stress and the rate forms
//   included, without assembling it; at most 50 evaluations of G per direction), then a
//   backtracking line search on |v - G(v)| (where it finds no lower residual, or, where every
//   inelastic material is rate-independent, the correction has not halved in 5 iterations,
//   the fixed point below goes on from there). G itself
//   is one step of the fixed-point iteration of plastic_solver = "fixed_point": u_k -> strain
//   (the quadratic-fit gradient) -> return -> the stress the rows carry in excess of the
//   returned one is taken off as a load (its
//   particle divergence on momentum rows, s n on traction rows) -> one solve. The rows are the
//   elastic ones, factorised once for the run (a modified Newton method with the elastic
//   tangent), with Aitken's relaxation; where the corrections grow three times in a row (a
//   fully plastic region: there the compact rows and the two-step divergence differ, and a
//   bar stretched past yield grew a mode by 1.14 per iteration) the step goes on with secant
//   rows (each particle's shear modulus scaled by q / q_trial of its return, at least
//   yielded_stiffness, the bulk modulus kept; also where the iteration stalls), assembled and
//   factorised again every 10 iterations or after a growing correction; three growing
//   corrections in a row of the secant rows end the step where the flow is rate-independent.
//   Any rows give the same equilibrium at convergence up to the O(l0^2) difference of the two
//   discretisations. Converged when the correction of u is below `tolerance` of max |u|.
// "springs" (the seed's, (13)-(14)): a yielded particle's springs get a small Young's modulus
//   (`yielded_stiffness` E) and nu = `yielded_poisson` (near 0.5); the load step's increment of u
//   is solved with those moduli and the stress increment added to the particle's stress. A
//   particle is yielded in a step when its von Mises stress at the step's start is within
//   `yield_overshoot` of sigma_Y + H alpha. The step is repeated without the yielded particles
//   whose stress it lowers (unloading, elastic again) until none does; a step that takes an
//   elastic particle further past the yield stress than `yield_overshoot` is halved (so the
//   yield front is followed to that tolerance, the seed's first-order tangent method). Moduli
//   that change at a step's start move the stresses by a finite amount however small the step,
//   so on a coarse arrangement the halvings can run out (the event below) well before the limit.
//
// A step that does not converge within `max_iterations` (or stalls: its correction does not
// fall by a tenth in 10 iterations) is cut in two, up to `step_halvings` times; then the run
// ends with the event "no_equilibrium" (a collapse under load control, or a yield set that
// keeps switching), naming the load step and, for the springs, the particles that keep
// switching.
#include <optional>
#include <string>
#include <vector>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/io/case_spec.hpp"
#include "ryushi/io/enum_names.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/j2_plasticity.hpp"
#include "ryushi/structure/particle_gradient.hpp"
#include "ryushi/structure/solid_solve.hpp"

namespace ryushi::structure {

enum class PlasticityMethod { return_mapping, springs };
const io::EnumNames<PlasticityMethod>& plasticity_method_names();
/// How return_mapping solves a load step: Newton-Krylov, or the fixed point of the elastic rows.
enum class PlasticSolver { newton, fixed_point };
const io::EnumNames<PlasticSolver>& plastic_solver_names();

struct PlasticitySettings {
  PlasticityMethod method = PlasticityMethod::return_mapping;
  PlasticSolver solver = PlasticSolver::newton;  ///< return_mapping
  int max_iterations = 200;     ///< per load step
  Real tolerance = 1e-7;        ///< return_mapping: correction of u over max |u|
  int step_halvings = 8;        ///< a step that does not converge is halved at most this often
  Real yielded_stiffness = 1e-3;  ///< springs: E of a yielded particle over E
  Real yielded_poisson = 0.49;    ///< springs: nu of a yielded particle
  Real yield_overshoot = 0.01;    ///< springs: how far past the yield stress an elastic particle may get in a step
};

/// The J2 material of each body (empty for elastic bodies and those that are not solid).
std::vector<std::optional<J2Material>> plastic_materials(const io::CaseSpec& spec);

/// The committed state of the particles (fields PlasticStrain*, EquivalentPlasticStrain; zero
/// where absent) and its writing (with Yielded).
template <int dim>
std::vector<J2State> read_plastic_state(const ParticleStore<dim>& store);
template <int dim>
void write_plastic_state(ParticleStore<dim>& store, const std::vector<J2State>& state,
                         const std::vector<std::uint8_t>& yielded);
template <int dim>
void add_plastic_fields(ParticleStore<dim>& store);

/// The stress of every particle of the system (3 x 3; zero for the others).
template <int dim>
using StressField = std::vector<Tensor3>;

/// The return at every particle of a system for one displacement field.
template <int dim>
struct ParticleReturn {
  std::vector<J2State> state;        ///< after the return (the committed one where elastic)
  StressField<dim> stress;           ///< 3 x 3
  std::vector<std::uint8_t> yielded; ///< the trial stress lay outside the yield surface
  std::vector<Real> ratio;           ///< q / q_trial: how far the return scaled the deviator (1: elastic)
};

/// The return of each inelastic particle of `sys` from `committed` for the displacement u (per
/// particle) at the end of a step of `time_step`; elastic particles get Hooke's stress of their
/// strain. The strain is that of u plus `strain_offset[i]` where given (large deformation: u is
/// the step's increment on the moved particles, the offset the strain the committed stress and
/// plastic strain stand for, strain_offset()).
template <int dim>
ParticleReturn<dim> return_at_particles(const SolidSystem& sys, std::span<const Vec<dim>> u,
                                        const ParticleGradient<dim>& gradient,
                                        const std::vector<const ElasticConstants*>& elastic,
                                        const std::vector<const J2Material*>& plastic,
                                        const std::vector<J2State>& committed, Real time_step,
                                        std::span<const Tensor3> strain_offset = {});

/// The total strain a particle's committed stress and plastic strain stand for: eps_p +
/// s / (2 mu) + tr(sigma) / (9 K) I (3 x 3). With it the return of a step's strain increment
/// starts from the committed stress (the trial sigma + C : d eps).
Tensor3 strain_offset(const ElasticConstants& c, const Tensor3& stress, const J2State& state);

/// The Hughes-Winget rotation of a step whose displacement gradient is g: (I - W/2)^-1 (I + W/2)
/// with W = (g - g^T)/2 (3 x 3; 2D: about z); it turns a stress with the material, Q s Q^T.
template <int dim>
Tensor3 hughes_winget_rotation(const Tensor<dim>& g);

/// The stress each inelastic particle's rows carry in excess of its returned stress: Hooke's
/// stress of its strain with the rows' moduli `rows[i]`, less `returned[i]` (dim x dim; zero for
/// the particles not in `plastic`). What stress_correction_rhs takes off.
template <int dim>
std::vector<Tensor<dim>> excess_stress(const ParticleGradient<dim>& gradient, std::span<const Vec<dim>> u,
                                       const std::vector<const ElasticConstants*>& rows,
                                       const std::vector<const J2Material*>& plastic, const StressField<dim>& returned);

/// The constants of the secant stiffness of a returned particle: the shear modulus scaled by
/// `ratio`, the bulk modulus kept (2D plane stress: the in-plane lambda of those).
template <int dim>
ElasticConstants secant_constants(const ElasticConstants& c, Real ratio);

/// The seed's viscoplastic spring ((15)-(20)) of a particle over one step dt: an elastic spring in
/// series with one of compliance c = dt / (eta + dt H / 2) (E_vp = 1/(dt gamma), (20), with the
/// trapezoid hardening of (17)) that takes only the deviator: the shear modulus 1/mu' = 1/mu +
/// 3c, the bulk modulus kept. With the flow direction n = s/q held over the step,
/// d eps_vp = 3/2 c (s1 - sigma_off n), sigma_off = sigma_Y + H alpha, so the step's stress
/// increment is C' : (d eps - eps*) with the eigenstrain eps* = 3/2 c (s0 - sigma_off n).
struct ViscoplasticSpring {
  ElasticConstants moduli;   ///< C' of the series springs
  Tensor3 eigenstrain = Tensor3::Zero();
  Tensor3 eigenstress = Tensor3::Zero();  ///< C' : eps* (plane stress: of its in-plane part)
  Real compliance = 0;       ///< c, 1/Pa
  Real offset = 0;           ///< sigma_off, Pa
};
template <int dim>
ViscoplasticSpring viscoplastic_spring(const ElasticConstants& c, const J2Material& m, const J2State& state,
                                       const Tensor3& stress, const Tensor3& direction, Real time_step);

/// The right-hand side, in the layout of sys.rhs, that takes off a stress s_i (dim x dim, per
/// particle) the rows carry in excess of the true one (the rows' stress minus the true stress):
/// -div s on a momentum row, s n on a traction row (zero on the prescribed components).
template <int dim>
DenseVector stress_correction_rhs(const SolidSystem& sys, const ParticleGradient<dim>& gradient,
                                  const std::vector<Tensor<dim>>& s);

/// The strain of particle i (3 x 3; 2D: plane strain eps_zz = 0, plane stress eps_zz left 0 for
/// the return to find) from the displacement field u.
template <int dim>
Tensor3 particle_strain(const ParticleGradient<dim>& gradient, Index i, std::span<const Vec<dim>> u);

}  // namespace ryushi::structure
