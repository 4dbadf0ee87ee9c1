#pragma once
// Coupling "fluid_solid": the MPS fluid (solver "mps_fluid") loading thick elastic solids
// (solver "static_solid"), one way or both ([coupling] two_way). Per step, in this order:
//
//   1. the fluid's pressure solve; at its exchange point pressure_solved this coupling writes
//      on every particle j of the coupled solid bodies the force of the fluid's pressure,
//      F_j of fluid/pressure_force.hpp (the formula of the wall_force probe), into
//      field::ExternalForce (zero on the solid particles no fluid touches);
//   2. the fluid's correction;
//   3. the solid's solve, F_j among its loads (structure/solid_system.hpp: external_load_rhs);
//      at its exchange point structure_solved, with two_way the solid's particles move toward
//      X_j + u_j (X_j in field::ReferencePosition, u_j its displacement) by the fraction omega
//      ([coupling] relaxation), x_j <- x_j + omega (X_j + u_j - x_j), with velocity
//      (x_j^new - x_j^old)/dt: the fluid sees the deformed wall from the next step on.
//      One way, they stay at X_j and the displacement is only written.
//
// Why the relaxation: a static solid has no inertia, so handing its whole displacement to the
// fluid each step makes the exchange a fixed-point iteration whose gain is the fluid's pressure
// response to a wall displacement times the wall's compliance; above 1 it diverges (water at
// rest against the 40 mm plate of validation/elastic_wall_hydrostatic: the wall force
// alternates between 0 and a growing value from the second step). Moving the wall by omega of
// the change converges where omega (1 + gain) < 2, to the same equilibrium. The gain grows as
// l0 / dt^2 (the pressure's response to a density error), so no one omega fits every
// resolution: from the second step omega follows Aitken's rule (Irons & Tuck 1969; Kuettler &
// Wall 2008, the standard of partitioned FSI) on the residuals r = X + u - x of consecutive
// steps, omega_k = -omega_{k-1} (r_{k-1} . (r_k - r_{k-1})) / |r_k - r_{k-1}|^2, kept in
// [1e-3, 1]: a secant estimate of 1 / (1 + gain). r_{k-1} is kept per particle
// (field::CouplingResidual).
//
// The solid's particles act as the fluid's wall where they face it (fluid/pressure_carriers.hpp:
// within 2.5 l0 of a fluid particle they carry a pressure; the others count toward the number
// density only). The solid is solved statically at each step: the wall's inertia is left out
// (a later, time-stepped solid adds it).
#include <map>
#include <string>
#include <vector>

#include "ryushi/io/case_spec.hpp"
#include "ryushi/scheme/exchange.hpp"
#include "ryushi/scheme/scheme_info.hpp"

namespace ryushi::io {
class TableReader;
}

namespace ryushi::field {
/// The coupling's last residual X + u - x of a solid particle (m): Aitken's relaxation.
struct CouplingResidual : VectorField { static constexpr std::string_view label = "coupling_residual"; };
}  // namespace ryushi::field

namespace ryushi::fsi {

/// [coupling] of a run with solver = ["mps_fluid", "static_solid"].
struct FluidSolidSettings {
  bool two_way = false;             ///< the solid's displacement moves its particles
  /// two_way: the fraction omega of the change in displacement the particles take in the
  /// first step, x_j <- x_j + omega (X_j + u_j - x_j) (see the file comment), in (0, 1]; later
  /// steps take Aitken's omega
  Real relaxation = 0.1;
  std::vector<std::string> bodies;  ///< the solid bodies the fluid loads (empty: every solid body)
  io::SourceRef source;             ///< the section, for errors
};

/// Reads [coupling] (InputError naming the file, line and key).
FluidSolidSettings read_fluid_solid_settings(io::TableReader& t, const io::CaseSpec& spec);

template <int dim>
class FluidSolidCoupling final : public scheme::Coupling<dim> {
 public:
  explicit FluidSolidCoupling(const io::CaseSpec& spec);
  /// The fields it writes: the external force, and for two_way the reference positions (the
  /// particles' now) and the residual.
  void prepare(scheme::Context<dim>& ctx) override;
  /// With two_way: the solid's first displacement applied.
  void initialize(scheme::Context<dim>& ctx) override;
  /// The relaxation of the last move and the counters (checkpoints).
  scheme::SchemeState checkpoint_state() const override;
  void resume(scheme::Context<dim>& ctx, const scheme::SchemeState& state) override;
  void exchange(scheme::ExchangePoint point, scheme::Context<dim>& ctx, Real dt) override;
  /// fluid_force_x/y(/z): the total load of the last exchange (N, N/m in 2D); wet_solid_particles;
  /// with two_way the last relaxation (coupling_relaxation).
  std::map<std::string, double> statistics() const override;

 private:
  void load_solids(scheme::Context<dim>& ctx);
  /// x_j <- x_j + omega (X_j + u_j - x_j) for the coupled solid particles; omega = 1 at the
  /// start, then `relaxation`, then Aitken's.
  void move_solids(scheme::Context<dim>& ctx, Real dt, bool initial);
  /// Per local particle: 1 if it is of a coupled solid body.
  std::vector<std::uint8_t> coupled(const scheme::Context<dim>& ctx) const;

  FluidSolidSettings settings_;
  std::vector<bool> body_coupled_;  ///< per body id
  Real omega_ = 0;                  ///< the relaxation of the last move
  long moves_ = 0;                  ///< moves after the initial one
  Vec<dim> total_ = Vec<dim>::Zero();
  Index wet_ = 0;
};

/// Coupling "fluid_solid": its name, the solvers it joins, [coupling] and its factories.
scheme::CouplingInfo fluid_solid_coupling_info();

}  // namespace ryushi::fsi
