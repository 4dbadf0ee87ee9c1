// Solver "static_solid": its case section [static_solid] (static_solid_scheme.hpp,
// StaticSolidSettings; the keys: docs/case-format.md).
#include <fmt/format.h>

#include "ryushi/io/toml_table_reader.hpp"
#include "ryushi/linsolve/solver_registry.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::structure {

const io::EnumNames<RotationDivergenceForm>& gradient_form_names() {
  static const io::EnumNames<RotationDivergenceForm> names = {{"mps", RotationDivergenceForm::mps},
                                                              {"corrected", RotationDivergenceForm::corrected},
                                                              {"quadratic", RotationDivergenceForm::quadratic},
                                                              {"cubic", RotationDivergenceForm::cubic}};
  return names;
}

const io::EnumNames<SurfaceTreatment>& surface_treatment_names() {
  static const io::EnumNames<SurfaceTreatment> names = {{"springs", SurfaceTreatment::springs},
                                                        {"traction", SurfaceTreatment::traction}};
  return names;
}

const io::EnumNames<AmgPreconditioner>& amg_preconditioner_names() {
  static const io::EnumNames<AmgPreconditioner> names = {{"auto", AmgPreconditioner::automatic},
                                                         {"springs", AmgPreconditioner::springs},
                                                         {"network", AmgPreconditioner::network},
                                                         {"operator", AmgPreconditioner::operator_matrix}};
  return names;
}

StaticSolidSettings read_static_solid_settings(io::TableReader& t) {
  StaticSolidSettings s;
  s.source = t.ref();
  s.solver.type = t.optional_choice("linear_solver", linsolve::builtin_solver_names(), s.solver.type);
  s.solver.tolerance = t.optional_quantity("tolerance", io::dims::none, s.solver.tolerance);
  t.check(s.solver.tolerance > 0 && s.solver.tolerance < 1, "tolerance",
          fmt::format("must be in (0, 1) (got {})", s.solver.tolerance));
  s.solver.max_iterations = t.optional<int>("max_iterations", s.solver.max_iterations);
  t.check(s.solver.max_iterations >= 1, "max_iterations", fmt::format("must be >= 1 (got {})", s.solver.max_iterations));
  s.gradient = t.optional_enum("gradient", gradient_form_names(), s.gradient);
  s.surface = t.optional_enum("surface", surface_treatment_names(), s.surface);
  static const io::EnumNames<int> fits = {{"quadratic", 2}, {"cubic", 3}};
  s.surface_fit_order = t.optional_enum("surface_fit", fits, s.surface_fit_order);
  s.eliminate = t.optional<bool>("eliminate", s.eliminate);
  s.amg_preconditioner = t.optional_enum("amg_preconditioner", amg_preconditioner_names(), s.amg_preconditioner);
  PlasticitySettings& p = s.plasticity;
  p.method = t.optional_enum("plasticity", plasticity_method_names(), p.method);
  p.solver = t.optional_enum("plastic_solver", plastic_solver_names(), p.solver);
  p.tolerance = t.optional_quantity("plastic_tolerance", io::dims::none, p.tolerance);
  t.check(p.tolerance > 0 && p.tolerance < 1, "plastic_tolerance", fmt::format("must be in (0, 1) (got {})", p.tolerance));
  p.max_iterations = t.optional<int>("plastic_max_iterations", p.max_iterations);
  t.check(p.max_iterations >= 1 && p.max_iterations <= 100000, "plastic_max_iterations",
          fmt::format("must be in [1, 100000] (got {})", p.max_iterations));
  p.step_halvings = t.optional<int>("step_halvings", p.step_halvings);
  t.check(p.step_halvings >= 0 && p.step_halvings <= 30, "step_halvings",
          fmt::format("must be in [0, 30] (got {})", p.step_halvings));
  p.yielded_stiffness = t.optional_quantity("yielded_stiffness", io::dims::none, p.yielded_stiffness);
  t.check(p.yielded_stiffness > 0 && p.yielded_stiffness < 1, "yielded_stiffness",
          fmt::format("must be in (0, 1) (got {})", p.yielded_stiffness));
  p.yielded_poisson = t.optional_quantity("yielded_poisson", io::dims::none, p.yielded_poisson);
  t.check(p.yielded_poisson >= 0 && p.yielded_poisson < 0.5, "yielded_poisson",
          fmt::format("must be in [0, 0.5) (got {})", p.yielded_poisson));
  p.yield_overshoot = t.optional_quantity("yield_overshoot", io::dims::none, p.yield_overshoot);
  t.check(p.yield_overshoot > 0 && p.yield_overshoot < 1, "yield_overshoot",
          fmt::format("must be in (0, 1) (got {})", p.yield_overshoot));
  s.large_deformation = t.optional<bool>("large_deformation", s.large_deformation);
  s.damage_increment = t.optional_quantity("damage_increment", io::dims::none, s.damage_increment);
  t.check(s.damage_increment > 0 && s.damage_increment <= 0.5, "damage_increment",
          fmt::format("must be in (0, 0.5] (got {})", s.damage_increment));
  s.increments = t.optional<int>("increments", s.increments);
  t.check(s.increments >= 1 && s.increments <= 1000000, "increments",
          fmt::format("must be in [1, 1e6] (got {})", s.increments));
  return s;
}

}  // namespace ryushi::structure
