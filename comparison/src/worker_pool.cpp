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
#include <map>
#include <stdexcept>
#include <thread>

namespace multigoal::comparison {
namespace {

void writeAll(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

// In the child: the job, its text appended under the lock; the exit status says how it went.
[[noreturn]] void runChild(int fd, const std::string& path, std::size_t i,
                           const std::function<std::string(std::size_t)>& job,
                           const std::function<std::string(std::size_t)>& name,
                           const std::string& prefix) {
  int code = 0;
  try {
    const std::string text = job(i);
    ::flock(fd, LOCK_EX);
    writeAll(fd, text, path);  // one write per job: a job is in the file or not
    ::flock(fd, LOCK_UN);
  } catch (const std::exception& e) {
    const std::string line = prefix + ": " + name(i) + ": " + e.what() + "\n";
    (void)!::write(STDERR_FILENO, line.data(), line.size());
    code = 1;
  }
  ::_exit(code);
}

}  // namespace

void runInWorkers(std::size_t count, int workers, const std::string& path,
                  const std::function<std::string(std::size_t)>& job,
                  const std::function<std::string(std::size_t)>& name, const std::string& prefix,
                  const std::function<void(std::size_t done, bool force)>& tick) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  std::map<pid_t, std::size_t> running;  // pid -> job
  std::size_t next = 0, done = 0;
  std::string failure;
  while ((next < count && failure.empty()) || !running.empty()) {
    while (failure.empty() && next < count && running.size() < static_cast<std::size_t>(workers)) {
      const pid_t parent = ::getpid();
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(3);  // the parent died before prctl
        runChild(fd, path, next, job, name, prefix);
      }
      running[pid] = next++;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const std::size_t i = running[pid];
      running.erase(pid);
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        ++done;
      } else if (failure.empty()) {
        failure = name(i) + (WIFSIGNALED(status)
                                 ? " was killed by signal " + std::to_string(WTERMSIG(status))
                                 : " failed (see above)");
      }
      tick(done, true);
      continue;
    }
    tick(done, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::close(fd);
  if (!failure.empty()) throw std::runtime_error(failure);
}

}  // namespace multigoal::comparison
