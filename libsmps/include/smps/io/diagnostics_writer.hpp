#pragma once
// diagnostics.csv: the header is Diagnostics::names(), then one row per
// output event, every value with enough digits to read back exactly.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "smps/run/run.hpp"

namespace smps {

// Writes the CSV itself, independent of a run (tests, other tools).
class DiagnosticsCsv {
 public:
  explicit DiagnosticsCsv(const std::filesystem::path& file);  // truncates; throws std::runtime_error
  // Appends to `file`, which already has its header of `columns` names (a
  // resumed run); throws std::runtime_error.
  DiagnosticsCsv(const std::filesystem::path& file, std::size_t columns);
  ~DiagnosticsCsv();
  DiagnosticsCsv(const DiagnosticsCsv&) = delete;
  DiagnosticsCsv& operator=(const DiagnosticsCsv&) = delete;
  // The first call writes the header; each row is flushed so that a run
  // that dies leaves every row written so far.
  void write_row(const std::vector<std::string>& names, const std::vector<double>& values);

 private:
  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
  std::size_t columns_ = 0;
  std::string line_;
};

template <int Dim>
class DiagnosticsCsvObserver : public RunObserver<Dim> {
 public:
  explicit DiagnosticsCsvObserver(const std::filesystem::path& file) : csv_(file) {}
  // Appends rows after a header of `columns` names already in `file`.
  DiagnosticsCsvObserver(const std::filesystem::path& file, std::size_t columns) : csv_(file, columns) {}
  void on_output(const Simulation<Dim>& sim, const OutputEvent& event) override;

 private:
  DiagnosticsCsv csv_;
};

extern template class DiagnosticsCsvObserver<2>;
extern template class DiagnosticsCsvObserver<3>;

}  // namespace smps
