// Result files written whole or not at all. A reader (a later `simulate --design`, a
// plot script, a person) sees the previous file or the new one, never half of one, even
// when the writer is killed or the disk fills: the text goes to a temporary file in the
// same directory (".<name>.hydroride-tmp.<pid>"), which is flushed to the disk (fsync),
// checked (every write, fsync and close, and its size), and only then renamed over the
// old file; the directory is fsynced so the rename itself survives a crash. Any failure
// is an InputError naming the file and the system's reason ("No space left on device",
// "File too large"), the temporary file is removed, and the old file is left as it was.
//
// The append-only logs (evaluations.csv) are not written this way: they grow row by row
// and a torn last row is cut off on --resume (evaluation_log.hpp).
//
// Test hook: with HYDRORIDE_TEST_STOP_BEFORE_RENAME=<file name> in the environment, the
// process stops itself (SIGSTOP) when a file of that name is written, checked and about
// to be renamed, so a test can kill it at the worst moment or let it go on (SIGCONT).
// Nothing else reads the variable; unset, it costs one getenv per file.
#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <string_view>

namespace hydroride::studies {

class AtomicFile {
 public:
  // Creates the parent directories and the temporary file; throws InputError naming
  // `file` when either cannot be made.
  explicit AtomicFile(std::filesystem::path file);
  // Not committed: the temporary file is removed and `file` is untouched.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream();
  // Flushes, fsyncs, checks and renames over `file`; throws InputError naming `file`
  // and the error. Call once; nothing may be written after it.
  void commit();

  const std::filesystem::path& file() const { return file_; }

 private:
  class Buffer;
  std::filesystem::path file_, temporary_;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
  bool committed_ = false;
};

// The whole text of `file`, written through an AtomicFile.
void write_file_atomically(const std::filesystem::path& file, std::string_view text);

// Whether `name` is one of AtomicFile's temporary files (a killed writer leaves one).
bool is_atomic_temporary(const std::filesystem::path& name);

}  // namespace hydroride::studies
