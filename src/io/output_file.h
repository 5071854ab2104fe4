#pragma once
// The one rule for every file a run writes (docs/faults.md): it is written as NAME.partial and
// renamed to NAME only when the whole run completed. A run that fails, runs out of disk or is
// stopped by a signal leaves only NAME.partial files, so nothing of it looks complete.
//
// While a run is active (a RunOutputs object exists), closing a file only closes it and the run's
// finish stage renames every file at once (RunOutputs::commit). Without a run (tools, tests), a
// file is renamed as soon as it was closed without error.
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace vw::io {

// A file could not be created or written (no space left, file too large, permissions); the
// message names the file and the system's reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kPartialSuffix = ".partial";

// The files of the run in progress. One run at a time per process.
class RunOutputs {
 public:
  RunOutputs();  // becomes the active run; throws std::logic_error when another one is
  ~RunOutputs();
  RunOutputs(const RunOutputs&) = delete;
  RunOutputs& operator=(const RunOutputs&) = delete;

  static RunOutputs* active();

  // An output file (its final path) now being written as PATH.partial.
  void add(const std::string& path);
  // Renames every PATH.partial to PATH (the run is complete). Throws OutputError naming the file.
  void commit();
  // Removes every PATH.partial: the run stopped before its first step (a configuration error),
  // so it leaves nothing behind.
  void discard();
  std::vector<std::string> paths() const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> paths_;
};

// One output file: created as PATH.partial (with missing parent folders), written through the
// checked calls below, which throw OutputError naming the file on the first failed write.
class OutputFile {
 public:
  explicit OutputFile(std::string path);
  ~OutputFile();  // closes without renaming (an unfinished file stays PATH.partial)
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(const void* data, std::size_t size);
  void write(const std::string& text) { write(text.data(), text.size()); }
  void print(const char* format, ...) __attribute__((format(printf, 2, 3)));
  void flush();
  // Flushes and closes; throws OutputError when the data did not reach the file. Then renamed
  // by the active run's commit(), or at once when no run is active. Idempotent.
  void close();
  bool is_open() const { return file_ != nullptr; }
  // For libraries that write to a FILE* themselves (libpng); check with close().
  std::FILE* stream() { return file_; }

  const std::string& path() const { return path_; }
  std::string partial_path() const { return path_ + kPartialSuffix; }

 private:
  [[noreturn]] void fail(const char* what, int error_number);

  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace vw::io
