// smps-service as a real process over udpm on loopback, each test on a port
// of its own: it answers, survives garbage, and on SIGTERM stops its run,
// completes the recording and exits 0.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "channels.hpp"
#include "lcm_bus.hpp"
#include "service_test_support.hpp"

extern char** environ;

namespace smps::service {
namespace {

using namespace std::chrono_literals;

// A port of this test's own: distinct per test, and per process so that two
// builds testing at once on one machine do not hear each other.
int port_for(int test) { return 17000 + (getpid() % 400) * 4 + test; }

std::string url_for(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

class ServiceProcess {
 public:
  ServiceProcess(int port, std::vector<std::string> extra) {
    std::vector<std::string> args{SMPS_BINARY_DIR "/bin/smps-service", "--lcm-url", url_for(port), "--log-level",
                                  "warn"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~ServiceProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  // Sends `signal` and returns the exit status (-1 if it did not exit in time).
  int terminate(int signal, std::chrono::seconds timeout = 20s) {
    kill(pid_, signal);
    const auto end = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (std::chrono::steady_clock::now() < end) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(20ms);
    }
    return -1;
  }
  bool alive() { return waitpid(pid_, nullptr, WNOHANG) == 0; }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
};

// A client on the bus: publishes commands, gathers replies.
class BusClient {
 public:
  explicit BusClient(int port) : bus_(url_for(port)), channels_(Channels::for_prefix("SMPS")) {
    bus_.subscribe(channels_.reply, [this](const std::string&, std::string_view data) {
      v1::Reply reply;
      if (reply.ParseFromArray(data.data(), static_cast<int>(data.size()))) {
        std::lock_guard lock(mutex_);
        replies_.push_back(reply);
      }
    });
  }
  void send_raw(const std::string& bytes) { bus_.publish(channels_.command, bytes); }
  // Sends (and re-sends, as UDP may drop) until the reply comes.
  std::optional<v1::Reply> request(const v1::Command& c, std::chrono::seconds timeout = 15s) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      send_raw(c.SerializeAsString());
      const auto resend = std::chrono::steady_clock::now() + 300ms;
      while (std::chrono::steady_clock::now() < resend) {
        bus_.handle(50ms);
        std::lock_guard lock(mutex_);
        for (const auto& r : replies_)
          if (r.request_id() == c.request_id() && r.client_id() == c.client_id()) return r;
      }
    }
    return std::nullopt;
  }

 private:
  LcmBus bus_;
  Channels channels_;
  std::mutex mutex_;
  std::vector<v1::Reply> replies_;
};

TEST(ServiceProcess, AnswersSurvivesGarbageAndExitsCleanlyOnSigterm) {
  const int port = port_for(0);
  ServiceProcess service(port, {});
  ASSERT_TRUE(service.started());
  BusClient client(port);
  v1::Command ping = testing::command(1, "process-test");
  ping.mutable_ping();
  auto reply = client.request(ping);
  ASSERT_TRUE(reply) << "no reply from smps-service";
  EXPECT_EQ(reply->code(), v1::OK);

  for (int i = 0; i < 200; ++i) client.send_raw(std::string(1 + i % 50, static_cast<char>(0xff - i)));
  ping.set_request_id(2);
  reply = client.request(ping);
  ASSERT_TRUE(reply);
  EXPECT_TRUE(service.alive());
  EXPECT_EQ(service.terminate(SIGTERM), 0);
}

TEST(ServiceProcess, SigintDuringARunCompletesItsRecording) {
  const int port = port_for(1);
  const auto root = std::filesystem::temp_directory_path() / ("smps-process-record-" + std::to_string(getpid()));
  std::filesystem::remove_all(root);
  ServiceProcess service(port, {"--record", root.string()});
  ASSERT_TRUE(service.started());
  BusClient client(port);
  v1::Command start = testing::command(1, "process-test");
  *start.mutable_start()->mutable_scene() = testing::falling_block(6, 1.0);
  start.mutable_start()->set_lockstep(true);  // stays in progress until stopped
  auto reply = client.request(start);
  ASSERT_TRUE(reply);
  ASSERT_EQ(reply->code(), v1::OK) << reply->message();
  v1::Command step = testing::command(2, "process-test");
  step.mutable_step()->set_steps(10);
  ASSERT_TRUE(client.request(step));

  EXPECT_EQ(service.terminate(SIGINT), 0);
  const auto dir = root / reply->run_id();
  std::ifstream json(dir / "run.json");
  const std::string text((std::istreambuf_iterator<char>(json)), {});
  EXPECT_NE(text.find("\"stopped\""), std::string::npos) << text;
  EXPECT_NE(text.find("service shutting down"), std::string::npos) << text;
  EXPECT_NE(text.find("\"steps\": 10"), std::string::npos) << text;
  EXPECT_TRUE(std::filesystem::exists(dir / "diagnostics.csv"));
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace smps::service
