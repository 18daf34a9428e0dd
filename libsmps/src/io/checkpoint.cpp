#include "smps/io/checkpoint.hpp"

#include <fcntl.h>
#include <omp.h>
#include <unistd.h>

#include <array>
#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <type_traits>
#include <vector>

#ifndef SMPS_VERSION
#define SMPS_VERSION "unknown"
#endif

namespace smps {

static_assert(std::endian::native == std::endian::little, "checkpoints are written little-endian, as this machine is");

namespace {

constexpr char kMagic[8] = {'S', 'M', 'P', 'S', 'C', 'K', 'P', 'T'};
constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kVersionBytes = 16;
constexpr std::uint32_t kEndMark = 0x21444e45;  // "END!"

std::array<std::uint32_t, 256> make_crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}

// Appends fields in a fixed order; every array carries its length.
class PayloadWriter {
 public:
  std::string bytes;

  template <class T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes += s;
  }
  template <class T>
  void put_array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  template <int Dim>
  void put_vec(const Vec<Dim>& x) {
    for (int d = 0; d < Dim; ++d) put<double>(x[d]);
  }
  template <int Dim>
  void put_vecs(const std::vector<Vec<Dim>>& v) {
    put<std::uint64_t>(v.size());
    for (const auto& x : v) put_vec<Dim>(x);
  }
};

// Reads them back; every read says what it reads, so that a payload that
// does not parse is refused with the field it stopped at.
class PayloadReader {
 public:
  PayloadReader(std::string_view bytes, const std::string& name) : rest_(bytes), name_(name) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(name_ + ": not a valid checkpoint payload: " + what);
  }
  template <class T>
  T get(const char* what) {
    T v;
    if (rest_.size() < sizeof v) fail(std::string("it ends inside ") + what);
    std::memcpy(&v, rest_.data(), sizeof v);
    rest_.remove_prefix(sizeof v);
    return v;
  }
  std::size_t count(const char* what, std::size_t element_bytes) {
    const auto n = get<std::uint64_t>(what);
    if (element_bytes > 0 && n > rest_.size() / element_bytes)
      fail(std::string(what) + " claims " + std::to_string(n) + " entries, more than the payload holds");
    return static_cast<std::size_t>(n);
  }
  std::string get_string(const char* what) {
    const std::size_t n = count(what, 1);
    std::string s(rest_.substr(0, n));
    rest_.remove_prefix(n);
    return s;
  }
  template <class T>
  std::vector<T> get_array(const char* what, std::size_t expected) {
    const std::size_t n = count(what, sizeof(T));
    if (n != expected) fail(std::string(what) + ": " + std::to_string(n) + " entries, expected " + std::to_string(expected));
    std::vector<T> v(n);
    std::memcpy(v.data(), rest_.data(), n * sizeof(T));
    rest_.remove_prefix(n * sizeof(T));
    return v;
  }
  template <int Dim>
  Vec<Dim> get_vec(const char* what) {
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = get<double>(what);
    return x;
  }
  template <int Dim>
  std::vector<Vec<Dim>> get_vecs(const char* what, std::size_t expected, bool may_be_empty = false) {
    const std::size_t n = count(what, Dim * sizeof(double));
    if (n != expected && !(may_be_empty && n == 0))
      fail(std::string(what) + ": " + std::to_string(n) + " entries, expected " + std::to_string(expected));
    std::vector<Vec<Dim>> v(n);
    for (auto& x : v) x = get_vec<Dim>(what);
    return v;
  }
  bool done() const { return rest_.empty(); }

 private:
  std::string_view rest_;
  const std::string& name_;
};

template <class T>
T read_at(std::string_view bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof v);
  return v;
}

template <class T>
void write_at(std::string& bytes, std::size_t offset, T v) {
  std::memcpy(bytes.data() + offset, &v, sizeof v);
}

std::string hex(std::uint64_t v, int digits) {
  char text[24];
  std::snprintf(text, sizeof text, "%0*llx", digits, static_cast<unsigned long long>(v));
  return text;
}

template <int Dim>
void put_simulation(PayloadWriter& w, const SimulationState<Dim>& s) {
  const auto& p = s.particles;
  w.put<double>(s.time);
  w.put<std::int64_t>(s.steps);
  w.put<std::uint64_t>(s.initial_fluid);
  w.put<std::uint64_t>(s.removed);
  w.put_vec<Dim>(s.domain_min);
  w.put_vec<Dim>(s.domain_max);
  w.put<std::uint64_t>(p.group_names.size());
  for (const auto& g : p.group_names) w.put_string(g);
  w.put<std::uint64_t>(p.size());
  w.put_vecs<Dim>(p.position);
  w.put_vecs<Dim>(p.velocity);
  w.put_array(p.pressure);
  w.put_array(p.number_density);
  w.put_array(p.kind);
  w.put_array(p.free_surface);
  w.put_array(p.wall_group);
  w.put_array(p.id);
  w.put_vecs<Dim>(p.face);
  w.put_vecs<Dim>(s.wall_velocity);
  w.put<std::int64_t>(s.list.builds);
  w.put<std::int64_t>(s.list.rebuilds_since_reorder);
  w.put_vecs<Dim>(s.list.built_at);
}

template <int Dim>
SimulationState<Dim> get_simulation(PayloadReader& r) {
  SimulationState<Dim> s;
  auto& p = s.particles;
  s.time = r.get<double>("the time");
  s.steps = r.get<std::int64_t>("the step count");
  s.initial_fluid = r.get<std::uint64_t>("the initial fluid count");
  s.removed = r.get<std::uint64_t>("the removed count");
  s.domain_min = r.get_vec<Dim>("the domain");
  s.domain_max = r.get_vec<Dim>("the domain");
  const std::size_t groups = r.count("the wall groups", sizeof(std::uint64_t));
  if (groups > static_cast<std::size_t>(std::numeric_limits<std::int16_t>::max())) r.fail("too many wall groups");
  for (std::size_t g = 0; g < groups; ++g) p.group_names.push_back(r.get_string("a wall group's name"));
  const std::size_t n = r.count("the particle count", 0);
  p.position = r.get_vecs<Dim>("positions", n);
  p.velocity = r.get_vecs<Dim>("velocities", n);
  p.pressure = r.get_array<double>("pressures", n);
  p.number_density = r.get_array<double>("number densities", n);
  p.kind = r.get_array<ParticleKind>("kinds", n);
  p.free_surface = r.get_array<std::uint8_t>("free-surface flags", n);
  p.wall_group = r.get_array<std::int16_t>("wall groups", n);
  p.id = r.get_array<std::uint32_t>("ids", n);
  p.face = r.get_vecs<Dim>("wall faces", n, true);
  s.wall_velocity = r.get_vecs<Dim>("wall velocities", groups);
  s.list.builds = r.get<std::int64_t>("the list's build count");
  s.list.rebuilds_since_reorder = r.get<std::int64_t>("the list's reorder counter");
  s.list.built_at = r.get_vecs<Dim>("the list's positions", n);
  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<unsigned>(p.kind[i]) > static_cast<unsigned>(ParticleKind::Dummy))
      r.fail("particle " + std::to_string(i) + " has kind " + std::to_string(static_cast<unsigned>(p.kind[i])));
    if (p.wall_group[i] < -1 || p.wall_group[i] >= static_cast<int>(groups))
      r.fail("particle " + std::to_string(i) + " has wall group " + std::to_string(p.wall_group[i]) + " of " +
             std::to_string(groups));
  }
  return s;
}

void put_run(PayloadWriter& w, const RunState& s) {
  const RunSummary& m = s.summary;
  w.put<std::int64_t>(s.next_frame);
  w.put<std::int64_t>(m.frames);
  w.put<std::int64_t>(m.steps);
  w.put<double>(m.sim_time);
  w.put<double>(m.wall_seconds);
  w.put<double>(m.ppe_seconds);
  w.put<std::uint64_t>(m.fluid);
  w.put<std::uint64_t>(m.wall);
  w.put<std::uint64_t>(m.dummy);
  w.put<std::uint64_t>(m.removed);
}

RunState get_run(PayloadReader& r) {
  RunState s;
  RunSummary& m = s.summary;
  s.next_frame = r.get<std::int64_t>("the next output");
  m.frames = r.get<std::int64_t>("the frame count");
  m.steps = r.get<std::int64_t>("the run's steps");
  m.sim_time = r.get<double>("the run's time");
  m.wall_seconds = r.get<double>("the run's wall time");
  m.ppe_seconds = r.get<double>("the run's PPE time");
  m.fluid = r.get<std::uint64_t>("the run's fluid count");
  m.wall = r.get<std::uint64_t>("the run's wall count");
  m.dummy = r.get<std::uint64_t>("the run's dummy count");
  m.removed = r.get<std::uint64_t>("the run's removed count");
  if (s.next_frame < 0 || m.frames < 0 || m.frames > s.next_frame) r.fail("inconsistent output counters");
  return s;
}

// Per-step timings go in single precision: they are measurements, and a
// long run has many.
void put_timings(PayloadWriter& w, const RunTimings& t) {
  w.put<double>(t.neighbors_seconds);
  w.put<double>(t.operators_seconds);
  w.put<double>(t.ppe_assembly_seconds);
  w.put<double>(t.ppe_solve_seconds);
  w.put<double>(t.step_seconds);
  w.put<std::int64_t>(t.ppe_setups);
  w.put<std::uint64_t>(t.steps.size());
  for (const auto& step : t.steps)
    for (double v : step) w.put<float>(static_cast<float>(v));
}

RunTimings get_timings(PayloadReader& r) {
  RunTimings t;
  t.neighbors_seconds = r.get<double>("the timings");
  t.operators_seconds = r.get<double>("the timings");
  t.ppe_assembly_seconds = r.get<double>("the timings");
  t.ppe_solve_seconds = r.get<double>("the timings");
  t.step_seconds = r.get<double>("the timings");
  t.ppe_setups = r.get<std::int64_t>("the timings");
  const std::size_t n = r.count("the step timings", 6 * sizeof(float));
  t.steps.resize(n);
  for (auto& step : t.steps)
    for (double& v : step) v = r.get<float>("the step timings");
  return t;
}

[[noreturn]] void refuse(const std::string& name, const std::string& what) { throw CheckpointError(name + ": " + what); }

}  // namespace

const char* library_version() { return SMPS_VERSION; }

std::uint64_t scene_hash(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  static const std::array<std::uint32_t, 256> table = make_crc_table();
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ p[i]) & 0xffu] ^ (crc >> 8);
  return ~crc;
}

template <int Dim>
Checkpoint<Dim> make_checkpoint(const Simulation<Dim>& sim, const Run<Dim>& run, const ObserverList<Dim>* files,
                                std::string scene_text) {
  Checkpoint<Dim> c;
  c.scene_text = std::move(scene_text);
  c.threads = omp_get_max_threads();
  c.simulation = sim.state();
  c.run = run.state();
  if (files)
    for (const auto& o : *files)
      if (const auto* json = dynamic_cast<const RunJsonObserver<Dim>*>(o.get())) c.timings = json->timings();
  return c;
}

template <int Dim>
std::string encode_checkpoint(const Checkpoint<Dim>& c) {
  PayloadWriter w;
  w.bytes.assign(kHeaderBytes, '\0');
  w.put_string(c.scene_text);
  put_simulation<Dim>(w, c.simulation);
  put_run(w, c.run);
  put_timings(w, c.timings);
  w.put<std::uint32_t>(kEndMark);

  std::string& b = w.bytes;
  const std::size_t payload = b.size() - kHeaderBytes;
  std::memcpy(b.data(), kMagic, sizeof kMagic);
  write_at<std::uint32_t>(b, 8, kCheckpointFormat);
  write_at<std::uint32_t>(b, 12, kHeaderBytes);
  std::strncpy(b.data() + 16, library_version(), kVersionBytes - 1);
  write_at<std::uint32_t>(b, 32, Dim);
  write_at<std::uint32_t>(b, 36, static_cast<std::uint32_t>(c.threads));
  write_at<std::uint64_t>(b, 40, scene_hash(c.scene_text));
  write_at<std::int64_t>(b, 48, c.simulation.steps);
  write_at<double>(b, 56, c.simulation.time);
  write_at<std::uint64_t>(b, 64, payload);
  write_at<std::uint32_t>(b, 72, crc32(b.data() + kHeaderBytes, payload));
  write_at<std::uint32_t>(b, 76, crc32(b.data(), 76));
  return b;
}

template <int Dim>
std::uint64_t write_checkpoint(const std::filesystem::path& file, const Checkpoint<Dim>& c) {
  const std::string bytes = encode_checkpoint(c);
  const std::filesystem::path temporary = checkpoint_temporary(file);
  auto fail = [&](const char* what) -> std::runtime_error {
    return std::runtime_error("cannot write " + file.string() + ": " + what + ": " + std::strerror(errno));
  };
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw fail("open");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const auto error = fail("write");
      ::close(fd);
      ::unlink(temporary.c_str());
      throw error;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const auto error = fail("flush");
    ::unlink(temporary.c_str());
    throw error;
  }
  if (::rename(temporary.c_str(), file.c_str()) != 0) {
    const auto error = fail("rename");
    ::unlink(temporary.c_str());
    throw error;
  }
  // The rename itself, on disk.
  std::filesystem::path folder = file.parent_path();
  if (folder.empty()) folder = ".";
  if (const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return bytes.size();
}

CheckpointInfo read_checkpoint_info(std::string_view b, const std::string& name) {
  if (b.size() < 12 || std::memcmp(b.data(), kMagic, sizeof kMagic) != 0)
    refuse(name, b.size() < sizeof kMagic ? "not a checkpoint (" + std::to_string(b.size()) + " bytes, no header)"
                                          : "not a checkpoint (its first bytes are not the magic number SMPSCKPT)");
  CheckpointInfo info;
  info.format = read_at<std::uint32_t>(b, 8);
  if (info.format != kCheckpointFormat)
    refuse(name, "checkpoint format version " + std::to_string(info.format) + "; this smps (" + library_version() +
                     ") reads format " + std::to_string(kCheckpointFormat) + " only");
  if (b.size() < kHeaderBytes)
    refuse(name, "truncated: " + std::to_string(b.size()) + " bytes, shorter than the " +
                     std::to_string(kHeaderBytes) + "-byte header");
  if (read_at<std::uint32_t>(b, 12) != kHeaderBytes || read_at<std::uint32_t>(b, 76) != crc32(b.data(), 76))
    refuse(name, "damaged header (its CRC-32 does not match)");
  const char* version = b.data() + 16;
  info.library_version.assign(version, strnlen(version, kVersionBytes));
  info.dimension = static_cast<int>(read_at<std::uint32_t>(b, 32));
  info.threads = static_cast<int>(read_at<std::uint32_t>(b, 36));
  info.scene_hash = read_at<std::uint64_t>(b, 40);
  info.step = static_cast<long>(read_at<std::int64_t>(b, 48));
  info.time = read_at<double>(b, 56);
  info.payload_bytes = read_at<std::uint64_t>(b, 64);
  if (info.library_version != library_version())
    refuse(name, "written by smps " + info.library_version + ", this is smps " + library_version() +
                     "; a checkpoint continues a run exactly only with the version that wrote it");
  const std::uint64_t have = b.size() - kHeaderBytes;
  if (have < info.payload_bytes)
    refuse(name, "truncated: " + std::to_string(b.size()) + " bytes, the header announces " +
                     std::to_string(kHeaderBytes + info.payload_bytes));
  if (have > info.payload_bytes)
    refuse(name, "damaged: " + std::to_string(have - info.payload_bytes) + " bytes past the end its header gives");
  return info;
}

template <int Dim>
Checkpoint<Dim> decode_checkpoint(std::string_view b, const std::string& name) {
  const CheckpointInfo info = read_checkpoint_info(b, name);
  const std::string_view payload = b.substr(kHeaderBytes);
  const std::uint32_t crc = crc32(payload.data(), payload.size());
  if (crc != read_at<std::uint32_t>(b, 72))
    refuse(name, "damaged: the payload's CRC-32 is " + hex(crc, 8) + ", its header says " +
                     hex(read_at<std::uint32_t>(b, 72), 8));
  if (info.dimension != Dim)
    refuse(name, "a " + std::to_string(info.dimension) + "D checkpoint, this run is " + std::to_string(Dim) + "D");
  PayloadReader r(payload, name);
  Checkpoint<Dim> c;
  c.threads = info.threads;
  c.scene_text = r.get_string("the scene");
  if (scene_hash(c.scene_text) != info.scene_hash) r.fail("the scene's hash does not match the header's");
  c.simulation = get_simulation<Dim>(r);
  c.run = get_run(r);
  c.timings = get_timings(r);
  if (r.get<std::uint32_t>("the end mark") != kEndMark || !r.done()) r.fail("it does not end where its fields do");
  if (c.simulation.steps != info.step) r.fail("the step count differs from the header's");
  return c;
}

std::filesystem::path checkpoint_temporary(const std::filesystem::path& file) {
  std::filesystem::path temporary = file;
  temporary += ".tmp";
  return temporary;
}

std::string read_checkpoint_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) refuse(file.string(), std::string("cannot read it: ") + std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) refuse(file.string(), "cannot read it");
  return bytes;
}

template <int Dim>
Checkpoint<Dim> read_checkpoint(const std::filesystem::path& file) {
  return decode_checkpoint<Dim>(read_checkpoint_bytes(file), file.string());
}

template Checkpoint<2> make_checkpoint<2>(const Simulation<2>&, const Run<2>&, const ObserverList<2>*, std::string);
template Checkpoint<3> make_checkpoint<3>(const Simulation<3>&, const Run<3>&, const ObserverList<3>*, std::string);
template std::string encode_checkpoint<2>(const Checkpoint<2>&);
template std::string encode_checkpoint<3>(const Checkpoint<3>&);
template std::uint64_t write_checkpoint<2>(const std::filesystem::path&, const Checkpoint<2>&);
template std::uint64_t write_checkpoint<3>(const std::filesystem::path&, const Checkpoint<3>&);
template Checkpoint<2> decode_checkpoint<2>(std::string_view, const std::string&);
template Checkpoint<3> decode_checkpoint<3>(std::string_view, const std::string&);
template Checkpoint<2> read_checkpoint<2>(const std::filesystem::path&);
template Checkpoint<3> read_checkpoint<3>(const std::filesystem::path&);

}  // namespace smps
