#pragma once
// ParaView output: one VTK XML UnstructuredGrid (.vtu) of vertex cells per
// frame, frames/frame_NNNNNN.vtu, and frames.pvd, the time series that
// ParaView opens. Positions are the points; the point data are "velocity"
// (vector, when u or v is asked for), "pressure" (p), "number_density" (n),
// "kind" (0 fluid, 1 wall, 2 dummy), "free_surface" (0/1) and always "id".
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "smps/io/frame_content.hpp"
#include "smps/run/run.hpp"

namespace smps {

enum class VtuEncoding {
  Base64,  // inline binary (base64 of a UInt64 byte count + little-endian data)
  Ascii    // human-readable, about three times larger
};

// Writes single frames; keeps its buffers between frames.
template <int Dim>
class VtuFrameWriter {
 public:
  explicit VtuFrameWriter(FrameContent<Dim> content, VtuEncoding encoding = VtuEncoding::Base64);
  // Writes `file` (through a temporary and a rename, so that a reader never
  // sees half a frame). Returns the number of points written. Throws
  // std::runtime_error when the file cannot be written.
  std::size_t write(const ParticleSet<Dim>& particles, double time, const std::filesystem::path& file);

 private:
  template <class T, class Value>
  void data_array(const char* vtk_type, const char* name, int components, Value value);
  void scalar_array(const ParticleField<Dim>& field, const ParticleSet<Dim>& particles);

  FrameContent<Dim> content_;
  VtuEncoding encoding_;
  std::vector<std::uint32_t> selected_;
  std::vector<unsigned char> raw_;
  std::string text_;
};

// The frames.pvd collection: one DataSet per frame, with its time.
class PvdSeries {
 public:
  void add(double time, std::string relative_file);
  void write(const std::filesystem::path& file) const;
  std::size_t size() const { return entries_.size(); }
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  void keep_first(std::size_t n) { if (n < entries_.size()) entries_.resize(n); }
  // Reads a frames.pvd that write() made; throws std::runtime_error naming
  // the file and line when it is not one.
  static PvdSeries read(const std::filesystem::path& file);

 private:
  std::vector<std::pair<double, std::string>> entries_;
};

// Observer: a .vtu per output event and frames.pvd rewritten after each, so
// that ParaView can open a run that is still going (or that failed).
template <int Dim>
class VtuFrameObserver : public RunObserver<Dim> {
 public:
  VtuFrameObserver(std::filesystem::path out_dir, FrameContent<Dim> content,
                   VtuEncoding encoding = VtuEncoding::Base64);
  // Continues `earlier` (the frames of a run resumed from a checkpoint).
  VtuFrameObserver(std::filesystem::path out_dir, FrameContent<Dim> content, PvdSeries earlier,
                   VtuEncoding encoding = VtuEncoding::Base64);
  void on_output(const Simulation<Dim>& sim, const OutputEvent& event) override;

 private:
  std::filesystem::path out_dir_;
  VtuFrameWriter<Dim> writer_;
  PvdSeries series_;
};

extern template class VtuFrameWriter<2>;
extern template class VtuFrameWriter<3>;
extern template class VtuFrameObserver<2>;
extern template class VtuFrameObserver<3>;

}  // namespace smps
