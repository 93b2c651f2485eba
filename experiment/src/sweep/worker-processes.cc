#include "swarmnet/experiment/detail/worker-processes.h"

#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace swarmnet::sweep {
namespace {

// The pool's two messages over one stream socket per worker, both in the
// machine's byte order (the two ends are forks of one program):
//   coordinator -> worker: an 8-byte spec index, "run this one"; shutting
//     down its sending side means "no more runs", and the worker leaves;
//   worker -> coordinator: an 8-byte length, then that many bytes of
//     the record's encoding (RecordCodec), once per index received.
constexpr size_t kHeader = sizeof(uint64_t);

struct Worker {
  pid_t pid = -1;
  int fd = -1;                  // the coordinator's end of the socket; -1 once at EOF
  std::optional<size_t> index;  // the spec it is running
  std::string buffer;           // bytes of the current reply so far
};

bool WriteAll(int fd, const char* data, size_t size) {
  size_t off = 0;
  while (off < size) {
    // MSG_NOSIGNAL: a worker that died leaves EPIPE here, not SIGPIPE.
    const ssize_t n = send(fd, data + off, size - off, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    off += static_cast<size_t>(n);
  }
  return true;
}

// false on EOF or error before `size` bytes.
bool ReadAll(int fd, char* data, size_t size) {
  size_t off = 0;
  while (off < size) {
    const ssize_t n = read(fd, data + off, size - off);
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

// A worker's whole life: run the indices it is sent, one at a time, each in
// GuardedRun (a fresh Simulation per run: nothing of one run is reused by
// the next), until the coordinator says stop. Never returns.
[[noreturn]] void WorkerMain(int fd, pid_t parent, const std::vector<results::RunSpec>& specs,
                             const RunFn& run_fn, const std::string& version,
                             const RecordCodec& codec) {
#ifdef __linux__
  // A coordinator killed with -9 takes its workers with it instead of
  // leaving them to finish runs nobody will record.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);
#else
  (void)parent;
#endif
  for (;;) {
    uint64_t index = 0;
    if (!ReadAll(fd, reinterpret_cast<char*>(&index), sizeof index)) break;  // stop
    if (index >= specs.size()) _exit(5);  // cannot happen: the coordinator sent it
    int code = 0;
    try {
      const std::string payload = codec.encode(GuardedRun(specs[index], run_fn, version));
      const uint64_t size = payload.size();
      if (!WriteAll(fd, reinterpret_cast<const char*>(&size), sizeof size) ||
          !WriteAll(fd, payload.data(), payload.size()))
        code = 3;
    } catch (...) {
      code = 4;  // could not even build the record (out of memory)
    }
    std::fflush(nullptr);  // what run_fn printed; _exit does not flush stdio
    if (code != 0) _exit(code);
  }
  close(fd);
  std::fflush(nullptr);
  _exit(0);
}

// Kills and reaps whatever is still running when the coordinator leaves
// early (on_result threw, a fork failed).
class WorkerGuard {
 public:
  explicit WorkerGuard(std::vector<Worker>& workers) : workers_(workers) {}
  ~WorkerGuard() {
    for (Worker& w : workers_) {
      if (w.fd >= 0) close(w.fd);
      kill(w.pid, SIGKILL);
      WaitFor(w.pid);
    }
  }
  WorkerGuard(const WorkerGuard&) = delete;
  WorkerGuard& operator=(const WorkerGuard&) = delete;

 private:
  std::vector<Worker>& workers_;
};

Worker Spawn(const std::vector<results::RunSpec>& specs, const std::vector<Worker>& others,
             const RunFn& run_fn, const std::string& version, const RecordCodec& codec) {
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM, 0, fds) != 0)
    throw std::runtime_error(std::string("sweep: cannot create a socket pair: ") +
                             std::strerror(errno));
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
    // The other workers' sockets: held open here, a worker told to stop
    // would never see the end of its input.
    for (const Worker& w : others)
      if (w.fd >= 0) close(w.fd);
    WorkerMain(fds[1], parent, specs, run_fn, version, codec);
  }
  close(fds[1]);
  Worker w;
  w.pid = pid;
  w.fd = fds[0];
  return w;
}

// Hands `index` to the worker. A worker that died in the meantime is found
// at its EOF, with `index` as the run it was given.
void Assign(Worker& w, size_t index) {
  w.index = index;
  w.buffer.clear();
  const uint64_t message = index;
  (void)WriteAll(w.fd, reinterpret_cast<const char*>(&message), sizeof message);
}

// The reply in w.buffer, once it is whole.
std::optional<std::string_view> WholeReply(const Worker& w) {
  if (w.buffer.size() < kHeader) return std::nullopt;
  uint64_t size = 0;
  std::memcpy(&size, w.buffer.data(), sizeof size);
  if (w.buffer.size() - kHeader < size) return std::nullopt;
  return std::string_view(w.buffer).substr(kHeader, static_cast<size_t>(size));
}

results::RunRecord Decode(const results::RunSpec& spec, std::string_view payload,
                          const RecordCodec& codec) {
  try {
    return codec.decode(payload);
  } catch (const std::exception& e) {
    return results::FailedRecord(spec, std::string("worker sent a bad record: ") + e.what());
  }
}

}  // namespace

RecordCodec BinaryRecordCodec() {
  return {.encode = [](const results::RunRecord& r) { return results::EncodeRunRecord(r); },
          .decode = [](std::string_view s) { return results::DecodeRunRecord(s); }};
}

RecordCodec JsonRecordCodec() {
  return {.encode = [](const results::RunRecord& r) { return results::ToJson(r); },
          .decode = [](std::string_view s) { return results::RunRecordFromJson(s); }};
}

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
                          const std::string& swarmnet_version, const ResultFn& on_result,
                          const RecordCodec& codec) {
  if (jobs < 1) throw std::invalid_argument("sweep: jobs must be at least 1");
  std::vector<Worker> workers;
  WorkerGuard guard(workers);
  size_t next = 0;
  // The pool: forked once each, here, and replaced only when one dies.
  const size_t size = std::min(static_cast<size_t>(jobs), indices.size());
  for (size_t i = 0; i < size; ++i) {
    workers.push_back(Spawn(specs, workers, run_fn, swarmnet_version, codec));
    Assign(workers.back(), indices[next++]);
  }
  std::vector<pollfd> polls;
  char chunk[65536];
  while (!workers.empty()) {
    polls.clear();
    for (const Worker& w : workers) polls.push_back({w.fd, POLLIN, 0});
    if (poll(polls.data(), polls.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("sweep: poll failed: ") + std::strerror(errno));
    }
    // Read what arrived; a worker whose reply is whole gets its next run
    // at once (it computes while this process decodes and writes), or is
    // told to stop.
    std::vector<std::pair<size_t, std::string>> replies;  // (spec index, payload)
    for (size_t i = 0; i < polls.size(); ++i) {
      if (polls[i].revents == 0) continue;
      Worker& w = workers[i];
      const ssize_t n = read(w.fd, chunk, sizeof chunk);
      if (n > 0) {
        w.buffer.append(chunk, static_cast<size_t>(n));
      } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
        close(w.fd);  // EOF (or a broken socket): the worker is gone or leaving
        w.fd = -1;
        continue;
      }
      if (!w.index) continue;
      if (const auto reply = WholeReply(w)) {
        replies.emplace_back(*w.index, std::string(*reply));
        w.index.reset();
        w.buffer.clear();
        if (next < indices.size())
          Assign(w, indices[next++]);
        else
          shutdown(w.fd, SHUT_WR);  // no more runs: it leaves, and its EOF follows
      }
    }
    // Workers at EOF: reaped; one that was running a spec died without its
    // record (a signal, abort(), exit()), which becomes a failed record, and
    // a replacement takes the next spec. Reaped before on_result, which may
    // throw: by then the worker is no longer the guard's to kill.
    std::vector<std::pair<size_t, results::RunRecord>> failed;
    for (size_t i = 0; i < workers.size();) {
      if (workers[i].fd >= 0) {
        ++i;
        continue;
      }
      Worker gone = std::move(workers[i]);
      workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(i));
      const int status = WaitFor(gone.pid);
      if (!gone.index) continue;  // stopped when told to
      const results::RunSpec& spec = specs[*gone.index];
      failed.emplace_back(*gone.index,
                          status == -1
                              ? results::FailedRecord(spec, "worker status lost (waitpid failed)")
                              : results::FailedRecord(spec, DescribeWorkerDeath(status)));
      if (next < indices.size()) {
        workers.push_back(Spawn(specs, workers, run_fn, swarmnet_version, codec));
        Assign(workers.back(), indices[next++]);
      }
    }
    for (auto& [index, payload] : replies) on_result(index, Decode(specs[index], payload, codec));
    for (auto& [index, record] : failed) on_result(index, std::move(record));
  }
}

}  // namespace swarmnet::sweep
