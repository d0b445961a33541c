// RunDirectoryLock (run_lock.hpp): flock on DIR/hydroride.lock, the holder's pid in it.
#include "hydroride/studies/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <system_error>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/atomic_file.hpp"

namespace hydroride::studies {

namespace {

// "1234 optimize" as the holder wrote it; empty when it has not written it yet.
std::string holder_of(int fd) {
  char text[128] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string holder = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string();
  while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
  return holder;
}

void remove_stale_temporaries(const std::filesystem::path& dir) {
  std::error_code error;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, error);
       !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
    // DIR and its sub-directories (the time series), no deeper: --out . must stay cheap.
    if (it.depth() >= 1 && it->is_directory(error)) it.disable_recursion_pending();
    if (it->is_regular_file(error) && is_atomic_temporary(it->path())) {
      std::error_code ignored;
      std::filesystem::remove(it->path(), ignored);
    }
  }
}

}  // namespace

RunDirectoryLock::RunDirectoryLock(const std::filesystem::path& dir, const std::string& command) {
  std::error_code made;
  std::filesystem::create_directories(dir, made);
  if (made) throw InputError(dir.string() + ": cannot create the output directory (" + made.message() + ")");
  const std::filesystem::path file = dir / kFileName;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0)
    throw InputError(file.string() + ": cannot open the lock file of the output directory (" +
                     std::strerror(errno) + ")");
  int result;
  do {
    result = ::flock(fd_, LOCK_EX | LOCK_NB);
  } while (result != 0 && errno == EINTR);
  if (result != 0) {
    const int error = errno;
    if (error == EWOULDBLOCK) {
      std::string holder = holder_of(fd_);
      ::close(fd_);
      fd_ = -1;
      const auto space = holder.find(' ');
      const std::string who = holder.empty() ? "pid unknown"
                              : space == std::string::npos
                                  ? "pid " + holder
                                  : "pid " + holder.substr(0, space) + ", " + holder.substr(space + 1);
      throw InputError(dir.string() + ": in use by another hydroride command (" + who +
                       "); wait for it to end or choose another --out");
    }
    // No lock to be had here (some shared file systems): say so, and go on.
    std::cerr << "hydroride: warning: " << dir.string() << ": the file system gives no lock ("
              << std::strerror(error) << "); make sure no other command writes into this directory\n";
    return;
  }
  const std::string holder = std::to_string(::getpid()) + " " + command + "\n";
  // The holder's name is for messages only: a failure to record it does not stop the run.
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t ignored = ::pwrite(fd_, holder.data(), holder.size(), 0);
  }
  remove_stale_temporaries(dir);
}

RunDirectoryLock::~RunDirectoryLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace hydroride::studies
