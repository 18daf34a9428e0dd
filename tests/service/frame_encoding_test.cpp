// Frames: the copy taken on the simulation thread and its encoding into
// bounded chunks that a receiver puts back together.
#include <gtest/gtest.h>

#include "frame_encoder.hpp"
#include "frame_fields.hpp"
#include "frame_snapshot.hpp"
#include "smps/v1/service.pb.h"

namespace smps::service {
namespace {

ParticleSet<2> lattice(int n) {
  ParticleSet<2> p;
  p.group_names = {"floor"};
  for (int i = 0; i < n; ++i) {
    const bool wall = i % 5 == 0;
    p.add(Vec<2>(0.001 * i, -0.5 * i), Vec<2>(i, -i), wall ? ParticleKind::Wall : ParticleKind::Fluid, wall ? 0 : -1);
    p.pressure.back() = 10.0 * i;
    p.number_density.back() = 1.0 + i;
  }
  return p;
}

TEST(FrameSnapshot, CopiesTheChosenFieldsOfTheChosenParticles) {
  const auto particles = lattice(20);
  FrameSelection selection{{"x", "p", "kind", "group"}, /*float64=*/true, /*include_walls=*/false};
  const FrameSnapshot frame = take_frame(particles, selection);
  ASSERT_EQ(frame.count, 16u);  // every fifth particle is a wall
  ASSERT_EQ(frame.columns.size(), 4u);
  EXPECT_EQ(frame.columns[0].name, "x");
  EXPECT_DOUBLE_EQ(frame.columns[0].f64[0], 0.001);  // particle 1, the first fluid one
  EXPECT_DOUBLE_EQ(frame.columns[1].f64[0], 10.0);
  EXPECT_EQ(frame.columns[2].ints[0], 0);
  EXPECT_EQ(frame.columns[3].ints[0], -1);
  EXPECT_EQ(frame.group_names, std::vector<std::string>{"floor"});
}

TEST(FrameSnapshot, Float32HalvesThePrecisionOnly) {
  const auto particles = lattice(3);
  const FrameSnapshot frame = take_frame(particles, {{"y"}, false, true});
  ASSERT_EQ(frame.columns[0].f32.size(), 3u);
  EXPECT_EQ(frame.columns[0].f32[2], static_cast<float>(-1.0));
  EXPECT_TRUE(frame.columns[0].f64.empty());
}

TEST(FrameFields, UnknownNamesAreNamed) {
  EXPECT_TRUE(check_frame_fields({"x", "y", "id", "group"}, 2).empty());
  EXPECT_NE(check_frame_fields({"x", "pressure"}, 2).find("'pressure'"), std::string::npos);
  EXPECT_FALSE(check_frame_fields({"z"}, 2).empty());  // no z in 2D
}

TEST(FrameEncoder, ChunksStayUnderTheBoundAndCoverEveryParticleInOrder) {
  const auto particles = lattice(10000);
  FrameSelection selection{default_frame_fields(2), false, true};
  selection.fields.push_back("id");
  FrameSnapshot frame = take_frame(particles, selection);
  frame.run_id = "run-1";
  frame.frame = 7;
  const std::size_t bound = 8192;
  const auto chunks = encode_frame(frame, bound);
  // 6 floats + 3 small ints + an id of up to 3 varint bytes: at least ~27
  // bytes per particle, so 10,000 particles need more than 30 chunks of 8 KB.
  ASSERT_GT(chunks.size(), 30u);
  std::uint32_t next = 0;
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    EXPECT_LE(chunks[c].size(), bound);
    v1::Frame message;
    ASSERT_TRUE(message.ParseFromString(chunks[c]));
    EXPECT_EQ(message.chunk_index(), c);
    EXPECT_EQ(message.chunk_count(), chunks.size());
    EXPECT_EQ(message.count(), 10000u);
    EXPECT_EQ(message.frame(), 7);
    EXPECT_EQ(message.first(), next);
    ASSERT_EQ(message.fields_size(), static_cast<int>(selection.fields.size()));
    const auto& x = message.fields(0);
    EXPECT_EQ(x.name(), "x");
    for (int k = 0; k < x.f32_size(); ++k) EXPECT_EQ(x.f32(k), static_cast<float>(0.001 * (next + k)));
    const auto& id = message.fields(message.fields_size() - 1);
    for (int k = 0; k < id.ints_size(); ++k) EXPECT_EQ(id.ints(k), next + k);
    next += x.f32_size();
    EXPECT_EQ(message.group_names_size(), c == 0 ? 1 : 0);
  }
  EXPECT_EQ(next, 10000u);
}

TEST(FrameEncoder, ASmallFrameIsOneMessage) {
  const auto chunks = encode_frame(take_frame(lattice(10), {{"x", "y"}, true, true}), 60000);
  ASSERT_EQ(chunks.size(), 1u);
  v1::Frame message;
  ASSERT_TRUE(message.ParseFromString(chunks[0]));
  EXPECT_EQ(message.chunk_count(), 1u);
  EXPECT_EQ(message.fields(1).f64_size(), 10);
}

}  // namespace
}  // namespace smps::service
