// smps-run SCENE [--out DIR] [--set FIELD=VALUE ...] [--threads N] [--quiet]
//          [--checkpoint-every N] [--checkpoint-seconds S] [--no-checkpoints]
//          [--stop-at-step N]
// smps-run --resume DIR [SCENE [--set ...]] [--threads N] ...
//
// Exit codes: 0 the run completed; 1 the run failed (run.json says why);
// 2 bad arguments, a bad scene (the message names file, line and field) or
// a checkpoint that cannot be resumed (it says why); 130 stopped (SIGINT,
// SIGTERM or --stop-at-step; run.json has status "stopped" and the folder a
// checkpoint to resume from).
#include <omp.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <google/protobuf/text_format.h>

#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "smps/io/checkpoint.hpp"
#include "smps/io/output_folder.hpp"
#include "smps/io/progress_printer.hpp"
#include "smps/io/run_json.hpp"
#include "smps/run/removal_note.hpp"
#include "smps/run/run.hpp"
#include "smps/scene/scene_loader.hpp"
#include "smps/step/simulation.hpp"

namespace {

constexpr int kExitCompleted = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

constexpr const char* kUsage =
    "usage: smps-run SCENE [--out DIR] [--set FIELD=VALUE ...] [--threads N] [--quiet]\n"
    "                [--checkpoint-every N] [--checkpoint-seconds S] [--no-checkpoints] [--stop-at-step N]\n"
    "       smps-run --resume DIR [SCENE [--set FIELD=VALUE ...]] [--threads N] [...]\n"
    "\n"
    "Runs the scene (protobuf text, smps.v1.Scene) to output.end_time.\n"
    "  --out DIR          output folder (default: out/<scene name>)\n"
    "  --set FIELD=VALUE  override a scene field by its protobuf path, e.g.\n"
    "                     --set numerics.method=MPS --set output.end_time=0.5\n"
    "  --threads N        OpenMP threads (0 = default)\n"
    "  --quiet            no progress line, warnings and errors only\n"
    "  --checkpoint-every N    write DIR/checkpoint.smps every N steps (0 = not by steps)\n"
    "  --checkpoint-seconds S  and every S seconds of wall time (default 600; 0 = not by time)\n"
    "  --no-checkpoints   none at all, not even on a stop\n"
    "  --stop-at-step N   stop after step N with a checkpoint, as on SIGTERM\n"
    "  --resume DIR       continue the run whose checkpoint is DIR/checkpoint.smps, in DIR,\n"
    "                     bit for bit as if it had not stopped; with SCENE (and --set), the\n"
    "                     scene must be the one the checkpoint was written for\n"
    "Writes DIR/run.json, DIR/diagnostics.csv and frames (DIR/frames.pvd or DIR/frames/*.csv);\n"
    "a checkpoint on SIGINT/SIGTERM and at the intervals asked, removed once the run completes.\n"
    "Exit: 0 completed, 1 run failed, 2 bad arguments, scene or checkpoint, 130 stopped.\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Arguments {
  std::string scene;
  std::optional<std::filesystem::path> out;
  std::vector<std::string> overrides;
  std::optional<int> threads;
  bool quiet = false;
  bool help = false;
  std::optional<std::filesystem::path> resume;
  long checkpoint_every = 0;          // steps; 0 = not by steps
  double checkpoint_seconds = 600.0;  // wall time; 0 = not by time
  bool checkpoints = true;
  long stop_at_step = 0;  // 0 = run to the end
};

long parse_count(const std::string& option, const std::string& text) {
  long n = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec != std::errc() || end != text.data() + text.size() || n < 0)
    throw UsageError(option + ": expected a non-negative integer, got \"" + text + "\"");
  return n;
}

// Accepts "--opt value" and "--opt=value".
Arguments parse_arguments(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::optional<std::string> inline_value;
    if (arg.rfind("--", 0) == 0) {
      if (const auto eq = arg.find('='); eq != std::string::npos) {
        inline_value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
      }
    }
    auto value = [&]() -> std::string {
      if (inline_value) return *inline_value;
      if (i + 1 >= argc) throw UsageError(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "-h" || arg == "--help") {
      a.help = true;
    } else if (arg == "--quiet" || arg == "-q") {
      a.quiet = true;
    } else if (arg == "--out" || arg == "-o") {
      a.out = value();
    } else if (arg == "--set") {
      a.overrides.push_back(value());
    } else if (arg == "--threads") {
      const std::string text = value();
      int n = -1;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
      if (ec != std::errc() || end != text.data() + text.size() || n < 0)
        throw UsageError("--threads: expected a non-negative integer, got \"" + text + "\"");
      a.threads = n;
    } else if (arg == "--resume") {
      a.resume = value();
    } else if (arg == "--checkpoint-every") {
      a.checkpoint_every = parse_count(arg, value());
    } else if (arg == "--checkpoint-seconds") {
      const std::string text = value();
      double s = -1.0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), s);
      if (ec != std::errc() || end != text.data() + text.size() || !(s >= 0.0))
        throw UsageError("--checkpoint-seconds: expected a non-negative number of seconds, got \"" + text + "\"");
      a.checkpoint_seconds = s;
    } else if (arg == "--no-checkpoints") {
      a.checkpoints = false;
    } else if (arg == "--stop-at-step") {
      a.stop_at_step = parse_count(arg, value());
      if (a.stop_at_step == 0) throw UsageError("--stop-at-step: expected a step number of at least 1");
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError("unknown option " + arg);
    } else if (a.scene.empty()) {
      a.scene = arg;
    } else {
      throw UsageError("more than one scene given: " + a.scene + " and " + arg);
    }
  }
  if (!a.help && a.scene.empty() && !a.resume) throw UsageError("no scene file given");
  if (a.resume && a.out && std::filesystem::path(*a.out).lexically_normal() != a.resume->lexically_normal())
    throw UsageError("--out " + a.out->string() + " with --resume " + a.resume->string() +
                     ": a resumed run continues in the folder of its checkpoint");
  if (a.resume && a.scene.empty() && !a.overrides.empty())
    throw UsageError("--set with --resume needs the SCENE it applies to (the checkpoint's own scene is used as run)");
  if (a.stop_at_step > 0 && !a.checkpoints)
    throw UsageError("--stop-at-step with --no-checkpoints would stop without a way to continue");
  return a;
}

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_signal(int) { g_interrupted = 1; }

void log_lines(spdlog::level::level_enum level, const std::string& text) {
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    spdlog::log(level, "{}", text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

// One log line per step that took fluid out of the domain.
template <int Dim>
class RemovalLogger final : public smps::RunObserver<Dim> {
 public:
  void on_step(const smps::Simulation<Dim>& sim, const smps::StepReport& report) override {
    if (!report.removed.empty()) spdlog::warn("{}", smps::removal_note(report, sim.removed_count(), Dim));
  }
};

// A run that never started still leaves a run.json saying why.
void record_failure(const std::filesystem::path& out, const smps::SceneSetup& setup, const std::string& reason) {
  smps::RunRecord record;
  record.status = smps::run_status_name(smps::RunStatus::Failed);
  record.reason = reason;
  record.scene = setup.name;
  record.method = smps::to_string(setup.numerics.method);
  try {
    std::filesystem::create_directories(out);
    smps::write_run_json(out / "run.json", record);
  } catch (const std::exception& e) {
    spdlog::warn("{}", e.what());
  }
}

// The scene as run, as protobuf text: what a checkpoint records and a
// resume compares. A scene without a name gets the one it ran under (its
// file's stem), so that the resumed run keeps it.
std::string scene_text(smps::v1::Scene scene, const smps::SceneSetup& setup) {
  if (!scene.has_name()) scene.set_name(setup.name);
  std::string text;
  google::protobuf::TextFormat::PrintToString(scene, &text);
  return text;
}

std::string hex(std::uint64_t v) {
  char text[24];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

using Clock = std::chrono::steady_clock;

std::filesystem::path partial_checkpoint(const std::filesystem::path& out) {
  return smps::checkpoint_temporary(out / smps::kCheckpointFileName);
}

// When the next checkpoint falls due: at multiples of N steps (so that a
// resumed run checkpoints at the same steps) and every S seconds of wall
// time.
class CheckpointSchedule {
 public:
  explicit CheckpointSchedule(const Arguments& a)
      : every_(a.checkpoints ? a.checkpoint_every : 0), seconds_(a.checkpoints ? a.checkpoint_seconds : 0.0) {}
  bool due(long step) const {
    return (every_ > 0 && step % every_ == 0) ||
           (seconds_ > 0.0 && std::chrono::duration<double>(Clock::now() - last_).count() >= seconds_);
  }
  void written() { last_ = Clock::now(); }

 private:
  long every_;
  double seconds_;
  Clock::time_point last_ = Clock::now();
};

// Writes DIR/checkpoint.smps; a failure is logged and the run goes on (the
// previous checkpoint, if any, stays whole).
template <int Dim>
void save_checkpoint(const std::filesystem::path& out, const smps::Simulation<Dim>& sim, const smps::Run<Dim>& run,
                     const smps::ObserverList<Dim>& observers, const std::string& text) {
  const auto t0 = Clock::now();
  const std::filesystem::path file = out / smps::kCheckpointFileName;
  try {
    const std::uint64_t bytes = smps::write_checkpoint(file, smps::make_checkpoint(sim, run, &observers, text));
    spdlog::info("checkpoint at step {}, t = {} s: {} ({:.2f} MB in {:.0f} ms)", sim.step_count(), sim.time(),
                 file.string(), static_cast<double>(bytes) / 1e6,
                 1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
}

// What the run starts from, read once: the scene (when not resuming) or the
// checkpoint's bytes, whichever decides the dimension.
struct Input {
  std::optional<smps::LoadedScene> scene;
  std::string checkpoint_bytes;
  int dimension = 2;
};

// The run, in the scene's (or the checkpoint's) dimension.
template <int Dim>
int run_in(const Arguments& args, Input input) {
  smps::LoadedScene scene;
  std::optional<smps::Checkpoint<Dim>> checkpoint;
  std::string source = args.scene;
  if (args.resume) {
    const std::filesystem::path file = *args.resume / smps::kCheckpointFileName;
    try {
      checkpoint = smps::decode_checkpoint<Dim>(input.checkpoint_bytes, file.string());
    } catch (const smps::CheckpointError& e) {
      spdlog::error("cannot resume: {}", e.what());
      return kExitBadInput;
    }
    input.checkpoint_bytes.clear();
    if (args.stop_at_step > 0 && args.stop_at_step <= checkpoint->simulation.steps) {
      spdlog::error("--stop-at-step {}: {} is at step {} already", args.stop_at_step, file.string(),
                    checkpoint->simulation.steps);
      return kExitBadInput;
    }
    if (args.scene.empty()) source = file.string();
  }
  try {
    if (input.scene) {
      scene = std::move(*input.scene);
    } else if (args.scene.empty()) {
      scene.message = smps::parse_scene_text(checkpoint->scene_text, source);
      scene.setup = smps::to_setup(scene.message, source);
    } else {
      scene = smps::load_scene(args.scene, args.overrides);
    }
  } catch (const smps::SceneError& e) {
    log_lines(spdlog::level::err, e.what());
    return kExitBadInput;
  }
  smps::SceneSetup& setup = scene.setup;
  const std::string text = scene_text(scene.message, setup);
  if (checkpoint && !args.scene.empty() && smps::scene_hash(text) != smps::scene_hash(checkpoint->scene_text)) {
    spdlog::error("cannot resume: {}/{} was written for another scene (hash {}) than {}{} (hash {}); leave out the "
                  "scene to resume with the checkpoint's own",
                  args.resume->string(), smps::kCheckpointFileName, hex(smps::scene_hash(checkpoint->scene_text)),
                  args.scene, args.overrides.empty() ? "" : " with its --set", hex(smps::scene_hash(text)));
    return kExitBadInput;
  }
  if (args.threads) setup.numerics.threads = *args.threads;
  if (setup.numerics.threads > 0) omp_set_num_threads(setup.numerics.threads);
  const std::filesystem::path out =
      args.resume ? *args.resume : args.out ? *args.out : std::filesystem::path("out") / setup.name;

  if (checkpoint) {
    std::error_code ignored;
    if (std::filesystem::remove(partial_checkpoint(out), ignored))
      spdlog::info("removed {}, a checkpoint the stopped run did not finish writing", partial_checkpoint(out).string());
  }
  spdlog::info("scene {} ({}), method {}, l0 = {} m, end time {} s", setup.name, source,
               smps::to_string(setup.numerics.method), setup.spacing, setup.output.end_time);
  if (checkpoint && checkpoint->threads != omp_get_max_threads())
    spdlog::warn("the checkpoint was written with {} OpenMP threads, this run has {}: it continues to round-off, "
                 "not bit for bit (--threads {} would)",
                 checkpoint->threads, omp_get_max_threads(), checkpoint->threads);

  std::optional<smps::Simulation<Dim>> sim;
  try {
    if (checkpoint)
      sim.emplace(setup, std::move(checkpoint->simulation));
    else
      sim.emplace(setup);
  } catch (const std::invalid_argument& e) {
    // The setup passed validation but describes something the solver cannot build.
    spdlog::error("{}: {}", source, e.what());
    if (!checkpoint) record_failure(out, setup, e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    spdlog::error("{}: cannot start the run: {}", source, e.what());
    if (!checkpoint) record_failure(out, setup, e.what());
    return kExitFailed;
  }
  const auto& ps = sim->particles();
  spdlog::info("{} fluid, {} wall, {} dummy particles; output in {}", ps.count(smps::ParticleKind::Fluid),
               ps.count(smps::ParticleKind::Wall), ps.count(smps::ParticleKind::Dummy), out.string());
  if (checkpoint)
    spdlog::info("resuming at step {}, t = {} s, after {} outputs", sim->step_count(), sim->time(),
                 checkpoint->run.summary.frames);

  smps::ObserverList<Dim> observers;
  try {
    if (checkpoint)
      observers = smps::continue_file_observers<Dim>(setup, out, {checkpoint->run.summary.frames, checkpoint->timings});
    else
      observers = smps::make_file_observers<Dim>(setup, out);
  } catch (const std::exception& e) {
    spdlog::error("cannot {} the output folder {}: {}", checkpoint ? "continue" : "prepare", out.string(), e.what());
    return kExitBadInput;
  }
  observers.push_back(std::make_unique<RemovalLogger<Dim>>());
  if (!args.quiet) {
    smps::ProgressOptions progress;
    progress.rewrite_line = isatty(fileno(stderr)) != 0;
    if (!progress.rewrite_line) progress.min_interval_seconds = 10.0;  // a log file wants few lines
    observers.push_back(std::make_unique<smps::ProgressPrinter<Dim>>(progress));
  }

  std::optional<smps::Run<Dim>> run;
  if (checkpoint)
    run.emplace(*sim, checkpoint->run);
  else
    run.emplace(*sim);
  for (auto& o : observers) run->add_observer(o.get());
  checkpoint.reset();
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  CheckpointSchedule schedule(args);
  const auto save = [&] {
    save_checkpoint(out, *sim, *run, observers, text);
    schedule.written();
  };
  try {
    bool stop_here = false;
    while (!g_interrupted && run->advance()) {
      if (args.stop_at_step > 0 && sim->step_count() >= args.stop_at_step) {
        stop_here = true;
        break;
      }
      if (schedule.due(sim->step_count())) save();
    }
    if (g_interrupted || stop_here) {
      if (args.checkpoints) save();
      run->stop(g_interrupted ? "interrupted by a signal"
                              : "stopped after step " + std::to_string(sim->step_count()) + " (--stop-at-step)");
    }
  } catch (const std::exception& e) {
    // An observer failed (a full disk, say); the numerics did not.
    spdlog::error("run aborted: {}", e.what());
    smps::RunSummary summary = run->summary();
    summary.status = smps::RunStatus::Failed;
    summary.reason = e.what();
    summary.steps = sim->step_count();
    summary.sim_time = sim->time();
    try {
      smps::write_run_json(out / "run.json", smps::make_run_record(setup, summary));
    } catch (const std::exception& again) {
      spdlog::warn("{}", again.what());
    }
    return kExitFailed;
  }

  const smps::RunSummary& s = run->summary();
  switch (s.status) {
    case smps::RunStatus::Completed: {
      // Nothing is left to resume.
      std::error_code ignored;
      std::filesystem::remove(out / smps::kCheckpointFileName, ignored);
      std::filesystem::remove(partial_checkpoint(out), ignored);
      spdlog::info("completed: {} steps to t = {} s in {:.2f} s ({:.3g} s per particle-step, PPE {:.0f}%)", s.steps,
                   s.sim_time, s.wall_seconds, s.seconds_per_particle_step(),
                   s.wall_seconds > 0 ? 100.0 * s.ppe_seconds / s.wall_seconds : 0.0);
      if (s.removed > 0)
        spdlog::info("{} of {} fluid particles left the domain and were removed", s.removed, s.fluid);
      return kExitCompleted;
    }
    case smps::RunStatus::Stopped:
      spdlog::warn("stopped at step {}, t = {} s: {}{}", s.steps, s.sim_time, s.reason,
                   args.checkpoints ? "; continue with smps-run --resume " + out.string() : std::string());
      return kExitInterrupted;
    case smps::RunStatus::Failed:
    case smps::RunStatus::Running:
      break;
  }
  spdlog::error("failed at step {}, t = {} s: {}", s.steps, s.sim_time, s.reason);
  return kExitFailed;
}

// Reads the scene or the checkpoint once and runs in its dimension: the
// checkpoint's when resuming (a scene given with --resume must match it),
// else the scene's.
int run_scene(const Arguments& args) {
  Input input;
  if (args.resume) {
    const std::filesystem::path file = *args.resume / smps::kCheckpointFileName;
    try {
      input.checkpoint_bytes = smps::read_checkpoint_bytes(file);
      input.dimension = smps::read_checkpoint_info(input.checkpoint_bytes, file.string()).dimension;
    } catch (const smps::CheckpointError& e) {
      spdlog::error("cannot resume: {}", e.what());
      return kExitBadInput;
    }
  } else {
    try {
      input.scene = smps::load_scene(args.scene, args.overrides);
    } catch (const smps::SceneError& e) {
      log_lines(spdlog::level::err, e.what());
      return kExitBadInput;
    }
    input.dimension = input.scene->setup.dimension;
  }
  return input.dimension == 3 ? run_in<3>(args, std::move(input)) : run_in<2>(args, std::move(input));
}

}  // namespace

int main(int argc, char** argv) {
  // Messages and the progress line go to stderr; stdout stays free for --help.
  spdlog::set_default_logger(spdlog::stderr_color_mt("smps-run"));
  spdlog::set_pattern("smps-run: %^%l%$: %v");
  Arguments args;
  try {
    args = parse_arguments(argc, argv);
  } catch (const UsageError& e) {
    spdlog::error("{}", e.what());
    std::fputs(kUsage, stderr);
    return kExitBadInput;
  }
  if (args.help) {
    std::fputs(kUsage, stdout);
    return kExitCompleted;
  }
  if (args.quiet) spdlog::set_level(spdlog::level::warn);
  try {
    return run_scene(args);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kExitFailed;
  }
}
