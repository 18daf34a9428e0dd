#include "smps/io/output_folder.hpp"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "frame_names.hpp"
#include "smps/io/csv_frame_writer.hpp"
#include "smps/io/diagnostics_writer.hpp"
#include "smps/io/run_json.hpp"
#include "smps/io/vtu_writer.hpp"

namespace smps {

namespace {

// Frames of an earlier run in the same folder would otherwise look like part
// of this one.
void remove_old_frames(const std::filesystem::path& frames) {
  if (!std::filesystem::is_directory(frames)) return;
  static const std::regex frame_file(R"(frame_[0-9]+\.(vtu|csv))");
  std::vector<std::filesystem::path> stale;
  for (const auto& entry : std::filesystem::directory_iterator(frames))
    if (entry.is_regular_file() && std::regex_match(entry.path().filename().string(), frame_file))
      stale.push_back(entry.path());
  for (const auto& file : stale) std::filesystem::remove(file);
  std::filesystem::remove(frames / "index.csv");
}

// The byte offset after the header and `rows` rows of a CSV file, and its
// header; throws when it has fewer rows.
struct CsvCut {
  std::uintmax_t offset = 0;
  std::string header;
};
CsvCut csv_cut(const std::filesystem::path& file, long rows, const char* what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  CsvCut cut;
  std::string line;
  long lines = 0;
  while (lines < rows + 1 && std::getline(in, line)) {
    if (in.eof()) break;  // a last line without its newline was cut short
    if (lines == 0) cut.header = line;
    cut.offset += line.size() + 1;
    ++lines;
  }
  if (lines < rows + 1)
    throw std::runtime_error(file.string() + ": has " + std::to_string(lines > 0 ? lines - 1 : 0) + " " + what +
                             ", but the checkpoint was written after " + std::to_string(rows) +
                             "; cannot continue it");
  return cut;
}

std::size_t csv_columns(const std::string& header) {
  return header.empty() ? 0 : static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
}

// Frame files numbered `first` or later (written after the checkpoint).
void remove_frames_from(const std::filesystem::path& frames, long first) {
  if (!std::filesystem::is_directory(frames)) return;
  static const std::regex frame_file(R"(frame_([0-9]+)\.(vtu|csv))");
  std::vector<std::filesystem::path> later;
  std::smatch m;
  for (const auto& entry : std::filesystem::directory_iterator(frames)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && std::regex_match(name, m, frame_file) && std::stol(m[1].str()) >= first)
      later.push_back(entry.path());
  }
  for (const auto& file : later) std::filesystem::remove(file);
}

}  // namespace

template <int Dim>
ObserverList<Dim> make_file_observers(const SceneSetup& setup, const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  remove_old_frames(out_dir / io_detail::kFramesFolder);
  std::filesystem::remove(out_dir / "frames.pvd");

  ObserverList<Dim> observers;
  const FrameContent<Dim> content = FrameContent<Dim>::from(setup.output);
  switch (setup.output.frame_format) {
    case FrameFormat::Vtu:
      observers.push_back(std::make_unique<VtuFrameObserver<Dim>>(out_dir, content));
      break;
    case FrameFormat::Csv:
      observers.push_back(std::make_unique<CsvFrameObserver<Dim>>(out_dir, content));
      break;
    case FrameFormat::None:
      break;
  }
  observers.push_back(std::make_unique<DiagnosticsCsvObserver<Dim>>(out_dir / "diagnostics.csv"));
  observers.push_back(std::make_unique<RunJsonObserver<Dim>>(out_dir / "run.json"));
  return observers;
}

template <int Dim>
ObserverList<Dim> continue_file_observers(const SceneSetup& setup, const std::filesystem::path& out_dir,
                                          const OutputResume& resume) {
  const long n = resume.frames;
  const std::filesystem::path diagnostics = out_dir / "diagnostics.csv";
  const std::filesystem::path frames = out_dir / io_detail::kFramesFolder;
  const std::filesystem::path pvd = out_dir / "frames.pvd", index = frames / "index.csv";
  const bool fresh = !std::filesystem::exists(diagnostics);
  if (fresh) std::filesystem::create_directories(out_dir);

  // Check everything first.
  CsvCut rows, index_rows;
  PvdSeries series;
  if (!fresh) {
    rows = csv_cut(diagnostics, n, "rows");
    if (setup.output.frame_format == FrameFormat::Vtu) {
      if (!std::filesystem::exists(pvd))
        throw std::runtime_error(pvd.string() + ": missing, but diagnostics.csv has rows; cannot continue the frames");
      series = PvdSeries::read(pvd);
      if (static_cast<long>(series.size()) < n)
        throw std::runtime_error(pvd.string() + ": lists " + std::to_string(series.size()) +
                                 " frames, but the checkpoint was written after " + std::to_string(n) +
                                 "; cannot continue it");
      series.keep_first(static_cast<std::size_t>(n));
    } else if (setup.output.frame_format == FrameFormat::Csv) {
      index_rows = csv_cut(index, n, "frames");
    }
  }
  // Then cut what was written after the checkpoint.
  if (!fresh) {
    std::filesystem::resize_file(diagnostics, rows.offset);
    if (setup.output.frame_format == FrameFormat::Vtu) series.write(pvd);
    if (setup.output.frame_format == FrameFormat::Csv) std::filesystem::resize_file(index, index_rows.offset);
  }
  remove_frames_from(frames, n);

  ObserverList<Dim> observers;
  const FrameContent<Dim> content = FrameContent<Dim>::from(setup.output);
  switch (setup.output.frame_format) {
    case FrameFormat::Vtu:
      observers.push_back(std::make_unique<VtuFrameObserver<Dim>>(out_dir, content, std::move(series)));
      break;
    case FrameFormat::Csv:
      observers.push_back(std::make_unique<CsvFrameObserver<Dim>>(out_dir, content, !fresh));
      break;
    case FrameFormat::None:
      break;
  }
  if (fresh)
    observers.push_back(std::make_unique<DiagnosticsCsvObserver<Dim>>(diagnostics));
  else
    observers.push_back(std::make_unique<DiagnosticsCsvObserver<Dim>>(diagnostics, csv_columns(rows.header)));
  observers.push_back(std::make_unique<RunJsonObserver<Dim>>(out_dir / "run.json", resume.timings));
  return observers;
}

template ObserverList<2> make_file_observers<2>(const SceneSetup&, const std::filesystem::path&);
template ObserverList<3> make_file_observers<3>(const SceneSetup&, const std::filesystem::path&);
template ObserverList<2> continue_file_observers<2>(const SceneSetup&, const std::filesystem::path&,
                                                    const OutputResume&);
template ObserverList<3> continue_file_observers<3>(const SceneSetup&, const std::filesystem::path&,
                                                    const OutputResume&);

}  // namespace smps
