// AtomicFile (atomic_file.hpp): a stream buffer over the temporary file's descriptor that
// keeps the first write error, and the flush-check-rename of commit().
#include "hydroride/studies/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

#include "hydroride/input_error.hpp"

namespace hydroride::studies {

namespace {

constexpr std::string_view kTemporaryMark = ".hydroride-tmp.";

[[noreturn]] void fail(const std::filesystem::path& file, int error) {
  throw InputError(file.string() + ": cannot write the file (" + std::strerror(error) + ")");
}

// Best effort: the rename is durable once its directory is; some file systems refuse
// fsync on a directory (EINVAL), and the file itself is already safe then.
void sync_directory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

// Writes through to the descriptor in 64 KiB pieces; after the first failure it keeps
// the error and drops the rest, so commit() reports the first reason.
class AtomicFile::Buffer final : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd), data_(1 << 16) { setp(data_.data(), data_.data() + data_.size()); }

  int fd() const { return fd_; }
  int error() const { return error_; }
  std::size_t written() const { return written_; }
  // Writes what is buffered; false (and error() set) on failure.
  bool drain() {
    const char* at = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    while (left > 0 && error_ == 0) {
      const ssize_t n = ::write(fd_, at, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error_ = n < 0 ? errno : EIO;
        break;
      }
      at += n;
      left -= static_cast<std::size_t>(n);
      written_ += static_cast<std::size_t>(n);
    }
    setp(data_.data(), data_.data() + data_.size());
    return error_ == 0;
  }
  void close_descriptor() { fd_ = -1; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  int fd_;
  std::vector<char> data_;
  int error_ = 0;
  std::size_t written_ = 0;
};

AtomicFile::AtomicFile(std::filesystem::path file) : file_(std::move(file)) {
  const std::filesystem::path dir = file_.parent_path();
  if (!dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error) fail(file_, error.value());
  }
  std::string name = ".";
  name += file_.filename().string();
  name += kTemporaryMark;
  name += std::to_string(::getpid());
  temporary_ = dir / name;
  ::unlink(temporary_.c_str());  // one this process left before (a failed earlier attempt)
  const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) fail(file_, errno);
  buffer_ = std::make_unique<Buffer>(fd);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
}

AtomicFile::~AtomicFile() {
  if (buffer_ && buffer_->fd() >= 0) ::close(buffer_->fd());
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
}

std::ostream& AtomicFile::stream() { return *stream_; }

void AtomicFile::commit() {
  stream_->flush();
  const int fd = buffer_->fd();
  int error = buffer_->drain() ? 0 : buffer_->error();
  struct stat status {};
  if (error == 0 && ::fstat(fd, &status) != 0) error = errno;
  // A short file with no error reported would be a bug of ours or of the file system.
  if (error == 0 && static_cast<std::size_t>(status.st_size) != buffer_->written()) error = EIO;
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  const int closed = ::close(fd);
  buffer_->close_descriptor();
  if (error == 0 && closed != 0) error = errno;
  if (error != 0) fail(file_, error);  // the destructor removes the temporary file

  if (const char* stop = std::getenv("HYDRORIDE_TEST_STOP_BEFORE_RENAME"); stop && file_.filename() == stop)
    ::raise(SIGSTOP);

  if (::rename(temporary_.c_str(), file_.c_str()) != 0) fail(file_, errno);
  committed_ = true;
  sync_directory(file_.parent_path());
}

void write_file_atomically(const std::filesystem::path& file, std::string_view text) {
  AtomicFile out(file);
  out.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  out.commit();
}

bool is_atomic_temporary(const std::filesystem::path& name) {
  const std::string text = name.filename().string();
  return !text.empty() && text[0] == '.' && text.find(kTemporaryMark) != std::string::npos;
}

}  // namespace hydroride::studies
