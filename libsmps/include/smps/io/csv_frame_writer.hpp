#pragma once
// Plain-text frames: frames/frame_NNNNNN.csv with the columns asked for,
// in the order of the particle field table (x, y, u, v, p, n,
// kind, free_surface by default; group and id on request) (kind 0 fluid, 1 wall,
// 2 dummy), and frames/index.csv listing frame,step,time.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "smps/io/frame_content.hpp"
#include "smps/run/run.hpp"

namespace smps {

template <int Dim>
class CsvFrameWriter {
 public:
  explicit CsvFrameWriter(FrameContent<Dim> content);
  // Returns the number of rows written; throws std::runtime_error when the
  // file cannot be written.
  std::size_t write(const ParticleSet<Dim>& particles, const std::filesystem::path& file);
  // The header line, without the newline.
  std::string header() const;

 private:
  FrameContent<Dim> content_;
  std::vector<std::uint32_t> selected_;
  std::string text_;
};

template <int Dim>
class CsvFrameObserver : public RunObserver<Dim> {
 public:
  // append_index: frames/index.csv holds the frames of a run resumed from a
  // checkpoint, with its header; new rows go after them.
  CsvFrameObserver(std::filesystem::path out_dir, FrameContent<Dim> content, bool append_index = false);
  ~CsvFrameObserver() override;
  CsvFrameObserver(const CsvFrameObserver&) = delete;
  CsvFrameObserver& operator=(const CsvFrameObserver&) = delete;
  void on_output(const Simulation<Dim>& sim, const OutputEvent& event) override;

 private:
  std::filesystem::path out_dir_;
  CsvFrameWriter<Dim> writer_;
  std::FILE* index_ = nullptr;
};

extern template class CsvFrameWriter<2>;
extern template class CsvFrameWriter<3>;
extern template class CsvFrameObserver<2>;
extern template class CsvFrameObserver<3>;

}  // namespace smps
