#include "publish_settings.hpp"

#include <cmath>

#include "frame_encoder.hpp"
#include "frame_fields.hpp"

namespace smps::service {

PublishSettings updated_publish_settings(const PublishSettings& current, const v1::PublishOptions& options,
                                         int dimension) {
  PublishSettings next = current;
  switch (options.cadence_case()) {
    case v1::PublishOptions::kEverySteps:
      if (options.every_steps() < 1)
        throw PublishError{"publish.every_steps", "must be at least 1, got " + std::to_string(options.every_steps())};
      next.cadence = Cadence::EverySteps;
      next.every_steps = options.every_steps();
      break;
    case v1::PublishOptions::kEverySimSeconds:
      if (!(options.every_sim_seconds() > 0.0) || !std::isfinite(options.every_sim_seconds()))
        throw PublishError{"publish.every_sim_seconds", "must be a positive number of seconds"};
      next.cadence = Cadence::EverySimSeconds;
      next.every_sim_seconds = options.every_sim_seconds();
      break;
    case v1::PublishOptions::kEveryOutput:
      next.cadence = Cadence::EveryOutput;
      break;
    case v1::PublishOptions::CADENCE_NOT_SET:
      break;
  }
  if (options.has_frames()) next.frames = options.frames();
  if (options.fields_size() > 0) {
    std::vector<std::string> fields(options.fields().begin(), options.fields().end());
    if (auto problem = check_frame_fields(fields, dimension); !problem.empty())
      throw PublishError{"publish.fields", problem};
    next.selection.fields = std::move(fields);
  }
  if (options.has_precision()) next.selection.float64 = options.precision() == v1::FLOAT64;
  if (options.has_include_walls()) next.selection.include_walls = options.include_walls();
  if (options.has_max_frame_rate()) {
    if (!(options.max_frame_rate() >= 0.0) || !std::isfinite(options.max_frame_rate()))
      throw PublishError{"publish.max_frame_rate", "must be 0 (no limit) or a positive rate in Hz"};
    next.max_frame_rate = options.max_frame_rate();
  }
  if (options.has_chunk_bytes()) {
    if (options.chunk_bytes() < kMinChunkBytes || options.chunk_bytes() > kMaxChunkBytes)
      throw PublishError{"publish.chunk_bytes", "must be between " + std::to_string(kMinChunkBytes) + " and " +
                                                    std::to_string(kMaxChunkBytes)};
    next.chunk_bytes = options.chunk_bytes();
  }
  return next;
}

PublishSettings initial_publish_settings(const SceneSetup& setup, const v1::PublishOptions& options) {
  PublishSettings settings;
  settings.selection.include_walls = setup.output.include_walls;
  settings.selection.fields = setup.output.fields.empty() ? default_frame_fields(setup.dimension) : setup.output.fields;
  // The scene's list is checked too: a name the frame cannot carry is
  // reported against the field that gave it.
  if (options.fields_size() == 0) {
    if (auto problem = check_frame_fields(settings.selection.fields, setup.dimension); !problem.empty())
      throw PublishError{"output.fields", problem};
  }
  return updated_publish_settings(settings, options, setup.dimension);
}

}  // namespace smps::service
