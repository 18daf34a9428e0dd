#pragma once
// Where a command from the bus may read scenes and write recordings: the
// folders given on the service's command line (--scene-root, --record-root,
// --record), nothing else (docs/SERVICE.md, "Security").
//
// A path in a command is resolved below a root one component at a time,
// from a handle on the root itself: `..` is refused before anything is
// looked up, and no symbolic link is followed below the root, so that no
// spelling reaches outside it. Whether a path outside the roots exists is
// never looked up, so the answer cannot tell. Scene files must be regular
// files of at most a size limit; they are opened without blocking (a FIFO
// or a device is refused from its type, never read) and read on a worker
// thread that the caller waits for at most a time limit, so that a stuck
// file system never holds the run thread.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "command_error.hpp"

namespace smps::service {

// An open folder: its path as given, its canonical path, and a handle that
// stays on it even if the path is later renamed.
class RootFolder {
 public:
  // Throws std::runtime_error when `path` is not a folder this service can
  // use as a root (missing, not a folder, "/", or under /proc, /sys, /dev).
  explicit RootFolder(const std::filesystem::path& path);
  ~RootFolder();
  RootFolder(const RootFolder&) = delete;
  RootFolder& operator=(const RootFolder&) = delete;

  const std::filesystem::path& given() const { return given_; }
  const std::filesystem::path& canonical() const { return canonical_; }
  int fd() const { return fd_; }

 private:
  std::filesystem::path given_, canonical_;
  int fd_ = -1;
};

// The components of `requested` below one of `roots`: for an absolute path,
// the root it lies in and the rest; for a relative one, every root (the
// caller tries them in order). Throws CommandError(PERMISSION_DENIED) for
// `..`, an absolute path outside every root, or no roots at all, with the
// same words whether or not the path exists.
struct RootedPath {
  const RootFolder* root;
  std::vector<std::string> components;
};
std::vector<RootedPath> place_below_roots(const std::vector<std::unique_ptr<RootFolder>>& roots,
                                          const std::string& requested, const std::string& field,
                                          const std::string& roots_option);

class SceneRoots {
 public:
  SceneRoots(const std::vector<std::string>& roots, std::size_t max_bytes,
             std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));

  struct SceneFile {
    std::string text;
    std::string name;  // for error messages: the path as the command gave it
  };
  // Throws CommandError: PERMISSION_DENIED outside the roots, INVALID_SCENE
  // for a file below them that is missing, not a regular file, too large,
  // reached through a link, binary, or too slow to read.
  SceneFile read(const std::string& requested) const;

  bool empty() const { return roots_.empty(); }
  std::size_t max_bytes() const { return max_bytes_; }
  std::string describe() const;

 private:
  std::vector<std::unique_ptr<RootFolder>> roots_;
  std::size_t max_bytes_;
  std::chrono::milliseconds timeout_;
  std::shared_ptr<std::atomic<int>> stuck_;  // reads past their time limit still running
};

// What a checkpoint may take per particle (about 90 bytes in 2D, 120 in 3D,
// and room for the scene and the step timings).
inline constexpr std::size_t kCheckpointBytesPerParticle = 256;

class RecordRoots {
 public:
  // Makes each root that is missing (the operator named it).
  explicit RecordRoots(const std::vector<std::string>& roots,
                       std::chrono::milliseconds timeout = std::chrono::milliseconds(10000));

  // The folder a Start's record_dir names (or a SaveCheckpoint's dir, as
  // `field` says), made below a root if missing (each folder made, none
  // followed through a link). Refuses a folder that holds links, or other
  // than regular files, where a recording or a checkpoint writes. Throws
  // CommandError (PERMISSION_DENIED, INVALID_ARGUMENT).
  std::filesystem::path prepare(const std::string& requested, const std::string& field = "start.record_dir") const;
  // The bytes of `dir`/`file_name` below a root, read as scene files are
  // (no link followed, a regular file of at most `max_bytes`, on a worker
  // thread waited for at most the timeout); binary allowed. Throws
  // CommandError: PERMISSION_DENIED outside the roots, INVALID_ARGUMENT for
  // a file below them that is missing or cannot be read.
  std::string read_checkpoint(const std::string& dir, const std::string& file_name, const std::string& field,
                              std::size_t max_bytes) const;

  bool empty() const { return roots_.empty(); }
  std::string describe() const;

 private:
  std::vector<std::unique_ptr<RootFolder>> roots_;
  std::chrono::milliseconds timeout_;
  std::shared_ptr<std::atomic<int>> stuck_;
};

}  // namespace smps::service
