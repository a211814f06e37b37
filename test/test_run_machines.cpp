// scripts/run.sh --machines end to end: this machine declared as a remote roslaunch <machine> reached over SSH on
// the loopback address (a throw-away sshd on a free port, generated host and client keys in a temp dir; ~/.ssh and
// the system's sshd config are never touched), a tiny main job through it compared with the same job run locally,
// and a node killed on the "remote" reported and re-run. Also the machines file's validation. The runs write under a
// temporary directory only (run.sh --results-dir).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "process_util.h"

namespace
{
namespace fs = std::filesystem;
using snake_ddqn::test::ProcessResult;
using snake_ddqn::test::runProcess;

// The repository itself (the workspace's package is a directory of links into it): run.sh finds its workspace
// relative to where the script really is.
const std::string kRepo = fs::canonical(fs::path(SNAKE_DDQN_SOURCE_DIR) / "scripts").parent_path().string();
// roslaunch runs a machine whose address is this host locally unless its user differs from the current one:
// the runs see another login name, so the loopback machine is reached over SSH as root.
const std::string kClientUser = "snake_ddqn_client";

void writeFile(const fs::path& path, const std::string& text)
{
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

std::string readFile(const fs::path& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int freeLoopbackPort()
{
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof(address);
  ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address));
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  ::close(fd);
  return ntohs(address.sin_port);
}

bool accepts(int port)
{
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0;
  ::close(fd);
  return ok;
}

// The files of a run directory (relative paths) outside ros_home/ (ROS logs named after random run ids).
std::set<std::string> filesOf(const fs::path& run)
{
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(run))
  {
    const std::string relative = fs::relative(entry.path(), run).string();
    if (entry.is_regular_file() && relative.rfind("ros_home/", 0) != 0)
      files.insert(relative);
  }
  return files;
}

// A CSV file's rows without its wall-time columns (the only ones that differ between two runs of a seed).
std::vector<std::string> withoutWallTime(const fs::path& csv)
{
  std::ifstream in(csv);
  std::vector<std::string> rows;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);)
  {
    std::stringstream cells(line);
    std::string cell, row;
    std::size_t column = 0;
    for (; std::getline(cells, cell, ','); ++column)
    {
      if (rows.empty())
        keep.push_back(cell.find("wall") == std::string::npos);
      if (column < keep.size() && keep[column])
        row += cell + ",";
    }
    rows.push_back(row);
  }
  return rows;
}

class RunMachines : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = fs::temp_directory_path() / ("snake_ddqn_test_machines_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "home" / ".ssh");
    results_ = dir_ / "results";
    const char* port = std::getenv("SNAKE_DDQN_TEST_PORT");
    test_port_ = port != nullptr ? std::atoi(port) : 11411;
  }

  void TearDown() override
  {
    if (sshd_pid_ > 0)
    {
      ::kill(sshd_pid_, SIGTERM);
      snake_ddqn::test::waitProcess(sshd_pid_, 10.0);
    }
    fs::remove_all(dir_);
  }

  // A throw-away sshd on 127.0.0.1, the client's SSH configuration in dir_/home/.ssh (HOME for the runs), and
  // a machines file declaring this machine as the remote "loopback".
  void startSshd()
  {
    for (const char* key : { "host_key", "client_key" })
    {
      const auto r = runProcess({ "/usr/bin/ssh-keygen", "-q", "-t", "ed25519", "-N", "", "-f", (dir_ / key).string() });
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    ssh_port_ = freeLoopbackPort();
    const std::string port = std::to_string(ssh_port_);
    writeFile(dir_ / "sshd_config", "ListenAddress 127.0.0.1\nPort " + port + "\nHostKey " + (dir_ / "host_key").string() +
                                        "\nAuthorizedKeysFile " + (dir_ / "client_key.pub").string() +
                                        "\nPidFile " + (dir_ / "sshd.pid").string() +
                                        "\nUsePAM no\nPasswordAuthentication no\nKbdInteractiveAuthentication no\n"
                                        "PermitRootLogin prohibit-password\nStrictModes no\n");
    fs::create_directories("/run/sshd");  // sshd's compiled-in privilege separation directory
    sshd_pid_ = snake_ddqn::test::startProcess(
        { "/usr/sbin/sshd", "-D", "-e", "-f", (dir_ / "sshd_config").string() }, (dir_ / "sshd.log").string());
    for (int i = 0; i < 100 && !accepts(ssh_port_); ++i)
      ::usleep(100000);
    ASSERT_TRUE(accepts(ssh_port_)) << readFile(dir_ / "sshd.log");

    std::string host_key = readFile(dir_ / "host_key.pub");
    host_key = host_key.substr(0, host_key.rfind(' '));
    // roslaunch looks the host up without the port, then paramiko checks it with the port.
    writeFile(dir_ / "home/.ssh/known_hosts", "127.0.0.1 " + host_key + "\n[127.0.0.1]:" + port + " " + host_key + "\n");
    writeFile(dir_ / "home/.ssh/config", "Host 127.0.0.1\n  User root\n  IdentityFile " + (dir_ / "client_key").string() +
                                             "\n  IdentitiesOnly yes\n  UserKnownHostsFile " +
                                             (dir_ / "home/.ssh/known_hosts").string() + "\n  StrictHostKeyChecking yes\n");
    writeFile(dir_ / "env_loader.sh", "#!/bin/sh\nexport PATH=/usr/bin:$PATH ROS_HOSTNAME=127.0.0.1 ROS_HOME=" +
                                          (dir_ / "remote_ros_home").string() + "\n. " SNAKE_DDQN_DEVEL_DIR
                                          "/setup.sh\nexec \"$@\"\n");
    fs::permissions(dir_ / "env_loader.sh", fs::perms::owner_all);
    writeMachines(ssh_port_);
  }

  // Two machines, loop_a and loop_b, one job at once each: both this machine over the same sshd.
  void writeMachines(int ssh_port)
  {
    std::string text = "master_address: 127.0.0.1\nattempts: 2\nmachines:\n";
    for (const std::string name : { "loop_a", "loop_b" })
      text += "  - name: " + name + "\n    address: 127.0.0.1\n    user: root\n    ssh_port: " + std::to_string(ssh_port) +
              "\n    env_loader: " + (dir_ / "env_loader.sh").string() + "\n    jobs: 1\n    work_dir: " +
              (dir_ / ("work_" + name)).string() + "\n";
    writeFile(dir_ / "machines.yaml", text);
  }

  // The tiny main job, scripts/run.sh with the test's HOME and login name, `environment` (NAME=VALUE), its results
  // in dir_/results, and --machines dir_/machines.yaml if `on_machines`.
  ProcessResult run(const std::string& name, int first_port, bool on_machines,
                    const std::vector<std::string>& environment = {}, double timeout = 600.0)
  {
    std::vector<std::string> args = { "/usr/bin/env", "-u", "SSH_AUTH_SOCK", "HOME=" + (dir_ / "home").string(),
                                      "USER=" + kClientUser, "LOGNAME=" + kClientUser };
    args.insert(args.end(), environment.begin(), environment.end());
    const std::vector<std::string> options = { "/bin/bash", kRepo + "/scripts/run.sh", "--seeds", "1 2", "--episodes", "3",
                                               "--eval-episodes", "2", "--skip-setup", "--run", name, "--first-port",
                                               std::to_string(first_port), "--results-dir", results_.string() };
    args.insert(args.end(), options.begin(), options.end());
    if (on_machines)
    {
      args.push_back("--machines");
      args.push_back((dir_ / "machines.yaml").string());
    }
    return runProcess(args, timeout);
  }

  fs::path dir_;
  int test_port_ = 0;
  int ssh_port_ = 0;
  pid_t sshd_pid_ = -1;
  fs::path results_;  // dir_/results: the runs' directories
};

TEST_F(RunMachines, LoopbackMachineGivesALocalRunsResultsAndReRunsAKilledJob)
{
  ASSERT_NO_FATAL_FAILURE(startSshd());
  const std::string tag = std::to_string(::getpid());
  // The masters' ports follow the test port: the remote run's, then the local run's.
  const auto remote =
      run("test_machines_remote_" + tag, test_port_ + 1, true, { "SNAKE_DDQN_FAULT_KILL=train_seed_2:/train_node" });
  ASSERT_EQ(remote.exit_code, 0) << remote.out << remote.err;
  const fs::path remote_dir = results_ / ("test_machines_remote_" + tag);
  // Reported with machine and reason, and re-run on the other machine.
  const std::string failed = "job train_seed_2 failed on machine ";
  const auto at = remote.out.find(failed);
  ASSERT_NE(at, std::string::npos) << remote.out;
  const std::string machine = remote.out.substr(at + failed.size(), 6);
  const std::string killed = failed + machine + " (attempt 1 of 2): ";
  const std::string report = remote.out.substr(at, remote.out.find('\n', at) - at);
  EXPECT_EQ(report.rfind(killed, 0), 0u) << report;
  // The reason: roslaunch's report of the death when it arrived before the machine's roslaunch ended, else the
  // check that failed.
  EXPECT_TRUE((report.find("node died: ") != std::string::npos && report.find("exit code -9]") != std::string::npos) ||
              report.find("outputs missing or incomplete after the launch: 'test -f") != std::string::npos)
      << report;
  EXPECT_NE(report.find("; re-running it"), std::string::npos) << report;
  EXPECT_NE(readFile(remote_dir / "logs/jobs.log").find(report), std::string::npos) << report;
  const std::string other = machine == "loop_a" ? "loop_b" : "loop_a";
  EXPECT_NE(remote.out.find("train_seed_2: attempt 2 of 2 on " + other), std::string::npos) << remote.out;
  EXPECT_NE(remote.out.find("train_seed_2: done on " + other), std::string::npos) << remote.out;
  // The machines keep nothing of a job once copied back, only the inputs and the failed attempt's files.
  for (const std::string work : { "work_loop_a", "work_loop_b" })
  {
    for (const auto& entry : fs::recursive_directory_iterator(dir_ / work))
    {
      const bool failed_attempt = work == "work_" + machine && entry.path().string().find("/seed_2/train/") != std::string::npos;
      EXPECT_FALSE(entry.is_regular_file() && entry.path().filename() != "best.pt" && !failed_attempt) << entry.path();
    }
  }

  const auto local = run("test_machines_local_" + tag, test_port_ + 11, false);
  ASSERT_EQ(local.exit_code, 0) << local.out << local.err;
  const fs::path local_dir = results_ / ("test_machines_local_" + tag);

  // Every file of the local run, in the same place; beyond them only the machines' files and the failure's logs.
  const auto local_files = filesOf(local_dir);
  const auto remote_files = filesOf(remote_dir);
  for (const auto& file : local_files)
    EXPECT_EQ(remote_files.count(file), 1u) << file;
  for (const auto& file : remote_files)
  {
    if (local_files.count(file) == 0)
    {
      EXPECT_TRUE(file.rfind("machines/", 0) == 0 || file == "logs/jobs.log" || file == "logs/train_seed_2.attempt1.log")
          << file;
    }
  }
  for (const char* seed : { "seed_1", "seed_2" })
  {
    const auto remote_rows = withoutWallTime(remote_dir / seed / "train/episodes.csv");
    EXPECT_EQ(remote_rows.size(), 4u) << seed;  // the header and 3 episodes
    EXPECT_EQ(remote_rows, withoutWallTime(local_dir / seed / "train/episodes.csv")) << seed;
  }
}

TEST_F(RunMachines, AnUnreachableMachineFailsTheRunBeforeAnyJob)
{
  writeMachines(freeLoopbackPort());  // nothing listens there
  writeFile(dir_ / "env_loader.sh", "#!/bin/sh\nexec \"$@\"\n");
  const auto r = run("test_machines_unreachable_" + std::to_string(::getpid()), test_port_ + 1, true, {}, 60.0);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("machine loop_a (root@127.0.0.1, SSH port"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unreachable over SSH"), std::string::npos) << r.err;
}

// machines.py: one message naming key, value and expectation; exit status 2; run.sh stops before set-up.
TEST_F(RunMachines, ABadMachinesFileIsRefusedWithKeyValueAndExpectation)
{
  const std::string good = "  - name: a\n    address: h\n    user: u\n    env_loader: /e\n    work_dir: /w\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
    { "machines:\n" + good + "    jobs: 0\n", "machines[0].jobs: 0: expected an integer >= 1" },
    { "machines:\n" + good + "    jobs: true\n", "machines[0].jobs: True: expected an integer >= 1" },
    { "machines:\n" + good + "    jobs: 1\n    job: 2\n", "machines[0].job: unknown key" },
    { "machines:\n" + good, "machines[0].jobs: missing (required)" },
    { "machines:\n" + good + "    jobs: 1\n" + good + "    jobs: 1\n", "machines[1].name: 'a': expected a name no other" },
    { "machines:\n" + good + "    jobs: 1\n    ssh_port: 70000\n", "machines[0].ssh_port: 70000: expected an integer in [1, 65535]" },
    { "attempts: 0\nmachines:\n" + good + "    jobs: 1\n", "attempts: 0: expected an integer in [1, 10]" },
    { "machines: []\n", "machines: []: expected a non-empty list" },
  };
  for (const auto& [text, message] : cases)
  {
    writeFile(dir_ / "bad.yaml", text);
    const auto r = runProcess({ "/bin/bash", kRepo + "/scripts/run.sh", "--machines", (dir_ / "bad.yaml").string() });
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_NE(r.err.find(message), std::string::npos) << text << r.err;
    EXPECT_EQ(r.out.find("set-up"), std::string::npos) << r.out;
  }
  const auto example = runProcess({ "/usr/bin/python3", kRepo + "/scripts/machines.py",
                                    kRepo + "/config/machines.example.yaml", (dir_ / "example").string() });
  EXPECT_EQ(example.exit_code, 0) << example.err;
  EXPECT_NE(readFile(dir_ / "example/lab1.launch").find("env-loader=\"/home/snake/catkin_ws/env_loader.sh\""),
            std::string::npos);
}

}  // namespace
