// One writer per output directory. Every command that writes into an --out directory
// (simulate, optimize, pareto, fit, bench) holds an exclusive lock on DIR/hydroride.lock
// for its whole run; a second command on the same directory stops at once with an
// InputError naming the directory and the process that holds it (exit code 2), so two
// runs can never interleave their rows in one evaluations.csv or their result files.
//
// The lock is an advisory flock(2) on the file, which the kernel releases when its holder
// ends however it ends (exit, crash, SIGKILL): a lock file left behind by a killed run
// never blocks the next one, and is not removed (removing it would race with a command
// that has just opened it). The file holds the holder's pid and command, for the message.
//
// On one host this is exact. On a shared file system it holds as far as the file system
// carries flock between hosts: NFSv4 and Linux NFSv3 clients (with lockd) map it to POSIX
// byte-range locks the server sees, so it holds across hosts; Lustre mounted with
// `-o flock` and GPFS do too; Lustre with `localflock` or other file systems that keep
// flock per host do not. A file system that refuses locks altogether (ENOLCK,
// EOPNOTSUPP, ENOSYS) gets a warning on stderr and the run goes on unlocked.
//
// Taking the lock also removes the temporary files a killed writer left behind
// (atomic_file.hpp): while the lock is held no other command can be writing them.
// Under mpirun only rank 0 runs the command, so only rank 0 locks and writes.
#pragma once

#include <filesystem>
#include <string>

namespace hydroride::studies {

class RunDirectoryLock {
 public:
  // Creates `dir` and locks it for `command` ("optimize"), or throws InputError:
  // "DIR: in use by another hydroride command (pid 1234, optimize); wait for it to end
  // or choose another --out".
  RunDirectoryLock(const std::filesystem::path& dir, const std::string& command);
  ~RunDirectoryLock();
  RunDirectoryLock(const RunDirectoryLock&) = delete;
  RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;

  static constexpr const char* kFileName = "hydroride.lock";

 private:
  int fd_ = -1;
};

}  // namespace hydroride::studies
