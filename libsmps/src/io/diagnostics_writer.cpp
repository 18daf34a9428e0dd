#include "smps/io/diagnostics_writer.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "text_number.hpp"

namespace smps {

DiagnosticsCsv::DiagnosticsCsv(const std::filesystem::path& file) : path_(file) {
  file_ = std::fopen(file.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
}

DiagnosticsCsv::DiagnosticsCsv(const std::filesystem::path& file, std::size_t columns)
    : path_(file), columns_(columns) {
  file_ = std::fopen(file.c_str(), "a");
  if (!file_) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
}

DiagnosticsCsv::~DiagnosticsCsv() {
  if (file_) std::fclose(file_);
}

void DiagnosticsCsv::write_row(const std::vector<std::string>& names, const std::vector<double>& values) {
  if (values.size() != names.size())
    throw std::logic_error("diagnostics row has " + std::to_string(values.size()) + " values for " +
                           std::to_string(names.size()) + " columns");
  line_.clear();
  if (columns_ == 0) {
    columns_ = names.size();
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i) line_ += ',';
      line_ += names[i];
    }
    line_ += '\n';
  } else if (names.size() != columns_) {
    throw std::logic_error("diagnostics columns changed during the run");
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line_ += ',';
    io_detail::append_number(line_, values[i]);
  }
  line_ += '\n';
  if (std::fputs(line_.c_str(), file_) < 0 || std::fflush(file_) != 0)
    throw std::runtime_error("cannot write " + path_.string() + ": " + std::strerror(errno));
}

template <int Dim>
void DiagnosticsCsvObserver<Dim>::on_output(const Simulation<Dim>&, const OutputEvent& event) {
  if (!event.names || !event.values) return;
  csv_.write_row(*event.names, *event.values);
}

template class DiagnosticsCsvObserver<2>;
template class DiagnosticsCsvObserver<3>;

}  // namespace smps
