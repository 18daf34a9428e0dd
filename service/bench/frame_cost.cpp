// What one published frame costs, split by thread: the copy of the fields
// that the simulation thread makes (take_frame), and the encoding into
// chunks and the sends that the publisher thread does. Medians over many
// repetitions, for a lattice of N particles.
//
//   smps-service-frame-cost [N] [--url URL]    (default 11392, memq://)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "frame_encoder.hpp"
#include "frame_fields.hpp"
#include "frame_snapshot.hpp"
#include "lcm_bus.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

smps::ParticleSet<2> lattice(std::size_t n) {
  smps::ParticleSet<2> p;
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  for (std::size_t i = 0; i < n; ++i) {
    p.add(smps::Vec<2>(0.005 * (i % side), 0.005 * (i / side)), smps::Vec<2>(0.1, -0.2),
          i % 8 == 0 ? smps::ParticleKind::Wall : smps::ParticleKind::Fluid, i % 8 == 0 ? 0 : -1);
    p.pressure.back() = 1000.0 + i;
    p.number_density.back() = 5.5;
  }
  p.group_names = {"tank"};
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 11392;
  std::string url = "memq://";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--url" && i + 1 < argc)
      url = argv[++i];
    else
      n = std::strtoul(argv[i], nullptr, 10);
  }
  const auto particles = lattice(n);
  smps::service::LcmBus bus(url);
  const int repeats = 200;
  for (bool float64 : {false, true}) {
    smps::service::FrameSelection selection{smps::service::default_frame_fields(2), float64, true};
    std::vector<double> copy, encode, send;
    std::size_t bytes = 0, chunks = 0;
    smps::service::FrameSnapshot frame;  // reused, as the service reuses sent frames
    smps::service::FrameEncoder encoder;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = Clock::now();
      smps::service::take_frame_into(particles, selection, frame);
      const auto t1 = Clock::now();
      const auto& encoded = encoder.encode(frame, 60000);
      const auto t2 = Clock::now();
      for (const auto& chunk : encoded) bus.publish("BENCH_FRAME", chunk);
      const auto t3 = Clock::now();
      if (url == "memq://") bus.handle(std::chrono::milliseconds(0));  // memq keeps what nobody takes
      copy.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      encode.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
      send.push_back(std::chrono::duration<double, std::micro>(t3 - t2).count());
      bytes = 0;
      for (const auto& chunk : encoded) bytes += chunk.size();
      chunks = encoded.size();
    }
    std::printf("%zu particles, %s, %zu fields: %zu bytes in %zu chunks\n", n, float64 ? "float64" : "float32",
                selection.fields.size(), bytes, chunks);
    std::printf("  simulation thread (copy):   %8.1f us median\n", median(copy));
    std::printf("  publisher thread (encode):  %8.1f us median\n", median(encode));
    std::printf("  publisher thread (send %s): %8.1f us median\n", url.c_str(), median(send));
  }
  return 0;
}
