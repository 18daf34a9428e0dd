// Reordering the particles (numerics.reorder_interval) only changes the order
// of the sums: a run that reorders at every list rebuild must follow the run
// that never reorders to round-off. The sources that weigh the predicted
// state against the start of the step (n^k, div u^k) keep that start state
// indexed like the particles, so a reorder between it and the pressure solve
// would hand every particle another particle's n^k.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "smps/scene/scene_loader.hpp"
#include "smps/step/simulation.hpp"

namespace smps {
namespace {

// Water pushed by a piston into a tank: the flow moves the particles half
// the skin in a few steps, so lists are rebuilt both at the start of a step
// and after the prediction. CHOLMOD solves the PPE to round-off, so two runs
// that differ only in the order of their sums stay within round-off of each
// other over these few steps.
SceneSetup piston(const std::string& source, int reorder_interval) {
  v1::Scene scene = parse_scene_text(R"(
name: "reorder_piston"
spacing: 0.01
gravity { y: -9.81 }
fluid { box { min { x: 0.1 y: 0 } max { x: 0.3 y: 0.1 } } }
walls { group: "tank" tank { min { x: 0 y: 0 } max { x: 0.4 y: 0.3 } } }
walls { group: "piston" slab { min { x: 0.06 y: 0 } max { x: 0.1 y: 0.2 } } wet_face: PLUS_X velocity { x: 0.4 } }
output { end_time: 10 output_interval: 0.01 frame_format: NONE }
numerics { method: SMPS_PLUS solver: CHOLMOD }
)",
                                     "reorder_piston");
  apply_override(scene, "numerics.ppe_source=" + source);
  apply_override(scene, "numerics.reorder_interval=" + std::to_string(reorder_interval));
  return to_setup(scene, "reorder_piston");
}

// Largest |p_a - p_b| over the particles, matched by id, over rho g H.
double pressure_difference(const Simulation<2>& a, const Simulation<2>& b) {
  const auto &p = a.particles(), &q = b.particles();
  std::vector<double> by_id(p.size());
  for (std::size_t i = 0; i < q.size(); ++i) by_id[q.id[i]] = q.pressure[i];
  double most = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) most = std::max(most, std::abs(p.pressure[i] - by_id[p.id[i]]));
  return most / (1000.0 * 9.81 * 0.1);
}

class Reorder : public ::testing::TestWithParam<const char*> {};

TEST_P(Reorder, ChangesNothingButTheOrderOfTheSums) {
  Simulation<2> never(piston(GetParam(), 0)), always(piston(GetParam(), 1));
  double most = 0.0;
  for (int step = 0; step < 60; ++step) {
    never.step(2e-4);
    always.step(2e-4);
    most = std::max(most, pressure_difference(never, always));
  }
  ASSERT_NE(never.particles().id, always.particles().id) << "the runs never reordered: the test tests nothing";
  // Round-off: each step's pressure is a direct solve of a system whose
  // entries differ in their last bits (sums taken in another order); 1e-8 of
  // rho g H is many orders above that and many below the O(1) error of a
  // start state read in the wrong order.
  EXPECT_LT(most, 1e-8) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(StartStateSources, Reorder,
                         ::testing::Values("NUMBER_DENSITY", "MIXED_DIVERGENCE", "MIXED_CORRECTED",
                                           "ERROR_COMPENSATING"));

}  // namespace
}  // namespace smps
