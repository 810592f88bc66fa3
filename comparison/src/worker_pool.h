#pragma once
// A pool of forked worker processes appending to one file (internal to the comparison).
#include <cstddef>
#include <functional>
#include <string>

namespace multigoal::comparison {

/// \brief Runs `job(i)` for every i below `count` in up to `workers` worker processes, one
/// forked per job, and appends the text each returns to `path` in one write under an exclusive
/// flock: a job's output is in the file whole or not at all. A process per job because Debian's
/// sequential MUMPS (under Ipopt) keeps global state, so two optimiser runs cannot share a
/// process, and so that one job's crash cannot take the others with it; workers die with the
/// parent (PR_SET_DEATHSIG). A job's text is on disk (fsync) before the next job's is appended.
/// After the first failure no job starts; the running ones finish, then one exception tells the
/// first failed job (`name(i)`) and its message, in one line: DataError when the job threw one
/// (or a file system error: a full disk), so that the command exits as for bad data, else
/// runtime_error. `tick(done, force)` is called from the calling process every 20 ms and
/// whenever a job ends (force).
void runInWorkers(std::size_t count, int workers, const std::string& path,
                  const std::function<std::string(std::size_t)>& job,
                  const std::function<std::string(std::size_t)>& name,
                  const std::function<void(std::size_t done, bool force)>& tick);

}  // namespace multigoal::comparison
