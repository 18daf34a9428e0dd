#pragma once
// Run ids that stay unique across service restarts and read well as folder
// names: <scene>-<UTC date and time>-<counter>.
#include <string>

namespace smps::service {

class RunIdGenerator {
 public:
  std::string next(const std::string& scene_name);

 private:
  long counter_ = 0;
};

}  // namespace smps::service
