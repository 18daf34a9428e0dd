#include "smps/io/vtu_writer.hpp"

#include <bit>
#include <charconv>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <type_traits>

#include "atomic_file.hpp"
#include "base64.hpp"
#include "frame_names.hpp"
#include "text_number.hpp"

namespace smps {

using io_detail::append_integer;
using io_detail::append_number;

namespace {

constexpr const char* kByteOrder = std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

void append_xml_attribute_value(std::string& out, const std::string& value) {
  for (char c : value) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
}

}  // namespace

template <int Dim>
VtuFrameWriter<Dim>::VtuFrameWriter(FrameContent<Dim> content, VtuEncoding encoding)
    : content_(content), encoding_(encoding) {}

template <int Dim>
template <class T, class Value>
void VtuFrameWriter<Dim>::data_array(const char* vtk_type, const char* name, int components, Value value) {
  const std::size_t n = selected_.size();
  text_ += "        <DataArray type=\"";
  text_ += vtk_type;
  text_ += '"';
  if (name) {
    text_ += " Name=\"";
    text_ += name;
    text_ += '"';
  }
  if (components > 1) {
    text_ += " NumberOfComponents=\"";
    append_integer(text_, components);
    text_ += '"';
  }
  text_ += encoding_ == VtuEncoding::Base64 ? " format=\"binary\">\n          " : " format=\"ascii\">\n";

  if (encoding_ == VtuEncoding::Base64) {
    // Uncompressed inline binary: one base64 stream of the byte count
    // (header_type UInt64) followed by the values.
    const std::uint64_t bytes = n * static_cast<std::size_t>(components) * sizeof(T);
    raw_.resize(sizeof bytes + bytes);
    std::memcpy(raw_.data(), &bytes, sizeof bytes);
    unsigned char* at = raw_.data() + sizeof bytes;
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < components; ++c) {
        const T v = static_cast<T>(value(i, c));
        std::memcpy(at, &v, sizeof v);
        at += sizeof v;
      }
    io_detail::append_base64(text_, raw_.data(), raw_.size());
    text_ += '\n';
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      text_ += "          ";
      for (int c = 0; c < components; ++c) {
        if (c) text_ += ' ';
        if constexpr (std::is_floating_point_v<T>) append_number(text_, value(i, c));
        else append_integer(text_, static_cast<long long>(value(i, c)));
      }
      text_ += '\n';
    }
  }
  text_ += "        </DataArray>\n";
}

template <int Dim>
void VtuFrameWriter<Dim>::scalar_array(const ParticleField<Dim>& f, const ParticleSet<Dim>& ps) {
  const std::string name(f.vtu_array);
  const std::string type(f.vtu_type);
  const auto& sel = selected_;
  auto value = [&](std::size_t i, int) { return f.value(ps, sel[i]); };
  if (type == "UInt8")
    data_array<std::uint8_t>("UInt8", name.c_str(), 1, value);
  else if (type == "Int16")
    data_array<std::int16_t>("Int16", name.c_str(), 1, value);
  else if (type == "UInt32")
    data_array<std::uint32_t>("UInt32", name.c_str(), 1, value);
  else
    data_array<double>("Float64", name.c_str(), 1, value);
}

template <int Dim>
std::size_t VtuFrameWriter<Dim>::write(const ParticleSet<Dim>& ps, double time, const std::filesystem::path& file) {
  select_frame_particles(ps, content_.include_walls, selected_);
  const std::size_t n = selected_.size();
  const auto& sel = selected_;
  text_.clear();

  text_ += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
  text_ += kByteOrder;
  text_ += "\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <FieldData>\n";
  text_ += "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">";
  append_number(text_, time);
  text_ += "</DataArray>\n    </FieldData>\n    <Piece NumberOfPoints=\"";
  append_integer(text_, n);
  text_ += "\" NumberOfCells=\"";
  append_integer(text_, n);
  text_ += "\">\n";

  bool velocity = false;
  for (const ParticleField<Dim>* f : content_.fields) velocity |= f->vtu_array == "velocity";
  text_ += "      <PointData";
  if (content_.has("p")) text_ += " Scalars=\"pressure\"";
  if (velocity) text_ += " Vectors=\"velocity\"";
  text_ += ">\n";
  if (velocity)
    data_array<double>("Float64", "velocity", 3, [&](std::size_t i, int c) {
      return c < Dim ? ps.velocity[sel[i]][c] : 0.0;
    });
  // Scalars in table order; the id always, so that ParaView can follow a
  // particle across frames.
  for (const ParticleField<Dim>* f : content_.fields)
    if (f->vtu_array != "velocity" && f->vtu_array != "Points" && f->name != "id") scalar_array(*f, ps);
  scalar_array(*find_particle_field<Dim>("id"), ps);
  text_ += "      </PointData>\n      <Points>\n";
  data_array<double>("Float64", "Points", 3, [&](std::size_t i, int c) {
    return c < Dim ? ps.position[sel[i]][c] : 0.0;
  });
  text_ += "      </Points>\n      <Cells>\n";
  // One vertex cell per particle, so that ParaView draws the points.
  data_array<std::int64_t>("Int64", "connectivity", 1, [](std::size_t i, int) { return std::int64_t(i); });
  data_array<std::int64_t>("Int64", "offsets", 1, [](std::size_t i, int) { return std::int64_t(i + 1); });
  data_array<std::uint8_t>("UInt8", "types", 1, [](std::size_t, int) { return std::uint8_t{1}; });  // VTK_VERTEX
  text_ += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";

  io_detail::write_file_atomically(file, text_);
  return n;
}

void PvdSeries::add(double time, std::string relative_file) { entries_.emplace_back(time, std::move(relative_file)); }

void PvdSeries::write(const std::filesystem::path& file) const {
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"";
  text += kByteOrder;
  text += "\">\n  <Collection>\n";
  for (const auto& [time, name] : entries_) {
    text += "    <DataSet timestep=\"";
    append_number(text, time);
    text += "\" group=\"\" part=\"0\" file=\"";
    append_xml_attribute_value(text, name);
    text += "\"/>\n";
  }
  text += "  </Collection>\n</VTKFile>\n";
  io_detail::write_file_atomically(file, text);
}

PvdSeries PvdSeries::read(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  // One DataSet element a line, as write() puts them.
  auto attribute = [](const std::string& line, const std::string& name, std::string& value) {
    const std::string key = " " + name + "=\"";
    const std::size_t start = line.find(key);
    if (start == std::string::npos) return false;
    const std::size_t from = start + key.size(), to = line.find('"', from);
    if (to == std::string::npos) return false;
    value.clear();
    for (std::size_t i = from; i < to; ++i) {
      static const std::pair<const char*, char> entities[] = {{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}};
      bool replaced = false;
      for (const auto& [text, c] : entities)
        if (line.compare(i, std::strlen(text), text) == 0) {
          value += c;
          i += std::strlen(text) - 1;
          replaced = true;
          break;
        }
      if (!replaced) value += line[i];
    }
    return true;
  };
  PvdSeries series;
  std::string line, time_text, name;
  for (long number = 1; std::getline(in, line); ++number) {
    if (line.find("<DataSet") == std::string::npos) continue;
    double time = 0.0;
    if (!attribute(line, "timestep", time_text) || !attribute(line, "file", name) ||
        std::from_chars(time_text.data(), time_text.data() + time_text.size(), time).ec != std::errc())
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": not a DataSet with a timestep and a file");
    series.add(time, name);
  }
  return series;
}

template <int Dim>
VtuFrameObserver<Dim>::VtuFrameObserver(std::filesystem::path out_dir, FrameContent<Dim> content, VtuEncoding encoding)
    : out_dir_(std::move(out_dir)), writer_(content, encoding) {
  std::filesystem::create_directories(out_dir_ / io_detail::kFramesFolder);
}

template <int Dim>
VtuFrameObserver<Dim>::VtuFrameObserver(std::filesystem::path out_dir, FrameContent<Dim> content, PvdSeries earlier,
                                        VtuEncoding encoding)
    : VtuFrameObserver(std::move(out_dir), std::move(content), encoding) {
  series_ = std::move(earlier);
}

template <int Dim>
void VtuFrameObserver<Dim>::on_output(const Simulation<Dim>& sim, const OutputEvent& event) {
  const std::string relative =
      std::string(io_detail::kFramesFolder) + "/" + io_detail::frame_file_name(event.frame, "vtu");
  writer_.write(sim.particles(), event.time, out_dir_ / relative);
  series_.add(event.time, relative);
  series_.write(out_dir_ / "frames.pvd");
}

template class VtuFrameWriter<2>;
template class VtuFrameWriter<3>;
template class VtuFrameObserver<2>;
template class VtuFrameObserver<3>;

}  // namespace smps
