#include "swarmnet/experiment/detail/worker-processes.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarmnet::sweep {
namespace {

struct Child {
  pid_t pid = -1;
  int fd = -1;  // read end of the child's pipe; -1 once at EOF
  size_t index = 0;
  std::string buffer;
};

bool WriteAll(int fd, const std::string& data) {
  size_t off = 0;
  while (off < data.size()) {
    const ssize_t n = write(fd, data.data() + off, data.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    off += static_cast<size_t>(n);
  }
  return true;
}

int WaitFor(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

// The child's whole life. Never returns.
[[noreturn]] void ChildMain(int fd, pid_t parent, const results::RunSpec& spec, const RunFn& run_fn,
                            const std::string& version) {
#ifdef __linux__
  // A parent killed with -9 takes its workers with it instead of leaving
  // them to finish runs nobody will record.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);
#else
  (void)parent;
#endif
  int code = 0;
  try {
    const std::string json = results::ToJson(GuardedRun(spec, run_fn, version));
    code = WriteAll(fd, json) ? 0 : 3;
  } catch (...) {
    code = 4;  // could not even build the record (out of memory)
  }
  close(fd);
  std::fflush(nullptr);  // what run_fn printed; _exit does not flush stdio
  _exit(code);
}

// Kills and reaps whatever is still running when the parent leaves early.
class ChildGuard {
 public:
  explicit ChildGuard(std::vector<Child>& children) : children_(children) {}
  ~ChildGuard() {
    for (Child& c : children_) {
      if (c.fd >= 0) close(c.fd);
      kill(c.pid, SIGKILL);
      WaitFor(c.pid);
    }
  }
  ChildGuard(const ChildGuard&) = delete;
  ChildGuard& operator=(const ChildGuard&) = delete;

 private:
  std::vector<Child>& children_;
};

Child Spawn(const std::vector<results::RunSpec>& specs, size_t index, const RunFn& run_fn,
            const std::string& version) {
  int fds[2];
  if (pipe(fds) != 0)
    throw std::runtime_error(std::string("sweep: cannot create a pipe: ") + std::strerror(errno));
  // Buffered output would otherwise be written twice, by parent and child.
  std::fflush(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    const int err = errno;
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error(std::string("sweep: cannot fork a worker: ") + std::strerror(err));
  }
  if (pid == 0) {
    close(fds[0]);
    ChildMain(fds[1], parent, specs[index], run_fn, version);
  }
  close(fds[1]);
  return Child{pid, fds[0], index, {}};
}

results::RunRecord Finish(const results::RunSpec& spec, const Child& child, int status) {
  const bool clean_exit = status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!clean_exit || child.buffer.empty()) {
    if (status == -1) return results::FailedRecord(spec, "worker status lost (waitpid failed)");
    return results::FailedRecord(spec, DescribeWorkerDeath(status));
  }
  try {
    return results::RunRecordFromJson(child.buffer);
  } catch (const std::exception& e) {
    return results::FailedRecord(spec, std::string("worker sent a bad record: ") + e.what());
  }
}

}  // namespace

std::string DescribeWorkerDeath(int wait_status) {
  if (WIFSIGNALED(wait_status)) {
    const int sig = WTERMSIG(wait_status);
    const char* name = strsignal(sig);
    return "worker died: signal " + std::to_string(sig) +
           (name != nullptr ? " (" + std::string(name) + ")" : std::string());
  }
  if (WIFEXITED(wait_status))
    return "worker exited with status " + std::to_string(WEXITSTATUS(wait_status)) +
           " without a record";
  return "worker stopped for an unknown reason (wait status " + std::to_string(wait_status) + ")";
}

void RunInWorkerProcesses(const std::vector<results::RunSpec>& specs,
                          const std::vector<size_t>& indices, int jobs, const RunFn& run_fn,
                          const std::string& swarmnet_version, const ResultFn& on_result) {
  if (jobs < 1) throw std::invalid_argument("sweep: jobs must be at least 1");
  std::vector<Child> active;
  ChildGuard guard(active);
  size_t next = 0;
  std::vector<pollfd> polls;
  char chunk[65536];
  while (next < indices.size() || !active.empty()) {
    while (active.size() < static_cast<size_t>(jobs) && next < indices.size())
      active.push_back(Spawn(specs, indices[next++], run_fn, swarmnet_version));

    polls.clear();
    for (const Child& c : active) polls.push_back({c.fd, POLLIN, 0});
    if (poll(polls.data(), polls.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("sweep: poll failed: ") + std::strerror(errno));
    }
    for (size_t i = 0; i < polls.size(); ++i) {
      if (polls[i].revents == 0) continue;
      Child& c = active[i];
      const ssize_t n = read(c.fd, chunk, sizeof chunk);
      if (n > 0) {
        c.buffer.append(chunk, static_cast<size_t>(n));
      } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
        close(c.fd);  // EOF (or a broken pipe): the child is done writing
        c.fd = -1;
      }
    }
    // Reap the finished ones, then report: on_result may throw, and by then
    // the child is no longer the guard's to kill.
    for (size_t i = 0; i < active.size();) {
      if (active[i].fd >= 0) {
        ++i;
        continue;
      }
      Child done = std::move(active[i]);
      active.erase(active.begin() + static_cast<std::ptrdiff_t>(i));
      const int status = WaitFor(done.pid);
      on_result(done.index, Finish(specs[done.index], done, status));
    }
  }
}

}  // namespace swarmnet::sweep
