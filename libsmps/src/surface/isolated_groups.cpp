#include "smps/surface/isolated_groups.hpp"

#include <atomic>

#include "smps/common/parallel.hpp"

namespace smps {

namespace {

// The connected groups come from a concurrent union-find over the list's
// rows in memory order, after Jaiganesh and Burtscher's ECL-CC (2018, Proc.
// HPDC): every link points from a larger index to a smaller one, so a root
// is the smallest index of its group, and hooking is one compare-and-swap on
// a root. Two threads that race on a link see each other's change and retry;
// the groups that come out are the graph's connected components, whatever
// the order. A serial flood fill reaches the rows in the order the fill finds
// them and cannot share the work.
using Index = std::uint32_t;

Index load(std::vector<Index>& parent, Index v) {
  return std::atomic_ref<Index>(parent[v]).load(std::memory_order_relaxed);
}
void store(std::vector<Index>& parent, Index v, Index to) {
  std::atomic_ref<Index>(parent[v]).store(to, std::memory_order_relaxed);
}

// The root of v's group, halving the path on the way (every write keeps a
// link pointing to an ancestor, so a racing reader still finds the root).
Index find_root(std::vector<Index>& parent, Index v) {
  Index at = load(parent, v);
  if (at == v) return v;
  Index prev = v;
  for (Index next = load(parent, at); next < at; next = load(parent, at)) {
    store(parent, prev, next);
    prev = at;
    at = next;
  }
  return at;
}

void join(std::vector<Index>& parent, Index a, Index b) {
  Index ra = find_root(parent, a), rb = find_root(parent, b);
  while (ra != rb) {
    // Hang the larger root under the smaller; a failed swap means another
    // thread moved that root first: go on from where it now points.
    Index& larger = ra > rb ? ra : rb;
    const Index smaller = ra > rb ? rb : ra;
    Index expected = larger;
    if (std::atomic_ref<Index>(parent[larger]).compare_exchange_strong(expected, smaller, std::memory_order_relaxed))
      return;
    larger = find_root(parent, expected);
  }
}

constexpr Index kAnchored = Index(1) << 31;  // in a root's count: the group touches a flagged particle

}  // namespace

template <int Dim>
std::size_t release_isolated_groups(const PairGeometry<Dim>& pairs, const Kernel& laplacian,
                                    const std::vector<ParticleKind>& kind, std::size_t max_group_size,
                                    std::vector<std::uint8_t>& flag, GroupScratch& scratch) {
  const auto& list = pairs.list();
  const std::size_t np = list.size();
  const auto& idx = list.indices();
  auto unknown = [&](std::size_t i) { return kind[i] != ParticleKind::Dummy && !flag[i]; };
  std::vector<Index>& parent = scratch.parent;
  std::vector<Index>& count = scratch.count;
  std::vector<std::uint8_t>& touches = scratch.touches_flagged;
  parent.resize(np);
  count.resize(np);
  touches.resize(np);
  std::size_t released = 0;
  // (on one thread the worksharing loops below run orphaned, on the caller)
  parallel_region(threads_for(np), [&] {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      parent[i] = static_cast<Index>(i);
      count[i] = 0;
    }
    // Pass 1: link each unknown to its unknown neighbours of smaller index
    // (the list is symmetric, so every edge is seen once) and note whether
    // it has a flagged neighbour.
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      std::uint8_t anchored = 0;
      if (unknown(i)) {
        for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
          const Index j = idx[k];
          if (kind[j] == ParticleKind::Dummy) continue;
          if (flag[j]) {
            if (!anchored && pairs.weight(laplacian, i, k) > 0.0) anchored = 1;
          } else if (j < i && pairs.weight(laplacian, i, k) > 0.0) {
            join(parent, static_cast<Index>(i), j);
          }
        }
      }
      touches[i] = anchored;
    }
    // Pass 2: each group's size and whether it is anchored, added up at its
    // root. A thread's rows are contiguous and mostly of one group, so it
    // adds a run of them to the shared count at once.
    Index run_root = 0, run_size = 0;
    bool run_anchored = false;
    auto add_run = [&] {
      if (run_size == 0) return;
      std::atomic_ref<Index> c(count[run_root]);
      c.fetch_add(run_size, std::memory_order_relaxed);
      if (run_anchored) c.fetch_or(kAnchored, std::memory_order_relaxed);
    };
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < np; ++i) {
      if (!unknown(i)) continue;
      const Index root = find_root(parent, static_cast<Index>(i));
      store(parent, static_cast<Index>(i), root);  // the roots are final now: pass 3 reads them directly
      if (root != run_root || run_size == 0) {
        add_run();
        run_root = root;
        run_size = 0;
        run_anchored = false;
      }
      ++run_size;
      run_anchored = run_anchored || touches[i];
    }
    add_run();
#pragma omp barrier
    // Pass 3: flag the members of the small unanchored groups.
#pragma omp for schedule(static) reduction(+ : released)
    for (std::size_t i = 0; i < np; ++i) {
      if (!unknown(i)) continue;
      const Index c = count[parent[i]];
      if ((c & kAnchored) == 0 && c <= max_group_size) {
        flag[i] = 1;
        ++released;
      }
    }
  });
  return released;
}

template std::size_t release_isolated_groups<2>(const PairGeometry<2>&, const Kernel&,
                                                const std::vector<ParticleKind>&, std::size_t,
                                                std::vector<std::uint8_t>&, GroupScratch&);
template std::size_t release_isolated_groups<3>(const PairGeometry<3>&, const Kernel&,
                                                const std::vector<ParticleKind>&, std::size_t,
                                                std::vector<std::uint8_t>&, GroupScratch&);

}  // namespace smps
