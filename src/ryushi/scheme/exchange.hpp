#pragma once
// The exchange points of a step, where one physics hands data to another (docs/architecture.md):
//
//   pressure_solved      the fluid has solved its pressure Poisson equation (field::Pressure
//                        holds P^{k+1} at the predicted positions, ctx.neighbors is current);
//                        its correction has not run yet;
//   structure_solved     a solid has solved for its displacement (field::Displacement).
//
// A scheme calls Exchange::reached at its points; the run dispatches to its couplings. A
// Coupling owns what moves between the schemes (it reads and writes particle fields: the schemes
// never see each other).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ryushi/scheme/checkpoint_state.hpp"
#include "ryushi/scheme/context.hpp"

namespace ryushi::scheme {

enum class ExchangePoint { pressure_solved, structure_solved };

template <int dim>
class Exchange {
 public:
  virtual ~Exchange() = default;
  /// A scheme has reached `point` in a step of length dt (0 outside a step: a solid's first
  /// solve in initialize()).
  virtual void reached(ExchangePoint point, Context<dim>& ctx, Real dt) = 0;
};

/// For a scheme run on its own: nothing to exchange.
template <int dim>
class NoExchange final : public Exchange<dim> {
 public:
  void reached(ExchangePoint, Context<dim>&, Real) override {}
};

/// What moves between two schemes at the exchange points.
template <int dim>
class Coupling {
 public:
  virtual ~Coupling() = default;
  /// After every scheme's prepare(): the coupling's input checks and the fields it writes
  /// (TimeScheme::prepare).
  virtual void prepare(Context<dim>&) {}
  /// After every scheme's initialize().
  virtual void initialize(Context<dim>&) {}
  virtual void exchange(ExchangePoint point, Context<dim>& ctx, Real dt) = 0;
  virtual std::map<std::string, double> statistics() const { return {}; }
  /// Checkpoints, as TimeScheme::checkpoint_state and resume (called after the schemes').
  virtual SchemeState checkpoint_state() const { return {}; }
  virtual void resume(Context<dim>&, const SchemeState&) {}
};

/// An Exchange that hands every point to each coupling, in order.
template <int dim>
class CouplingExchange final : public Exchange<dim> {
 public:
  explicit CouplingExchange(std::vector<Coupling<dim>*> couplings) : couplings_(std::move(couplings)) {}
  void reached(ExchangePoint point, Context<dim>& ctx, Real dt) override {
    for (auto* c : couplings_) c->exchange(point, ctx, dt);
  }

 private:
  std::vector<Coupling<dim>*> couplings_;
};

}  // namespace ryushi::scheme
