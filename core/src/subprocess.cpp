#include "demcheck/core/subprocess.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <thread>

extern char** environ;

namespace demcheck {

namespace {
constexpr auto kPollInterval = std::chrono::milliseconds(5);
constexpr auto kGraceAfterTerm = std::chrono::milliseconds(500);
}  // namespace

std::string find_in_path(const std::string& program) {
  if (program.find('/') != std::string::npos)  // a path: made absolute, the child runs in another folder
    return access(program.c_str(), X_OK) == 0 ? std::filesystem::absolute(program).string() : "";
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    struct stat st {};
    if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return "";
}

ProcessResult run_process(const std::vector<std::string>& argv, const std::string& work_dir,
                          const std::string& log_path, double timeout_seconds,
                          const std::vector<std::string>& extra_environment) {
  ProcessResult result;
  // Absolute before the child changes into work_dir: a relative log path would otherwise resolve
  // inside work_dir, fail to open, and leave the child writing to our own stdout.
  const std::string log_file = std::filesystem::absolute(log_path).string();
  result.log_path = log_file;
  const std::string binary = find_in_path(argv.at(0));
  if (binary.empty()) return result;

  std::vector<std::string> environment;
  for (char** e = environ; *e != nullptr; ++e) environment.emplace_back(*e);
  environment.insert(environment.end(), extra_environment.begin(), extra_environment.end());
  std::vector<char*> args, envp;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (const std::string& e : environment) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);

  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return result;
  if (pid == 0) {
    setpgid(0, 0);  // its own process group, so a timeout kills its children too
    if (chdir(work_dir.c_str()) != 0) _exit(127);
    const int log = open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log < 0) _exit(126);  // no log, no run: never write into the caller's output
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    close(log);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    execve(binary.c_str(), args.data(), envp.data());
    _exit(127);
  }
  setpgid(pid, pid);
  result.started = true;
  int status = 0;
  const auto deadline = start + std::chrono::duration<double>(timeout_seconds);
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      result.timed_out = true;
      kill(-pid, SIGTERM);
      std::this_thread::sleep_for(kGraceAfterTerm);
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(kPollInterval);
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

std::string describe_failure(const ProcessResult& r, const std::string& what) {
  std::ostringstream out;
  if (!r.started) out << what << " could not be started";
  else if (r.timed_out) out << what << " timed out after " << r.wall_seconds << " s";
  else if (r.signal != 0) out << what << " was killed by signal " << r.signal << " (" << strsignal(r.signal) << ")";
  else out << what << " exited with code " << r.exit_code;
  out << "; log: " << r.log_path;
  return out.str();
}

}  // namespace demcheck
