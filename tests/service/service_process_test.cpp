// smps-service as a real process over udpm on loopback, each test on a port
// of its own: it answers signed commands only, survives garbage, refuses to
// start beside another service on its prefix, never blocks on a FIFO, and on
// SIGTERM stops its run, completes the recording and exits 0.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "bus_key.hpp"
#include "channels.hpp"
#include "lcm_bus.hpp"
#include "service_test_support.hpp"

extern char** environ;

namespace smps::service {
namespace {

using namespace std::chrono_literals;

// A port of this test's own: distinct per test, and per process so that two
// builds testing at once on one machine do not hear each other.
// Eight per process, below the Python tests' 20000 and up.
int port_for(int test) { return 17000 + (getpid() % 300) * 8 + test; }

std::string url_for(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

// The key that this test process and its services share.
const std::filesystem::path& key_path() {
  static const std::filesystem::path path = [] {
    auto p = std::filesystem::temp_directory_path() / ("smps-process-test-" + std::to_string(getpid()) + ".key");
    std::filesystem::remove(p);
    BusKey::load_or_create(p);
    return p;
  }();
  return path;
}

std::int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

class ServiceProcess {
 public:
  ServiceProcess(int port, std::vector<std::string> extra) {
    std::vector<std::string> args{SMPS_BINARY_DIR "/bin/smps-service", "--lcm-url", url_for(port), "--log-level",
                                  "warn", "--key-file", key_path().string()};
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
    return wait_exit(timeout);
  }
  bool alive() { return waitpid(pid_, nullptr, WNOHANG) == 0; }
  // Waits for the process to exit by itself; its exit status, or -1.
  int wait_exit(std::chrono::seconds timeout) {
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

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
};

// A client on the bus: signs and publishes commands, gathers replies.
class BusClient {
 public:
  explicit BusClient(int port, const std::string& prefix = "SMPS")
      : bus_(url_for(port)), channels_(Channels::for_prefix(prefix)), key_(BusKey::load(key_path())) {
    bus_.subscribe(channels_.reply, [this](const std::string&, std::string_view data) {
      v1::Reply reply;
      if (reply.ParseFromArray(data.data(), static_cast<int>(data.size()))) {
        std::lock_guard lock(mutex_);
        replies_.push_back(reply);
      }
    });
  }
  void send_raw(const std::string& bytes) { bus_.publish(channels_.command, bytes); }
  // Sends (and re-sends, signed with the time of each sending, as UDP may
  // drop) until the reply comes.
  std::optional<v1::Reply> request(v1::Command c, std::chrono::seconds timeout = 15s) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      c.set_sent_us(now_us());
      send_raw(key_.sign(channels_.command, c.SerializeAsString(), kCommandMacTag));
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
  BusKey key_;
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
  step.set_run_id(reply->run_id());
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

TEST(ServiceProcess, ASecondServiceOnTheSamePrefixRefusesToStartOrPicksAnotherWhenAsked) {
  const int port = port_for(2);
  ServiceProcess first(port, {"--service-id", "first"});
  ASSERT_TRUE(first.started());
  BusClient client(port);
  v1::Command ping = testing::command(1, "process-test");
  ping.mutable_ping();
  ASSERT_TRUE(client.request(ping));

  ServiceProcess second(port, {"--service-id", "second"});
  EXPECT_EQ(second.wait_exit(15s), 3);  // the prefix is taken
  EXPECT_TRUE(first.alive());

  ServiceProcess third(port, {"--service-id", "third", "--pick-free-prefix"});
  BusClient on_second_prefix(port, "SMPS_2");
  ping.set_request_id(2);
  const auto reply = on_second_prefix.request(ping);
  ASSERT_TRUE(reply) << "the third service did not answer on SMPS_2";
  EXPECT_EQ(reply->service_id(), "third");
  ping.set_request_id(3);
  EXPECT_EQ(client.request(ping)->service_id(), "first");
  EXPECT_EQ(third.terminate(SIGTERM), 0);
  EXPECT_EQ(first.terminate(SIGTERM), 0);
}

TEST(ServiceProcess, AFifoAsTheSceneIsRefusedAtOnceAndSigtermStillEndsTheService) {
  const int port = port_for(3);
  const auto root = std::filesystem::temp_directory_path() / ("smps-process-fifo-" + std::to_string(getpid()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  ASSERT_EQ(mkfifo((root / "scene.pbtxt").c_str(), 0600), 0);
  ServiceProcess service(port, {"--scene-root", root.string()});
  ASSERT_TRUE(service.started());
  BusClient client(port);
  v1::Command start = testing::command(1, "process-test");
  start.mutable_start()->set_scene_path("scene.pbtxt");
  const auto t0 = std::chrono::steady_clock::now();
  auto reply = client.request(start);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->code(), v1::INVALID_SCENE);
  EXPECT_NE(reply->message().find("FIFO"), std::string::npos) << reply->message();
  start.set_request_id(2);
  start.mutable_start()->set_scene_path("/dev/zero");
  reply = client.request(start);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->code(), v1::PERMISSION_DENIED);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 10s);
  EXPECT_EQ(service.terminate(SIGTERM, 10s), 0);
  std::filesystem::remove_all(root);
}

TEST(ServiceProcess, WithoutTheKeyNothingIsExecuted) {
  const int port = port_for(4);
  const auto root = std::filesystem::temp_directory_path() / ("smps-process-nokey-" + std::to_string(getpid()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  ServiceProcess service(port, {"--record-root", root.string()});
  ASSERT_TRUE(service.started());
  BusClient client(port);
  v1::Command ping = testing::command(1, "process-test");
  ping.mutable_ping();
  ASSERT_TRUE(client.request(ping));
  // Unsigned, and signed with another key: refused, nothing recorded.
  v1::Command start = testing::command(2, "attacker");
  *start.mutable_start()->mutable_scene() = testing::falling_block(6, 0.02);
  start.mutable_start()->set_record_dir("attack");
  start.set_sent_us(now_us());
  const BusKey other = BusKey::from_bytes(std::string(32, 'x'));
  for (int i = 0; i < 5; ++i) {
    client.send_raw(start.SerializeAsString());
    client.send_raw(other.sign("SMPS_COMMAND", start.SerializeAsString(), kCommandMacTag));
    std::this_thread::sleep_for(50ms);
  }
  ping.set_request_id(3);
  const auto reply = client.request(ping);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->state(), v1::IDLE);
  EXPECT_FALSE(std::filesystem::exists(root / "attack"));
  EXPECT_EQ(service.terminate(SIGTERM), 0);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace smps::service
