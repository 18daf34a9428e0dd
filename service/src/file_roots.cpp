#include "file_roots.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <algorithm>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

namespace smps::service {
namespace {

constexpr std::size_t kMaxPathBytes = 4096;
constexpr std::size_t kMaxComponents = 32;
// Scene reads still running past their time limit; beyond this many, new
// reads are refused at once instead of adding more stuck threads.
constexpr int kMaxStuckReads = 4;

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : path + "/") {
    if (c != '/') {
      part += c;
      continue;
    }
    if (!part.empty() && part != ".") parts.push_back(part);
    part.clear();
  }
  return parts;
}

bool starts_with(const std::vector<std::string>& path, const std::vector<std::string>& prefix) {
  if (prefix.size() > path.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (path[i] != prefix[i]) return false;
  return true;
}

std::string join(const std::vector<std::string>& parts, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count && i < parts.size(); ++i) out += (i ? "/" : "") + parts[i];
  return out;
}

std::string describe_roots(const std::vector<std::unique_ptr<RootFolder>>& roots) {
  std::string out;
  for (const auto& root : roots) out += (out.empty() ? "" : ", ") + root->given().string();
  return out;
}

class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(Fd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Fd& operator=(Fd&& other) noexcept {
    if (this != &other) {
      reset();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

enum class Walk { Ok, NotFound, Link, NotFolder, Failed };

struct Walked {
  Walk outcome = Walk::Ok;
  Fd folder;            // the last folder reached (O_PATH)
  std::string where;    // the components up to the one that failed
  int error = 0;        // errno of a failure
};

// Opens the folders components[0, count) below `root_fd`, making each one
// first when `create`. Follows no link.
Walked walk_folders(int root_fd, const std::vector<std::string>& components, std::size_t count, bool create) {
  Walked walked;
  walked.folder = Fd(fcntl(root_fd, F_DUPFD_CLOEXEC, 0));
  if (walked.folder.get() < 0) {
    walked.outcome = Walk::Failed;
    walked.error = errno;
    return walked;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const std::string& name = components[i];
    walked.where = join(components, i + 1);
    if (create && mkdirat(walked.folder.get(), name.c_str(), 0755) != 0 && errno != EEXIST) {
      walked.outcome = Walk::Failed;
      walked.error = errno;
      return walked;
    }
    struct stat info {};
    if (fstatat(walked.folder.get(), name.c_str(), &info, AT_SYMLINK_NOFOLLOW) != 0) {
      walked.outcome = errno == ENOENT ? Walk::NotFound : Walk::Failed;
      walked.error = errno;
      return walked;
    }
    if (S_ISLNK(info.st_mode)) {
      walked.outcome = Walk::Link;
      return walked;
    }
    if (!S_ISDIR(info.st_mode)) {
      walked.outcome = Walk::NotFolder;
      return walked;
    }
    Fd next(openat(walked.folder.get(), name.c_str(), O_PATH | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (next.get() < 0) {  // replaced since the stat: refuse rather than guess
      walked.outcome = errno == ENOENT ? Walk::NotFound : Walk::Link;
      walked.error = errno;
      return walked;
    }
    walked.folder = std::move(next);
  }
  walked.where.clear();
  return walked;
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

struct ReadResult {
  std::optional<std::string> text;
  std::optional<CommandError> error;
  bool not_found = false;  // try the next root
};

// What a read below roots is for: the words of its errors, what it accepts.
struct ReadRules {
  v1::ErrorCode code;       // for a file below the roots that cannot be used
  std::string field;        // "start.scene_path"
  std::string label;        // "scene_path", as errors name the path
  std::string roots;        // "scene roots"
  std::string size_option;  // what sets the size limit
  bool text = true;         // refuse a zero byte
};

// Below `root_fd` (a copy owned by this call): the file's bytes.
ReadResult read_below(Fd root_fd, const std::vector<std::string>& components, const std::string& shown,
                      std::size_t max_bytes, const ReadRules& rules) {
  const auto fail = [&](std::string message) {
    ReadResult r;
    r.error = CommandError{rules.code, rules.field, rules.label + " '" + shown + "': " + message};
    return r;
  };
  const std::size_t folders = components.size() - 1;
  Walked walked = walk_folders(root_fd.get(), components, folders, false);
  switch (walked.outcome) {
    case Walk::Ok: break;
    case Walk::NotFound: {
      ReadResult r;
      r.not_found = true;
      return r;
    }
    case Walk::Link:
      return fail("'" + walked.where + "' is a symbolic link; the service follows no link below its " + rules.roots);
    case Walk::NotFolder: return fail("'" + walked.where + "' is not a folder");
    case Walk::Failed: return fail("cannot open '" + walked.where + "': " + std::strerror(walked.error));
  }
  const std::string& name = components.back();
  struct stat info {};
  if (fstatat(walked.folder.get(), name.c_str(), &info, AT_SYMLINK_NOFOLLOW) != 0) {
    if (errno == ENOENT) {
      ReadResult r;
      r.not_found = true;
      return r;
    }
    return fail(std::string("cannot open it: ") + std::strerror(errno));
  }
  if (S_ISLNK(info.st_mode)) return fail("is a symbolic link; the service follows no link below its " + rules.roots);
  // Refused from its type alone: a FIFO or a device is never opened.
  if (!S_ISREG(info.st_mode)) return fail(std::string("is ") + kind_of(info.st_mode) + ", not a regular file");
  const auto too_large = [&](std::uintmax_t size) {
    return fail("is " + std::to_string(size) + " bytes, over the service's " + rules.size_option + " " +
                std::to_string(max_bytes));
  };
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) return too_large(info.st_size);
  Fd file(openat(walked.folder.get(), name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (file.get() < 0) return fail(std::string("cannot open it: ") + std::strerror(errno));
  if (fstat(file.get(), &info) != 0 || !S_ISREG(info.st_mode))  // replaced since the first look
    return fail("is not a regular file");
  // Sized from the file (it may still grow, up to the limit and one byte).
  std::string text(std::min<std::size_t>(static_cast<std::size_t>(info.st_size), max_bytes) + 1, '\0');
  std::size_t got = 0;
  while (true) {
    if (got == text.size()) {
      if (text.size() > max_bytes) break;
      text.resize(std::min(2 * text.size(), max_bytes + 1));
    }
    const ssize_t r = read(file.get(), text.data() + got, text.size() - got);
    if (r < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (r < 0) return fail(std::string("cannot read it: ") + std::strerror(errno));
    if (r == 0) break;
    got += static_cast<std::size_t>(r);
  }
  if (got > max_bytes) return too_large(got);
  text.resize(got);
  if (rules.text && text.find('\0') != std::string::npos) return fail("is not a text file (it holds a zero byte)");
  ReadResult r;
  r.text = std::move(text);
  return r;
}

// Reads the first of `places` that exists on a worker thread, which the
// caller waits for at most `timeout`.
std::string read_with_timeout(const std::vector<RootedPath>& places, const std::string& requested,
                              std::size_t max_bytes, std::chrono::milliseconds timeout,
                              const std::shared_ptr<std::atomic<int>>& stuck, const ReadRules& rules,
                              const std::string& roots_text) {
  if (stuck->load() >= kMaxStuckReads)
    throw CommandError{rules.code, rules.field,
                       "earlier reads are still waiting for the file system below the " + rules.roots +
                           "; refusing more until they end"};
  struct Job {
    std::mutex mutex;
    std::condition_variable done_cv;
    bool done = false;
    bool abandoned = false;
    ReadResult result;
  };
  auto job = std::make_shared<Job>();
  // Copies of everything the worker uses: it may outlive this call (and
  // its caller) if the file system does not answer.
  std::vector<std::pair<int, std::vector<std::string>>> tries;
  for (const auto& place : places) tries.emplace_back(fcntl(place.root->fd(), F_DUPFD_CLOEXEC, 0), place.components);
  std::thread([job, tries = std::move(tries), requested, max = max_bytes, stuck, rules]() mutable {
    ReadResult result;
    result.not_found = true;
    for (auto& [fd, components] : tries) {
      Fd root(fd);
      fd = -1;
      if (!result.not_found) continue;  // closes the remaining copies
      if (root.get() < 0) {
        result = ReadResult{};
        result.error = CommandError{v1::INTERNAL, rules.field, "cannot open one of the " + rules.roots};
        continue;
      }
      result = read_below(std::move(root), components, requested, max, rules);
    }
    std::lock_guard lock(job->mutex);
    job->result = std::move(result);
    job->done = true;
    if (job->abandoned) --*stuck;
    job->done_cv.notify_all();
  }).detach();

  std::unique_lock lock(job->mutex);
  if (!job->done_cv.wait_for(lock, timeout, [&] { return job->done; })) {
    job->abandoned = true;
    ++*stuck;
    throw CommandError{rules.code, rules.field,
                       rules.label + " '" + requested + "': reading it took longer than " +
                           std::to_string(timeout.count()) + " ms; the file system below the " + rules.roots +
                           " does not answer"};
  }
  ReadResult& result = job->result;
  if (result.error) throw *result.error;
  if (result.not_found || !result.text)
    throw CommandError{rules.code, rules.field,
                       rules.label + " '" + requested + "': no such file below the " + rules.roots + " (" +
                           roots_text + ")"};
  return std::move(*result.text);
}

}  // namespace

RootFolder::RootFolder(const std::filesystem::path& path) : given_(path.lexically_normal()) {
  std::error_code error;
  canonical_ = std::filesystem::canonical(path, error);
  if (error) throw std::runtime_error("'" + path.string() + "': " + error.message());
  if (!std::filesystem::is_directory(canonical_)) throw std::runtime_error("'" + path.string() + "' is not a folder");
  const std::string text = canonical_.string();
  for (const char* system : {"/proc", "/sys", "/dev"})
    if (text == system || text.rfind(std::string(system) + "/", 0) == 0)
      throw std::runtime_error("'" + path.string() + "' is under " + system + ", which no root may be");
  if (canonical_ == "/") throw std::runtime_error("'" + path.string() + "' is the whole file system");
  fd_ = open(canonical_.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("'" + path.string() + "': " + std::strerror(errno));
}

RootFolder::~RootFolder() {
  if (fd_ >= 0) close(fd_);
}

std::vector<RootedPath> place_below_roots(const std::vector<std::unique_ptr<RootFolder>>& roots,
                                          const std::string& requested, const std::string& field,
                                          const std::string& roots_option) {
  const std::string short_field = field.substr(field.rfind('.') + 1);
  if (requested.empty()) throw CommandError{v1::INVALID_ARGUMENT, field, short_field + " is empty"};
  if (requested.size() > kMaxPathBytes || requested.find('\0') != std::string::npos)
    throw CommandError{v1::INVALID_ARGUMENT, field,
                       short_field + " must be a path of at most " + std::to_string(kMaxPathBytes) +
                           " bytes without zero bytes"};
  if (roots.empty())
    throw CommandError{v1::PERMISSION_DENIED, field,
                       short_field + " '" + requested + "' refused: this service was started without " +
                           roots_option + ", so it uses no path a command names"};
  const std::vector<std::string> parts = split(requested);
  for (const auto& part : parts)
    if (part == "..")
      throw CommandError{v1::PERMISSION_DENIED, field,
                         short_field + " '" + requested + "' contains '..'; name a path below " + roots_option +
                             " (" + describe_roots(roots) + ") without it"};
  if (parts.size() > kMaxComponents)
    throw CommandError{v1::INVALID_ARGUMENT, field,
                       short_field + " has more than " + std::to_string(kMaxComponents) + " components"};
  std::vector<RootedPath> placed;
  if (requested.front() != '/') {
    if (parts.empty()) throw CommandError{v1::INVALID_ARGUMENT, field, short_field + " '" + requested + "' names no file"};
    for (const auto& root : roots) placed.push_back({root.get(), parts});
    return placed;
  }
  for (const auto& root : roots) {
    for (const auto& base : {root->given(), root->canonical()}) {
      const std::vector<std::string> prefix = split(base.string());
      if (!starts_with(parts, prefix)) continue;
      if (parts.size() == prefix.size())
        throw CommandError{v1::INVALID_ARGUMENT, field,
                           short_field + " '" + requested + "' is a root itself; name a path below it"};
      placed.push_back({root.get(), std::vector<std::string>(parts.begin() + prefix.size(), parts.end())});
      return placed;
    }
  }
  throw CommandError{v1::PERMISSION_DENIED, field,
                     short_field + " '" + requested + "' is not below " + roots_option + " (" + describe_roots(roots) +
                         "); this service uses no other path"};
}

// ------------------------------------------------------------------ scenes

SceneRoots::SceneRoots(const std::vector<std::string>& roots, std::size_t max_bytes, std::chrono::milliseconds timeout)
    : max_bytes_(max_bytes), timeout_(timeout), stuck_(std::make_shared<std::atomic<int>>(0)) {
  for (const auto& root : roots) roots_.push_back(std::make_unique<RootFolder>(root));
}

std::string SceneRoots::describe() const { return describe_roots(roots_); }

SceneRoots::SceneFile SceneRoots::read(const std::string& requested) const {
  const std::vector<RootedPath> places = place_below_roots(roots_, requested, "start.scene_path", "--scene-root");
  static const ReadRules rules{v1::INVALID_SCENE, "start.scene_path", "scene_path", "scene roots",
                               "--max-scene-bytes", true};
  return {read_with_timeout(places, requested, max_bytes_, timeout_, stuck_, rules, describe()), requested};
}

// -------------------------------------------------------------- recordings

RecordRoots::RecordRoots(const std::vector<std::string>& roots, std::chrono::milliseconds timeout)
    : timeout_(timeout), stuck_(std::make_shared<std::atomic<int>>(0)) {
  for (const auto& root : roots) {
    // The operator named it: made if missing, like smps-run --out.
    std::error_code ignored;
    std::filesystem::create_directories(root, ignored);
    roots_.push_back(std::make_unique<RootFolder>(root));
  }
}

std::string RecordRoots::describe() const { return describe_roots(roots_); }

std::string RecordRoots::read_checkpoint(const std::string& dir, const std::string& file_name, const std::string& field,
                                         std::size_t max_bytes) const {
  std::vector<RootedPath> places = place_below_roots(roots_, dir, field, "--record-root");
  for (auto& place : places) place.components.push_back(file_name);
  const ReadRules rules{v1::INVALID_ARGUMENT, field, "checkpoint", "record roots",
                        "checkpoint limit (--max-particles x " + std::to_string(kCheckpointBytesPerParticle) +
                            " bytes + 64 MiB)",
                        false};
  const std::string shown = (dir.empty() || dir.back() == '/' ? dir : dir + "/") + file_name;
  return read_with_timeout(places, shown, max_bytes, timeout_, stuck_, rules, describe());
}

std::filesystem::path RecordRoots::prepare(const std::string& requested, const std::string& field) const {
  const std::vector<RootedPath> places = place_below_roots(roots_, requested, field, "--record-root");
  const RootedPath& place = places.front();  // relative: below the first root
  const std::string label = field.substr(field.rfind('.') + 1);
  const auto fail = [&](std::string message) {
    return CommandError{v1::INVALID_ARGUMENT, field, label + " '" + requested + "': " + message};
  };
  Walked walked = walk_folders(place.root->fd(), place.components, place.components.size(), true);
  switch (walked.outcome) {
    case Walk::Ok: break;
    case Walk::NotFound: throw fail("'" + walked.where + "' vanished while it was made");
    case Walk::Link:
      throw fail("'" + walked.where + "' is a symbolic link; the service follows no link below its record roots");
    case Walk::NotFolder: throw fail("'" + walked.where + "' exists and is not a folder");
    case Walk::Failed: throw fail("cannot make '" + walked.where + "': " + std::strerror(walked.error));
  }
  // What a recording writes must be a regular file (or frames/ a folder of
  // them) if it is there already: writing follows links, so a planted link
  // would send the recording elsewhere.
  Fd folder(openat(walked.folder.get(), ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (folder.get() < 0) throw fail(std::string("cannot open it: ") + std::strerror(errno));
  for (const char* name : {"run.json", "diagnostics.csv", "scene.pbtxt", "frames.pvd", "checkpoint.smps",
                           "checkpoint.smps.tmp"}) {
    struct stat info {};
    if (fstatat(folder.get(), name, &info, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISREG(info.st_mode))
      throw fail(std::string("holds '") + name + "', which is " + kind_of(info.st_mode) +
                 "; a recording writes only regular files");
  }
  struct stat frames_info {};
  if (fstatat(folder.get(), "frames", &frames_info, AT_SYMLINK_NOFOLLOW) == 0) {
    if (!S_ISDIR(frames_info.st_mode))
      throw fail(std::string("holds 'frames', which is ") + kind_of(frames_info.st_mode) + ", not a folder");
    const int frames_fd = openat(folder.get(), "frames", O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (frames_fd < 0) throw fail(std::string("cannot open 'frames': ") + std::strerror(errno));
    DIR* dir = fdopendir(frames_fd);
    if (dir == nullptr) {
      close(frames_fd);
      throw fail("cannot list 'frames'");
    }
    std::string bad;
    while (const dirent* entry = readdir(dir)) {
      struct stat info {};
      if (fstatat(frames_fd, entry->d_name, &info, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(info.st_mode)) {
        bad = entry->d_name;
        break;
      }
    }
    closedir(dir);
    if (!bad.empty()) throw fail("'frames/" + bad + "' is a symbolic link; a recording writes only regular files");
  }
  std::filesystem::path out = place.root->canonical();
  for (const auto& part : place.components) out /= part;
  return out;
}

}  // namespace smps::service
