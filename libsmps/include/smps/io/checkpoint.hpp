#pragma once
// Checkpoints: a run's state between steps in one file, from which
// `smps-run --resume` and the service's RestoreCheckpoint continue it bit for
// bit (with the same library version and number of OpenMP threads).
//
// A checkpoint holds the scene as run (protobuf text; the service's
// parameter changes included), the SimulationState (particles, clock,
// removal counts, wall velocities, the neighbour list's history), Run's
// state (next output, summary) and run.json's timings. The file:
//
//   offset size
//        0    8  magic "SMPSCKPT"
//        8    4  format version (kCheckpointFormat)
//       12    4  header size (80)
//       16   16  library version that wrote it, NUL-padded ("0.1.0")
//       32    4  dimension (2 or 3)
//       36    4  OpenMP threads of the run that wrote it
//       40    8  scene hash: FNV-1a 64 of the scene text
//       48    8  step
//       56    8  time (s, IEEE double)
//       64    8  payload size
//       72    4  CRC-32 (IEEE 802.3) of the payload
//       76    4  CRC-32 of bytes 0 to 75
//       80       payload (checkpoint.cpp writes and reads it field by field)
//
// all little-endian. A reader refuses, naming the file and the reason: a file
// that is not a checkpoint (magic), another format version or library
// version, a damaged header (its CRC), a file shorter or longer than its
// header says (truncated), a payload whose CRC does not match (a flipped
// bit), a payload that does not parse, another dimension, or a scene whose
// hash differs from the one expected.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "smps/io/output_folder.hpp"
#include "smps/io/run_json.hpp"
#include "smps/run/run.hpp"
#include "smps/step/simulation_state.hpp"

namespace smps {

inline constexpr std::uint32_t kCheckpointFormat = 1;
// The file's name in an output folder.
inline constexpr const char* kCheckpointFileName = "checkpoint.smps";

template <int Dim>
struct Checkpoint {
  std::string scene_text;  // the scene as run, protobuf text (smps.v1.Scene)
  int threads = 0;         // OpenMP threads of the run that wrote it
  SimulationState<Dim> simulation;
  RunState run;
  RunTimings timings;  // run.json's, so that a resumed run's covers the whole run
};

// The header, read without the payload.
struct CheckpointInfo {
  std::uint32_t format = 0;
  std::string library_version;
  int dimension = 0;
  int threads = 0;
  std::uint64_t scene_hash = 0;
  long step = 0;
  double time = 0.0;
  std::uint64_t payload_bytes = 0;
};

// Every refusal of a checkpoint: the message starts with the file's name.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The version of the library, as checkpoints record it ("0.1.0").
const char* library_version();
// FNV-1a, 64 bits: identifies a scene text (not a security measure).
std::uint64_t scene_hash(std::string_view scene_text);
// CRC-32 (IEEE 802.3, reflected, as zlib's crc32), continuing from `crc`.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

// The checkpoint of `run` between steps. `files`: the run's file observers
// (make_file_observers), whose run.json timings it carries; may be null.
template <int Dim>
Checkpoint<Dim> make_checkpoint(const Simulation<Dim>& sim, const Run<Dim>& run, const ObserverList<Dim>* files,
                                std::string scene_text);

// The file's bytes.
template <int Dim>
std::string encode_checkpoint(const Checkpoint<Dim>& checkpoint);
// Writes `file` through a temporary beside it, flushed to disk, and a
// rename, so that the previous checkpoint stays whole until the new one is.
// Returns the bytes written. Throws std::runtime_error naming the file.
template <int Dim>
std::uint64_t write_checkpoint(const std::filesystem::path& file, const Checkpoint<Dim>& checkpoint);
// The temporary write_checkpoint writes `file` through: a run killed while
// writing leaves it behind (and `file`, the previous checkpoint, whole).
std::filesystem::path checkpoint_temporary(const std::filesystem::path& file);

// Checks and reads the header only. `name` names the bytes in errors.
CheckpointInfo read_checkpoint_info(std::string_view bytes, const std::string& name);
// Checks everything (see the top of this file) and decodes. Throws
// CheckpointError.
template <int Dim>
Checkpoint<Dim> decode_checkpoint(std::string_view bytes, const std::string& name);
// Reads `file` whole and decodes it. Throws CheckpointError.
std::string read_checkpoint_bytes(const std::filesystem::path& file);
template <int Dim>
Checkpoint<Dim> read_checkpoint(const std::filesystem::path& file);

extern template Checkpoint<2> make_checkpoint<2>(const Simulation<2>&, const Run<2>&, const ObserverList<2>*,
                                                 std::string);
extern template Checkpoint<3> make_checkpoint<3>(const Simulation<3>&, const Run<3>&, const ObserverList<3>*,
                                                 std::string);
extern template std::string encode_checkpoint<2>(const Checkpoint<2>&);
extern template std::string encode_checkpoint<3>(const Checkpoint<3>&);
extern template std::uint64_t write_checkpoint<2>(const std::filesystem::path&, const Checkpoint<2>&);
extern template std::uint64_t write_checkpoint<3>(const std::filesystem::path&, const Checkpoint<3>&);
extern template Checkpoint<2> decode_checkpoint<2>(std::string_view, const std::string&);
extern template Checkpoint<3> decode_checkpoint<3>(std::string_view, const std::string&);
extern template Checkpoint<2> read_checkpoint<2>(const std::filesystem::path&);
extern template Checkpoint<3> read_checkpoint<3>(const std::filesystem::path&);

}  // namespace smps
