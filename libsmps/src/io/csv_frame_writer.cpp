#include "smps/io/csv_frame_writer.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "atomic_file.hpp"
#include "frame_names.hpp"
#include "text_number.hpp"

namespace smps {

using io_detail::append_integer;
using io_detail::append_number;

template <int Dim>
CsvFrameWriter<Dim>::CsvFrameWriter(FrameContent<Dim> content) : content_(content) {}

template <int Dim>
std::string CsvFrameWriter<Dim>::header() const {
  std::string line;
  for (const ParticleField<Dim>* f : content_.fields) {
    if (!line.empty()) line += ',';
    line += f->name;
  }
  return line;
}

template <int Dim>
std::size_t CsvFrameWriter<Dim>::write(const ParticleSet<Dim>& ps, const std::filesystem::path& file) {
  select_frame_particles(ps, content_.include_walls, selected_);
  text_.clear();
  text_ += header();
  text_ += '\n';
  for (const std::uint32_t i : selected_) {
    bool first = true;
    for (const ParticleField<Dim>* f : content_.fields) {
      if (!first) text_ += ',';
      first = false;
      const double v = f->value(ps, i);
      if (f->type == FieldType::Integer)
        append_integer(text_, static_cast<long long>(v));
      else
        append_number(text_, v);
    }
    text_ += '\n';
  }
  io_detail::write_file_atomically(file, text_);
  return selected_.size();
}

template <int Dim>
CsvFrameObserver<Dim>::CsvFrameObserver(std::filesystem::path out_dir, FrameContent<Dim> content, bool append_index)
    : out_dir_(std::move(out_dir)), writer_(content) {
  const std::filesystem::path frames = out_dir_ / io_detail::kFramesFolder;
  std::filesystem::create_directories(frames);
  const std::filesystem::path index = frames / "index.csv";
  index_ = std::fopen(index.c_str(), append_index ? "a" : "w");
  if (!index_) throw std::runtime_error("cannot write " + index.string() + ": " + std::strerror(errno));
  if (!append_index) std::fputs("frame,step,time\n", index_);
  std::fflush(index_);
}

template <int Dim>
CsvFrameObserver<Dim>::~CsvFrameObserver() {
  if (index_) std::fclose(index_);
}

template <int Dim>
void CsvFrameObserver<Dim>::on_output(const Simulation<Dim>& sim, const OutputEvent& event) {
  writer_.write(sim.particles(), out_dir_ / io_detail::kFramesFolder / io_detail::frame_file_name(event.frame, "csv"));
  std::string row;
  append_integer(row, event.frame);
  row += ',';
  append_integer(row, event.step);
  row += ',';
  append_number(row, event.time);
  row += '\n';
  if (std::fputs(row.c_str(), index_) < 0 || std::fflush(index_) != 0)
    throw std::runtime_error("cannot write " + (out_dir_ / io_detail::kFramesFolder / "index.csv").string() + ": " +
                             std::strerror(errno));
}

template class CsvFrameWriter<2>;
template class CsvFrameWriter<3>;
template class CsvFrameObserver<2>;
template class CsvFrameObserver<3>;

}  // namespace smps
