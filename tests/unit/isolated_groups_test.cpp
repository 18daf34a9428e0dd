// Pressure unknowns that no free-surface particle anchors: which groups are
// released, on one thread and on two. The blocks are larger than the size
// from which the loops run on several threads, so the two-thread runs split
// a group between the threads.
#include <gtest/gtest.h>
#include <omp.h>

#include "smps/common/parallel.hpp"
#include "smps/surface/isolated_groups.hpp"

using namespace smps;

namespace {

constexpr double kLaplacianRadius = 3.1;  // l0 = 1
constexpr int kBlockSide = 130;           // 16,900 particles
static_assert(static_cast<std::size_t>(kBlockSide) * kBlockSide >= kParallelMinItems);

struct Scene {
  ParticleSet<2> ps;
  std::vector<std::uint8_t> flag;
  NeighborList<2> list;
  Kernel laplacian{KernelType::Rational, kLaplacianRadius, 2};

  std::size_t add(double x, double y, ParticleKind kind = ParticleKind::Fluid, bool flagged = false) {
    ps.add(Vec<2>(x, y), Vec<2>::Zero(), kind);
    flag.push_back(flagged ? 1 : 0);
    return ps.size() - 1;
  }
  // An n x n lattice at spacing 1 from (x0, 0); returns its first index.
  std::size_t block(double x0, int n) {
    const std::size_t first = ps.size();
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) add(x0 + i, j);
    return first;
  }
  // Runs the release on `threads` threads; returns the flags after it and
  // the count it reported.
  std::pair<std::vector<std::uint8_t>, std::size_t> release(std::size_t max_group_size, int threads) {
    list.build(ps.position, ps.kind, kLaplacianRadius + 0.1);
    std::vector<std::uint8_t> out = flag;
    GroupScratch scratch;
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    const std::size_t released =
        release_isolated_groups(PairGeometry<2>(list, ps.position), laplacian, ps.kind, max_group_size, out, scratch);
    omp_set_num_threads(before);
    return {out, released};
  }
};

}  // namespace

class IsolatedGroups : public ::testing::TestWithParam<int> {};

TEST_P(IsolatedGroups, ReleasesTheSmallUnanchoredGroupsOnly) {
  Scene s;
  const std::size_t tank = s.block(0, kBlockSide);
  for (int i = 0; i < kBlockSide; ++i) s.flag[tank + i * kBlockSide + kBlockSide - 1] = 1;  // its top row
  const std::size_t sealed = s.block(200, 5);  // 25 > the limit of 10: a sealed box, left to the solver
  const std::size_t spray = s.add(300, 0);     // three close particles, nothing flagged near
  s.add(300.5, 0);
  s.add(301, 0.3);
  const std::size_t touching = s.add(400, 0);  // two, 1.4 from a flagged particle
  s.add(400.6, 0);
  s.add(402, 0, ParticleKind::Fluid, true);
  const std::size_t beside_dummy = s.add(500, 0);  // two, beside a flagged dummy: a dummy anchors nothing
  s.add(500.5, 0);
  s.add(502, 0, ParticleKind::Dummy, true);
  const std::size_t lone = s.add(600, 0);

  std::vector<std::uint8_t> expected = s.flag;
  for (std::size_t i : {spray, spray + 1, spray + 2, beside_dummy, beside_dummy + 1, lone}) expected[i] = 1;
  const auto [flag, released] = s.release(10, GetParam());
  EXPECT_EQ(released, 6u);
  for (std::size_t i = 0; i < flag.size(); ++i)
    EXPECT_EQ(flag[i], expected[i]) << "particle " << i << " at " << s.ps.position[i].transpose();
  EXPECT_EQ(flag[sealed], 0);
  EXPECT_EQ(flag[touching], 0);
}

TEST_P(IsolatedGroups, OneFlaggedParticleAnchorsTheWholeBlock) {
  // The flag is at the block's last particle, the group's first is at its
  // first: on two threads they lie in different halves.
  Scene s;
  s.block(0, kBlockSide);
  s.flag.back() = 1;
  const auto [flag, released] = s.release(s.ps.size(), GetParam());
  EXPECT_EQ(released, 0u);
  EXPECT_EQ(flag, s.flag);
}

TEST_P(IsolatedGroups, ReleasesAGroupOfExactlyTheLimitAndNotOneMore) {
  // The group's size is counted whole across the threads' halves.
  Scene s;
  s.block(0, kBlockSide);
  const std::size_t size = s.ps.size();
  const auto [at_limit, released] = s.release(size, GetParam());
  EXPECT_EQ(released, size);
  EXPECT_EQ(at_limit, std::vector<std::uint8_t>(size, 1));
  const auto [over_limit, none] = s.release(size - 1, GetParam());
  EXPECT_EQ(none, 0u);
  EXPECT_EQ(over_limit, s.flag);
}

INSTANTIATE_TEST_SUITE_P(Threads, IsolatedGroups, ::testing::Values(1, 2),
                         [](const ::testing::TestParamInfo<int>& p) { return std::to_string(p.param) + "Threads"; });
