#include "smps/step/discretisation.hpp"

#include <stdexcept>
#include <string>

namespace smps {

template <int Dim>
Discretisation<Dim>::Discretisation(const NumericsConfig& num, double l0)
    : kernels_(num, l0, Dim), skin_(num.neighbor_skin * l0), list_radius_(kernels_.max_radius() + skin_) {}

template <int Dim>
bool Discretisation<Dim>::refresh(ParticleSet<Dim>& ps, int reorder_interval) {
  if (list_.builds() > 0 && !force_rebuild_ && !list_.stale(ps.position, skin_)) return false;
  force_rebuild_ = false;
  if (reorder_interval > 0 && (list_.builds() == 0 || rebuilds_since_reorder_ >= reorder_interval)) {
    ps.permute(list_.cell_order(ps.position, list_radius_));
    rebuilds_since_reorder_ = 0;
  }
  list_.build(ps.position, ps.kind, list_radius_);
  ++rebuilds_since_reorder_;
  return true;
}

template <int Dim>
NeighborListState<Dim> Discretisation<Dim>::state() const {
  return {list_.built_at(), list_.builds(), rebuilds_since_reorder_};
}

template <int Dim>
void Discretisation<Dim>::restore(const NeighborListState<Dim>& state, const std::vector<ParticleKind>& kind) {
  if (state.built_at.size() != kind.size())
    throw std::invalid_argument("neighbour list: built at " + std::to_string(state.built_at.size()) +
                                " positions for " + std::to_string(kind.size()) + " particles");
  if (state.builds < 1 || state.rebuilds_since_reorder < 0)
    throw std::invalid_argument("neighbour list: counters " + std::to_string(state.builds) + " builds, " +
                                std::to_string(state.rebuilds_since_reorder) + " since the last reorder");
  list_.restore(state.built_at, kind, list_radius_, state.builds);
  rebuilds_since_reorder_ = state.rebuilds_since_reorder;
  force_rebuild_ = false;
}

template class Discretisation<2>;
template class Discretisation<3>;

}  // namespace smps
