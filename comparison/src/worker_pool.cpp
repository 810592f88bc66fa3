#include "worker_pool.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <thread>

#include "multigoal/core/errors.h"

namespace multigoal::comparison {
namespace {

// A child's exit status for a job whose input or output was at fault (DataError, a file system
// error: a full disk), as the command's exit code 3; any other failure is 1.
constexpr int kDataFailure = 3;

void writeAll(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw DataError(path + ": write failed (" + std::strerror(errno) + ")");
    done += static_cast<std::size_t>(n);
  }
}

// In the child: the job, its text appended under the lock and on disk before the lock goes (a
// resume reads it); a failure's message goes to the parent through `report`, and the exit
// status says how it went.
[[noreturn]] void runChild(int fd, const std::string& path, std::size_t i,
                           const std::function<std::string(std::size_t)>& job, int report) {
  int code = 0;
  std::string message;
  try {
    const std::string text = job(i);
    ::flock(fd, LOCK_EX);
    writeAll(fd, text, path);  // one write per job: a job is in the file or not
    if (::fsync(fd) != 0) throw DataError(path + ": write failed (" + std::strerror(errno) + ")");
    ::flock(fd, LOCK_UN);
  } catch (const DataError& e) {
    message = e.what();
    code = kDataFailure;
  } catch (const std::filesystem::filesystem_error& e) {
    message = e.what();
    code = kDataFailure;
  } catch (const std::exception& e) {
    message = e.what();
    code = 1;
  }
  // Short (one line), so the pipe holds it whole until the parent reads it.
  if (!message.empty())
    (void)!::write(report, message.data(), std::min<std::size_t>(message.size(), 4000));
  ::_exit(code);
}

struct Running {
  std::size_t job;
  int report;  // the read end of the child's message pipe
};

std::string drain(int fd) {
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

}  // namespace

void runInWorkers(std::size_t count, int workers, const std::string& path,
                  const std::function<std::string(std::size_t)>& job,
                  const std::function<std::string(std::size_t)>& name,
                  const std::function<void(std::size_t done, bool force)>& tick) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) throw DataError(path + ": cannot be opened (" + std::strerror(errno) + ")");
  std::map<pid_t, Running> running;
  std::size_t next = 0, done = 0;
  std::string failure;
  bool data_failure = false;
  while ((next < count && failure.empty()) || !running.empty()) {
    while (failure.empty() && next < count && running.size() < static_cast<std::size_t>(workers)) {
      int pipe[2];
      if (::pipe2(pipe, O_CLOEXEC) != 0) {
        throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
      }
      const pid_t parent = ::getpid();
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) {
        ::close(pipe[0]);
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(3);  // the parent died before prctl
        runChild(fd, path, next, job, pipe[1]);
      }
      ::close(pipe[1]);
      running[pid] = {next++, pipe[0]};
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const Running r = running[pid];
      running.erase(pid);
      const std::string message = drain(r.report);
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        ++done;
      } else if (failure.empty()) {
        // The first failure is the one told (the others are often its consequences: a full
        // disk fails every worker that writes).
        data_failure = WIFEXITED(status) && WEXITSTATUS(status) == kDataFailure;
        failure = name(r.job) + ": " +
                  (WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                   : message.empty()   ? "failed"
                                       : message);
      }
      tick(done, true);
      continue;
    }
    tick(done, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::close(fd);
  if (!failure.empty()) {
    if (data_failure) throw DataError(failure);
    throw std::runtime_error(failure);
  }
}

}  // namespace multigoal::comparison
