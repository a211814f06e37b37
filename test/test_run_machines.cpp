// scripts/run.sh --machines end to end: this machine declared as a remote roslaunch <machine> reached over SSH on
// the loopback address (a throw-away sshd on a free port, generated host and client keys in a temp dir; ~/.ssh and
// the system's sshd config are never touched; one sshd per machine), a tiny main job through it compared with the
// same job run locally (the same text but the learning's floats, which agree within the cross-kernel tolerance), a node killed on the "remote" reported and re-run, and a machine that vanishes (its sshd and
// everything under it stopped with SIGSTOP) detected in time and its job re-run on the other. Also the machines
// file's validation. The runs write under a temporary directory only (run.sh --results-dir).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "learning_tolerance.h"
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

// The processes of this machine, by parent: /proc/<pid>/stat is "pid (comm) state ppid ...", comm may hold spaces.
std::map<pid_t, std::vector<pid_t>> childrenByParent()
{
  std::map<pid_t, std::vector<pid_t>> children;
  for (const auto& entry : fs::directory_iterator("/proc"))
  {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const std::string stat = readFile(entry.path() / "stat");
    const auto end = stat.rfind(')');
    if (end == std::string::npos)
      continue;
    std::stringstream rest(stat.substr(end + 1));
    char state = 0;
    pid_t parent = 0;
    rest >> state >> parent;
    children[parent].push_back(std::stoi(name));
  }
  return children;
}

// Every process under `root` (children, theirs, ...).
std::vector<pid_t> descendantsOf(pid_t root)
{
  const auto children = childrenByParent();
  std::vector<pid_t> found;
  std::vector<pid_t> pending = { root };
  while (!pending.empty())
  {
    const pid_t pid = pending.back();
    pending.pop_back();
    const auto it = children.find(pid);
    if (it == children.end())
      continue;
    for (const pid_t child : it->second)
    {
      found.push_back(child);
      pending.push_back(child);
    }
  }
  return found;
}

std::string commandLine(pid_t pid)
{
  std::string line = readFile("/proc/" + std::to_string(pid) + "/cmdline");
  std::replace(line.begin(), line.end(), '\0', ' ');
  return line;
}

// A process's state letter (R, S, T stopped, Z zombie...), 0 once it is gone.
char processState(pid_t pid)
{
  const std::string stat = readFile("/proc/" + std::to_string(pid) + "/stat");
  const auto end = stat.rfind(')');
  return end == std::string::npos || end + 2 >= stat.size() ? 0 : stat[end + 2];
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

// A CSV file's rows, each its cells, without its wall-time columns (the only ones that differ between two runs of
// a seed).
std::vector<std::vector<std::string>> withoutWallTime(const fs::path& csv)
{
  std::ifstream in(csv);
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);)
  {
    std::stringstream cells(line);
    std::vector<std::string> row;
    std::size_t column = 0;
    for (std::string cell; std::getline(cells, cell, ','); ++column)
    {
      if (rows.empty())
        keep.push_back(cell.find("wall") == std::string::npos);
      if (column < keep.size() && keep[column])
        row.push_back(cell);
    }
    rows.push_back(row);
  }
  return rows;
}

// Two trainings' episodes.csv rows (withoutWallTime): the same text but in the learning's columns (mean_loss,
// mean_max_q), which agree within the cross-kernel tolerance. A job over SSH does not inherit this process's
// environment: where the host sets OPENBLAS_CORETYPE, the loopback machine's libtorch runs other kernels.
void expectSameTraining(const std::vector<std::vector<std::string>>& remote_rows,
                        const std::vector<std::vector<std::string>>& local_rows)
{
  ASSERT_EQ(remote_rows.size(), local_rows.size());
  ASSERT_FALSE(remote_rows.empty());
  const std::vector<std::string>& header = remote_rows.front();
  ASSERT_EQ(header, local_rows.front());
  for (std::size_t r = 1; r < remote_rows.size(); ++r)
  {
    const std::vector<std::string>& remote = remote_rows[r];
    const std::vector<std::string>& local = local_rows[r];
    ASSERT_EQ(remote.size(), header.size()) << "episode row " << r;
    ASSERT_EQ(local.size(), header.size()) << "episode row " << r;
    for (std::size_t c = 0; c < header.size(); ++c)
    {
      const bool learning = header[c] == "mean_loss" || header[c] == "mean_max_q";
      if (!learning || remote[c] == local[c])  // also "nan" (no gradient step yet) on both
      {
        EXPECT_EQ(remote[c], local[c]) << header[c] << ", episode row " << r;
        continue;
      }
      const double a = std::stod(remote[c]), b = std::stod(local[c]);
      EXPECT_NEAR(a, b, snake_ddqn::test::learningTolerance(a, b)) << header[c] << ", episode row " << r;
    }
  }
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
    // A machine made to vanish: its processes killed (SIGKILL ends stopped ones too), then woken to die.
    for (const pid_t pid : stopped_)
    {
      ::kill(pid, SIGKILL);
      ::kill(pid, SIGCONT);
    }
    for (const pid_t pid : sshd_pids_)
    {
      ::kill(pid, SIGTERM);
      snake_ddqn::test::waitProcess(pid, 10.0);
    }
    fs::remove_all(dir_);
  }

  // Two throw-away sshds on 127.0.0.1, one per machine, the client's SSH configuration in dir_/home/.ssh (HOME for
  // the runs), and a machines file declaring this machine as the remotes "loop_a" and "loop_b".
  void startSshd()
  {
    for (const char* key : { "host_key", "client_key" })
    {
      const auto r = runProcess({ "/usr/bin/ssh-keygen", "-q", "-t", "ed25519", "-N", "", "-f", (dir_ / key).string() });
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    std::string host_key = readFile(dir_ / "host_key.pub");
    host_key = host_key.substr(0, host_key.rfind(' '));
    // roslaunch looks the host up without the port, then paramiko checks it with the port.
    std::string known_hosts = "127.0.0.1 " + host_key + "\n";
    fs::create_directories("/run/sshd");  // sshd's compiled-in privilege separation directory
    for (const std::string name : { "loop_a", "loop_b" })
    {
      const int ssh_port = freeLoopbackPort();
      const std::string port = std::to_string(ssh_port);
      const fs::path config = dir_ / ("sshd_" + name + ".config");
      writeFile(config, "ListenAddress 127.0.0.1\nPort " + port + "\nHostKey " + (dir_ / "host_key").string() +
                            "\nAuthorizedKeysFile " + (dir_ / "client_key.pub").string() + "\nPidFile " +
                            (dir_ / ("sshd_" + name + ".pid")).string() +
                            "\nUsePAM no\nPasswordAuthentication no\nKbdInteractiveAuthentication no\n"
                            "PermitRootLogin prohibit-password\nStrictModes no\n"
                            // Both loopback machines share this machine's home, where a login shell may take a
                            // lock (pyenv's rehash, run by ~/.bashrc in every SSH session here): one held by a
                            // session of the vanished loop_a, stopped and then killed, stalled loop_b's sessions
                            // for 60 s each and outlived the test. Two real hosts share no such lock: pyenv gives
                            // up its rehash at once instead of waiting.
                            "SetEnv PYENV_REHASH_TIMEOUT=0\n");
      const fs::path log = dir_ / ("sshd_" + name + ".log");
      sshd_pids_.push_back(
          snake_ddqn::test::startProcess({ "/usr/sbin/sshd", "-D", "-e", "-f", config.string() }, log.string()));
      for (int i = 0; i < 100 && !accepts(ssh_port); ++i)
        ::usleep(100000);
      ASSERT_TRUE(accepts(ssh_port)) << readFile(log);
      ssh_ports_.push_back(ssh_port);
      known_hosts += "[127.0.0.1]:" + port + " " + host_key + "\n";
    }
    writeFile(dir_ / "home/.ssh/known_hosts", known_hosts);
    writeFile(dir_ / "home/.ssh/config", "Host 127.0.0.1\n  User root\n  IdentityFile " + (dir_ / "client_key").string() +
                                             "\n  IdentitiesOnly yes\n  UserKnownHostsFile " +
                                             (dir_ / "home/.ssh/known_hosts").string() + "\n  StrictHostKeyChecking yes\n");
    writeFile(dir_ / "env_loader.sh", "#!/bin/sh\nexport PATH=/usr/bin:$PATH ROS_HOSTNAME=127.0.0.1 ROS_HOME=" +
                                          (dir_ / "remote_ros_home").string() + "\n. " SNAKE_DDQN_DEVEL_DIR
                                          "/setup.sh\nexec \"$@\"\n");
    fs::permissions(dir_ / "env_loader.sh", fs::perms::owner_all);
    writeMachines(ssh_ports_[0], ssh_ports_[1]);
  }

  // Two machines, loop_a and loop_b (SSH ports port_a, port_b), one job at once each: both this machine. `extra`:
  // more top-level settings.
  void writeMachines(int port_a, int port_b, const std::string& extra = "")
  {
    std::string text = "master_address: 127.0.0.1\nattempts: 2\n" + extra + "machines:\n";
    const std::vector<std::pair<std::string, int>> machines = { { "loop_a", port_a }, { "loop_b", port_b } };
    for (const auto& [name, port] : machines)
      text += "  - name: " + name + "\n    address: 127.0.0.1\n    user: root\n    ssh_port: " + std::to_string(port) +
              "\n    env_loader: " + (dir_ / "env_loader.sh").string() + "\n    jobs: 1\n    work_dir: " +
              (dir_ / ("work_" + name)).string() + "\n";
    writeFile(dir_ / "machines.yaml", text);
  }

  // The command line of the tiny main job: scripts/run.sh with the test's HOME and login name, `environment`
  // (NAME=VALUE), its results in dir_/results, and --machines dir_/machines.yaml if `on_machines`; seeds 1 and 2
  // and the baselines, or `seeds`; `extra`: more of run.sh's options.
  std::vector<std::string> runCommand(const std::string& name, int first_port, bool on_machines,
                                      const std::vector<std::string>& environment = {},
                                      const std::string& seeds = "1 2", const std::vector<std::string>& extra = {})
  {
    std::vector<std::string> args = { "/usr/bin/env", "-u", "SSH_AUTH_SOCK", "HOME=" + (dir_ / "home").string(),
                                      "USER=" + kClientUser, "LOGNAME=" + kClientUser };
    args.insert(args.end(), environment.begin(), environment.end());
    const std::vector<std::string> options = { "/bin/bash", kRepo + "/scripts/run.sh", "--seeds", seeds, "--episodes", "3",
                                               "--eval-episodes", "2", "--skip-setup", "--run", name, "--first-port",
                                               std::to_string(first_port), "--results-dir", results_.string() };
    args.insert(args.end(), options.begin(), options.end());
    args.insert(args.end(), extra.begin(), extra.end());
    if (on_machines)
    {
      args.push_back("--machines");
      args.push_back((dir_ / "machines.yaml").string());
    }
    return args;
  }

  ProcessResult run(const std::string& name, int first_port, bool on_machines,
                    const std::vector<std::string>& environment = {}, double timeout = 600.0,
                    const std::vector<std::string>& extra = {})
  {
    return runProcess(runCommand(name, first_port, on_machines, environment, "1 2", extra), timeout);
  }

  fs::path dir_;
  fs::path results_;  // dir_/results: the runs' directories
  int test_port_ = 0;
  std::vector<int> ssh_ports_;
  std::vector<pid_t> sshd_pids_;
  std::set<pid_t> stopped_;  // processes the test stopped with SIGSTOP
};

TEST_F(RunMachines, LoopbackMachineGivesALocalRunsResultsAndReRunsAKilledJob)
{
  ASSERT_NO_FATAL_FAILURE(startSshd());
  const std::string tag = std::to_string(::getpid());
  // Two --overrides, merged in order: the second's epsilon decay replaces the first's, the first's other key stays.
  // (Not a shorter episode cap: the job killed below must still be running when it registers.)
  writeFile(dir_ / "decay_10000.yaml", "agent:\n  epsilon_decay_steps: 10000\ntraining:\n  rolling_window: 10\n");
  writeFile(dir_ / "decay_5000.yaml", "agent:\n  epsilon_decay_steps: 5000\n");
  const std::vector<std::string> overrides = { "--overrides", (dir_ / "decay_10000.yaml").string(), "--overrides",
                                               (dir_ / "decay_5000.yaml").string() };
  // The masters' ports follow the test port: the remote run's, then the local run's.
  const auto remote = run("test_machines_remote_" + tag, test_port_ + 1, true,
                          { "SNAKE_DDQN_FAULT_KILL=train_seed_2:/train_node" }, 600.0, overrides);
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

  const auto local = run("test_machines_local_" + tag, test_port_ + 11, false, {}, 600.0, overrides);
  ASSERT_EQ(local.exit_code, 0) << local.out << local.err;
  const fs::path local_dir = results_ / ("test_machines_local_" + tag);
  const auto local_table = withoutWallTime(local_dir / "table2.csv");
  // The run's merge of the two files, and what the trainings ran with: after each episode epsilon is
  // 1 - 0.9 x total steps / 5000 (Table I's 1.0 to 0.1 over the second file's decay; the first's 10000 or the
  // default 20000 leave it nearer 1).
  EXPECT_EQ(readFile(local_dir / "overrides.yaml"),
            "agent:\n  epsilon_decay_steps: 5000\ntraining:\n  rolling_window: 10\n");
  for (const char* seed : { "seed_1", "seed_2" })
  {
    SCOPED_TRACE(seed);
    const auto rows = withoutWallTime(local_dir / seed / "train/episodes.csv");
    ASSERT_EQ(rows.size(), 4u);
    const auto column = [&](const std::string& name) {
      return static_cast<std::size_t>(std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin());
    };
    const std::size_t total_steps = column("total_steps"), epsilon = column("epsilon");
    ASSERT_LT(total_steps, rows[0].size());
    ASSERT_LT(epsilon, rows[0].size());
    for (std::size_t r = 1; r < rows.size(); ++r)
      EXPECT_NEAR(std::stod(rows[r][epsilon]), 1.0 - 0.9 * std::stod(rows[r][total_steps]) / 5000.0, 1e-6)
          << "episode row " << r;
  }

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
    SCOPED_TRACE(seed);
    const auto remote_rows = withoutWallTime(remote_dir / seed / "train/episodes.csv");
    EXPECT_EQ(remote_rows.size(), 4u);  // the header and 3 episodes
    expectSameTraining(remote_rows, withoutWallTime(local_dir / seed / "train/episodes.csv"));
  }

  // The same run again: refused without --resume, and with other arguments; with --resume only the job whose
  // output is missing (the heuristic's evaluation, removed here) runs again, the trainings are kept as they are.
  const std::string name = "test_machines_local_" + tag;
  const auto again = runProcess(runCommand(name, test_port_ + 11, false, {}, "1 2", overrides), 60.0);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("already exists: choose another --run name, or --resume to finish it"), std::string::npos)
      << again.err;
  std::vector<std::string> resume = overrides;
  resume.push_back("--resume");
  const auto changed = runProcess(runCommand(name, test_port_ + 11, false, {}, "1", resume), 60.0);
  EXPECT_EQ(changed.exit_code, 2);
  EXPECT_NE(changed.err.find("--resume: " + local_dir.string() + " was started with '--seeds 1 2 "), std::string::npos)
      << changed.err;
  const auto trained = fs::last_write_time(local_dir / "seed_1/train/episodes.csv");
  fs::remove_all(local_dir / "baselines/eval/heuristic");
  const auto resumed = runProcess(runCommand(name, test_port_ + 11, false, {}, "1 2", resume), 600.0);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  EXPECT_NE(resumed.out.find("[run] resuming " + local_dir.string()), std::string::npos) << resumed.out;
  EXPECT_EQ(fs::last_write_time(local_dir / "seed_1/train/episodes.csv"), trained);
  EXPECT_TRUE(fs::exists(local_dir / "baselines/eval/heuristic/table.csv"));
  EXPECT_EQ(withoutWallTime(local_dir / "table2.csv"), local_table);  // the same episodes evaluated again
}

// A lab host that vanishes mid-job without closing its connections: loop_a's sshd and everything under it (the job's
// SSH session, its roslaunch child and nodes, any check in progress) stopped with SIGSTOP as soon as a node of a
// job runs there. With a check every 5 s and a limit of 2 x 5 s the job must be reported within 5 x (2 + 2) + 10 =
// 30 s (the bound run.sh --help gives; 80 s with the defaults), loop_a taken out, the job re-run on loop_b, the run
// complete, and no master of the run left listening. One seed, no baselines: two jobs, the training first (loop_a's
// slot comes first), then its evaluation, which would go to loop_a too were it not lost.
TEST_F(RunMachines, AVanishedMachineIsDetectedAndItsJobReRunElsewhere)
{
  ASSERT_NO_FATAL_FAILURE(startSshd());
  const int interval = 5, count = 2;
  writeMachines(ssh_ports_[0], ssh_ports_[1],
                "keepalive_interval: " + std::to_string(interval) + "\nkeepalive_count: " + std::to_string(count) + "\n");
  const std::string name = "test_machines_vanish_" + std::to_string(::getpid());
  const int first_port = test_port_ + 21;
  const fs::path console = dir_ / "vanish_console.log";
  const pid_t run_pid =
      snake_ddqn::test::startProcess(runCommand(name, first_port, true, {}, "1", { "--no-baselines" }), console.string());
  const pid_t loop_a = sshd_pids_[0];

  // A node of one of the snake_ddqn launch files running under loop_a's sshd.
  const auto until = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  bool node_there = false;
  while (!node_there && std::chrono::steady_clock::now() < until && processState(run_pid) != 'Z')
  {
    for (const pid_t pid : descendantsOf(loop_a))
    {
      const std::string command = commandLine(pid);
      node_there = node_there || command.find("snake_ddqn/train_node") != std::string::npos ||
                   command.find("snake_ddqn/evaluate_node") != std::string::npos;
    }
    ::usleep(50000);
  }
  ASSERT_TRUE(node_there) << readFile(console);
  ASSERT_EQ(::kill(loop_a, SIGSTOP), 0);
  stopped_.insert(loop_a);
  for (int pass = 0; pass < 5; ++pass)  // stopped processes fork no more: a few passes catch them all
  {
    for (const pid_t pid : descendantsOf(loop_a))
    {
      if (stopped_.insert(pid).second)
        ::kill(pid, SIGSTOP);
    }
    ::usleep(20000);
  }
  const auto stopped_at = std::chrono::steady_clock::now();

  const std::string failed = "failed on machine loop_a (attempt 1 of 2): host lost: no answer for ";
  double detected_after = -1.0;
  while (processState(run_pid) != 'Z' && std::chrono::steady_clock::now() - stopped_at < std::chrono::minutes(3))
  {
    if (readFile(console).find(failed) != std::string::npos)
    {
      detected_after = std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped_at).count();
      break;
    }
    ::usleep(100000);
  }
  const auto result = snake_ddqn::test::waitProcess(run_pid, 600.0);
  const std::string out = readFile(console);
  std::cout << "[ vanish   ] detected " << detected_after << " s after SIGSTOP\n";
  RecordProperty("detected_after_s", std::to_string(detected_after));
  ASSERT_GE(detected_after, 0.0) << out;
  EXPECT_LE(detected_after, interval * (count + 2) + 10.0) << out;
  EXPECT_LT(detected_after, 120.0) << out;
  // Not before the limit (counted from the start of the last check that succeeded, at most one interval before the
  // stop; bash's SECONDS count whole seconds): one check missed is no loss.
  EXPECT_GE(detected_after, interval * (count - 1) - 1.0) << out;
  EXPECT_EQ(result.exit_code, 0) << out;

  // Reported with job, machine and reason: "[run] job J failed on machine loop_a (...): host lost: no answer for
  // N s (limit 10 s, a check every 5 s): [nodes not answering: ...; ]no answer over SSH: ...; re-running it", then
  // loop_a taken out.
  const auto at = out.find(failed);
  const auto line_start = out.rfind("[run] job ", at);
  ASSERT_NE(line_start, std::string::npos) << out;
  const std::string report = out.substr(line_start, out.find('\n', at) - line_start);
  const std::string job = report.substr(10, report.find(' ', 10) - 10);
  EXPECT_NE(report.find(" s (limit 10 s, a check every 5 s): "), std::string::npos) << report;
  EXPECT_NE(report.find("no answer over SSH"), std::string::npos) << report;
  EXPECT_NE(report.find("; re-running it"), std::string::npos) << report;
  const fs::path run_dir = results_ / name;
  EXPECT_NE(readFile(run_dir / "logs/jobs.log").find(report.substr(6)), std::string::npos) << report;
  EXPECT_NE(out.find("machine loop_a is lost: no more jobs go there in this run"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(run_dir / "machines/lost/loop_a"));
  EXPECT_NE(readFile(run_dir / "logs" / (job + ".attempt1.log")).find("[watchdog] no answer for "), std::string::npos);
  EXPECT_NE(out.find(job + ": attempt 2 of 2 on loop_b"), std::string::npos) << out;
  EXPECT_NE(out.find(job + ": done on loop_b"), std::string::npos) << out;
  EXPECT_EQ(out.find("on loop_a", out.find('\n', at)), std::string::npos) << "a job went to the lost machine:\n" << out;

  // Complete: the training's episodes and checkpoints, the evaluation's summaries, Table II.
  EXPECT_EQ(withoutWallTime(run_dir / "seed_1/train/episodes.csv").size(), 4u);  // the header and 3 episodes
  for (const char* file : { "train/latest.pt", "train/best.pt", "eval/checkpoint/table.csv" })
    EXPECT_TRUE(fs::exists(run_dir / "seed_1" / file)) << file;
  for (const char* terrain : { "concrete", "default", "metallic", "mud", "wooden" })
    EXPECT_TRUE(fs::exists(run_dir / "seed_1/eval/checkpoint" / (std::string(terrain) + "_summary.csv"))) << terrain;
  EXPECT_TRUE(fs::exists(run_dir / "table2.csv")) << out;
  // The lost job's roslaunch was stopped with its master and rosout: no master of the run (one port per job) is
  // left listening.
  for (int port = first_port + 1; port <= first_port + 2; ++port)
    EXPECT_FALSE(accepts(port)) << "port " << port;

  // Nothing left behind: the stopped processes killed (TearDown does it too, should an assertion stop the test).
  for (const pid_t pid : stopped_)
  {
    ::kill(pid, SIGKILL);
    ::kill(pid, SIGCONT);
  }
  snake_ddqn::test::waitProcess(loop_a, 10.0);
  sshd_pids_.erase(sshd_pids_.begin());
  for (int i = 0; i < 100; ++i)
  {
    bool alive = false;
    for (const pid_t pid : stopped_)
      alive = alive || (processState(pid) != 0 && processState(pid) != 'Z');
    if (!alive)
      break;
    ::usleep(100000);
  }
  for (const pid_t pid : stopped_)
    EXPECT_TRUE(processState(pid) == 0 || processState(pid) == 'Z') << pid << " " << commandLine(pid);
  stopped_.clear();
}

TEST_F(RunMachines, AnUnreachableMachineFailsTheRunBeforeAnyJob)
{
  const int port = freeLoopbackPort();  // nothing listens there
  writeMachines(port, port);
  writeFile(dir_ / "env_loader.sh", "#!/bin/sh\nexec \"$@\"\n");
  const auto r = run("test_machines_unreachable_" + std::to_string(::getpid()), test_port_ + 1, true, {}, 60.0);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("machine loop_a (root@127.0.0.1, SSH port"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unreachable over SSH"), std::string::npos) << r.err;
}

// --overrides files that cannot be merged (one is a list, not run sections): the merge names the file, run.sh exits
// with status 2 and leaves no run directory behind (a second try with the same --run is not refused as existing).
TEST_F(RunMachines, OverridesThatCannotBeMergedLeaveNoRunDirectory)
{
  writeFile(dir_ / "good.yaml", "training:\n  episodes: 3\n");
  writeFile(dir_ / "list.yaml", "- training\n");
  const auto r = runProcess(runCommand("test_bad_overrides", test_port_ + 1, false, {}, "1",
                                       { "--overrides", (dir_ / "good.yaml").string(), "--overrides",
                                         (dir_ / "list.yaml").string() }),
                            60.0);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find((dir_ / "list.yaml").string() + ": expected a mapping of run sections at the top level"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(results_ / "test_bad_overrides"));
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
    { "keepalive_interval: 0\nmachines:\n" + good + "    jobs: 1\n", "keepalive_interval: 0: expected an integer in [1, 60]" },
    { "keepalive_count: 2.5\nmachines:\n" + good + "    jobs: 1\n", "keepalive_count: 2.5: expected an integer in [1, 10]" },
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

// Without keepalive_interval and keepalive_count a vanished host is detected within the 2 minutes asked for: the
// defaults (10 s, 5) in machines.tsv, and their bound keepalive_interval x (keepalive_count + 2) + 10 s = 80 s, as
// run.sh --help and config/machines.example.yaml give it.
TEST_F(RunMachines, TheDefaultLimitsDetectAVanishedHostWithinTwoMinutes)
{
  writeFile(dir_ / "minimal.yaml",
            "machines:\n  - name: a\n    address: h\n    user: u\n    env_loader: /e\n    jobs: 1\n    work_dir: /w\n");
  const auto r = runProcess({ "/usr/bin/python3", kRepo + "/scripts/machines.py", (dir_ / "minimal.yaml").string(),
                              (dir_ / "minimal").string() });
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::map<std::string, int> limits;
  std::stringstream tsv(readFile(dir_ / "minimal/machines.tsv"));
  for (std::string key, value; std::getline(tsv, key, '\t') && std::getline(tsv, value);)
  {
    if (key.rfind("keepalive_", 0) == 0)
      limits[key] = std::stoi(value);
  }
  EXPECT_EQ(limits["keepalive_interval"], 10);
  EXPECT_EQ(limits["keepalive_count"], 5);
  EXPECT_LE(limits["keepalive_interval"] * (limits["keepalive_count"] + 2) + 10, 120);
  const auto help = runProcess({ "/bin/bash", kRepo + "/scripts/run.sh", "--help" });
  EXPECT_NE(help.out.find("within keepalive_interval x (keepalive_count + 2) + 10 s (defaults 10 s and 5: 80 s"),
            std::string::npos)
      << help.out;
  const std::string example = readFile(kRepo + "/config/machines.example.yaml");
  EXPECT_NE(example.find("keepalive_interval: 10 "), std::string::npos);
  EXPECT_NE(example.find("keepalive_count: 5 "), std::string::npos);
}

}  // namespace
