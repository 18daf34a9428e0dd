#pragma once
// The file observers a scene asks for, writing into one output folder:
// frames (VTU + frames.pvd, or CSV + frames/index.csv, or none),
// diagnostics.csv and run.json.
#include <filesystem>
#include <memory>
#include <vector>

#include "smps/io/run_json.hpp"
#include "smps/run/run.hpp"

namespace smps {

template <int Dim>
using ObserverList = std::vector<std::unique_ptr<RunObserver<Dim>>>;

// Creates `out_dir` (and frames/ when frames are written) and removes frame
// files a previous run left there, so that the folder describes one run.
// Throws std::filesystem::filesystem_error or std::runtime_error.
template <int Dim>
ObserverList<Dim> make_file_observers(const SceneSetup& setup, const std::filesystem::path& out_dir);

extern template ObserverList<2> make_file_observers<2>(const SceneSetup&, const std::filesystem::path&);
extern template ObserverList<3> make_file_observers<3>(const SceneSetup&, const std::filesystem::path&);

// Where a run resumed from a checkpoint picks up its output folder.
struct OutputResume {
  long frames = 0;     // output events before the checkpoint (frames, diagnostics rows)
  RunTimings timings;  // run.json's sums so far
};

// The same observers for a run resumed from a checkpoint: the first
// `resume.frames` output events of the earlier run (frame files, the
// frames.pvd or frames/index.csv entries, diagnostics.csv rows) are kept,
// what it wrote after the checkpoint is removed, and the new outputs go on
// after them. A folder without diagnostics.csv starts afresh (frames still
// numbered from resume.frames). Every file is checked before any is
// changed: throws std::runtime_error naming the file that cannot be
// continued (fewer rows or frames than the checkpoint has outputs, another
// header), and then has changed nothing.
template <int Dim>
ObserverList<Dim> continue_file_observers(const SceneSetup& setup, const std::filesystem::path& out_dir,
                                          const OutputResume& resume);

extern template ObserverList<2> continue_file_observers<2>(const SceneSetup&, const std::filesystem::path&,
                                                           const OutputResume&);
extern template ObserverList<3> continue_file_observers<3>(const SceneSetup&, const std::filesystem::path&,
                                                           const OutputResume&);

}  // namespace smps
