#pragma once
// One run inside the service: the simulation, its Run, the observers that
// record it to files and put it on the bus, and the run's state (running,
// paused, waiting for a step, stepping toward a Step's target, over). Everything here is called from the run
// thread only; errors a client can cause are thrown as CommandError.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bus_observer.hpp"
#include "command_error.hpp"
#include "publish_settings.hpp"
#include "publisher.hpp"
#include "smps/io/checkpoint.hpp"
#include "smps/io/output_folder.hpp"
#include "smps/run/run.hpp"
#include "smps/scene/scene_loader.hpp"
#include "smps/step/simulation.hpp"
#include "step_tracker.hpp"

namespace smps::service {

// The service runs 2D scenes (validate() refuses dimension 3 for now); the
// library itself is instantiated for 2 and 3.
inline constexpr int kDim = 2;

struct RunRequest {
  std::string run_id;
  LoadedScene scene;
  bool lockstep = false;
  PublishSettings publish;
  std::optional<std::filesystem::path> record_dir;
  // A run restored from a checkpoint continues from it (its scene is
  // `scene`, read from the checkpoint).
  std::optional<Checkpoint<kDim>> checkpoint;
};

// The scene as a checkpoint records it: protobuf text, named as it runs.
std::string checkpoint_scene_text(v1::Scene scene, const SceneSetup& setup);

class RunSession {
 public:
  // Builds the particles (may take a while for a large scene). Throws
  // CommandError for a scene the library refuses.
  RunSession(RunRequest request, Publisher& publisher);
  ~RunSession();

  // Creates the record folder's writers, if the request has one. Throws
  // CommandError when the folder cannot be made.
  void open_recording();
  // Emits the start and frame 0 (the initial state) without stepping.
  void begin();

  const std::string& run_id() const { return request_.run_id; }
  const SceneSetup& setup() const { return request_.scene.setup; }
  const Simulation<kDim>& simulation() const { return *sim_; }
  bool lockstep() const { return request_.lockstep; }
  const std::optional<std::filesystem::path>& record_dir() const { return request_.record_dir; }
  v1::State state() const { return state_; }
  const std::string& reason() const { return reason_; }
  // Running, paused, stepping or waiting for a step (not over).
  bool active() const;
  // The run thread should keep stepping on its own.
  bool free_running() const { return state_ == v1::RUNNING; }
  const StepTracker<kDim>& tracker() const { return tracker_; }
  // Particle counts by kind, steps and timing so far.
  const RunSummary& summary() const { return run_->summary(); }

  // One step of a free run.
  void advance();
  // Lockstep or paused: takes the target of a Step command (state STEPPING);
  // the run thread then calls continue_step between commands. Throws
  // CommandError for a bad target or a run in the wrong state.
  void begin_step(const v1::Step& step);
  // Advances toward the target until it is reached, the run ends, or
  // `stop_early` (asked before each step) says so. True once the step is
  // over; then step_outcome() says how it ended.
  bool continue_step(const Run<kDim>::Cancel& stop_early);
  // Ends the step in progress where it is (Cancel, Stop, a replacement,
  // shutdown); the state returns to what it was before, if the run goes on.
  void end_step();
  // How the last step that is over ended: OK, RUN_FAILED or CANCELLED (the
  // run was stopped meanwhile), with what to say.
  struct StepOutcome {
    v1::ErrorCode code = v1::OK;
    std::string message;
  };
  StepOutcome step_outcome() const;
  void pause();
  void resume();
  void stop(const std::string& reason);
  void set_parameters(const v1::SetParameters& parameters);
  void set_wall_motion(const v1::SetWallMotion& motion);
  void snapshot(const v1::Snapshot& snapshot);
  // Writes `dir`/checkpoint.smps (a run in progress or stopped). Throws
  // CommandError.
  v1::CheckpointInfo save_checkpoint(const std::filesystem::path& dir);
  // Time, step and the force on each wall group.
  v1::StepResult result() const;

 private:
  void settle_after_run_ended();
  std::string over_text() const;
  // Runs `action` (true while the run goes on) and settles the state.
  template <class Action>
  void guarded(Action&& action);

  RunRequest request_;
  std::unique_ptr<Simulation<kDim>> sim_;
  std::unique_ptr<Run<kDim>> run_;
  ObserverList<kDim> file_observers_;
  StepTracker<kDim> tracker_;
  BusObserver<kDim> bus_;
  v1::State state_;
  std::string reason_;
  bool begun_ = false;
  struct StepTarget {
    bool until = false;     // until_time, else a number of steps
    double time = 0.0;      // s, capped at the end time
    long step = 0;          // the step count to reach
    v1::State resume = v1::WAITING_FOR_STEP;  // the state after the step
  };
  std::optional<StepTarget> step_;
};

}  // namespace smps::service
