#include "io/output_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdarg>
#include <cstring>
#include <filesystem>
#include <utility>

namespace vw::io {
namespace {

namespace fs = std::filesystem;

std::mutex active_mutex;
RunOutputs* active_run = nullptr;

void rename_partial(const std::string& path) {
  std::error_code ec;
  fs::rename(path + kPartialSuffix, path, ec);
  if (ec)
    throw OutputError(path + kPartialSuffix + ": cannot rename to its final name: " + ec.message());
}

}  // namespace

// ---- RunOutputs ------------------------------------------------------------------------------

RunOutputs::RunOutputs() {
  std::lock_guard lock(active_mutex);
  if (active_run) throw std::logic_error("another run's outputs are still open in this process");
  active_run = this;
}

RunOutputs::~RunOutputs() {
  std::lock_guard lock(active_mutex);
  if (active_run == this) active_run = nullptr;
}

RunOutputs* RunOutputs::active() {
  std::lock_guard lock(active_mutex);
  return active_run;
}

void RunOutputs::add(const std::string& path) {
  std::lock_guard lock(mutex_);
  const std::string normal = fs::absolute(path).lexically_normal().string();
  for (const auto& p : paths_) {
    if (fs::absolute(p).lexically_normal().string() == normal) {
      throw OutputError(path + ": written by two outputs of the run; give each its own file name");
    }
  }
  paths_.push_back(path);
}

void RunOutputs::commit() {
  for (const auto& p : paths()) rename_partial(p);
  std::lock_guard lock(mutex_);
  paths_.clear();
}

void RunOutputs::discard() {
  for (const auto& p : paths()) {
    std::error_code ec;
    fs::remove(p + kPartialSuffix, ec);
  }
  std::lock_guard lock(mutex_);
  paths_.clear();
}

std::vector<std::string> RunOutputs::paths() const {
  std::lock_guard lock(mutex_);
  return paths_;
}

// ---- OutputFile ------------------------------------------------------------------------------

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  RunOutputs* run = RunOutputs::active();
  if (run) run->add(path_);  // before creating: a clash must not truncate the other's file
  const fs::path parent = fs::path(path_).parent_path();
  std::error_code ec;
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec) {
    throw OutputError(partial_path() + ": cannot create its folder " + parent.string() + ": " +
                      ec.message());
  }
  file_ = std::fopen(partial_path().c_str(), "wb");
  if (!file_) fail("cannot create", errno);
  // A file of an earlier run under the final name would look like this run's output.
  if (run && fs::is_regular_file(path_, ec)) fs::remove(path_, ec);
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
}

void OutputFile::fail(const char* what, int error_number) {
  throw OutputError(partial_path() + ": " + what + ": " +
                    (error_number ? std::strerror(error_number) : "unknown error"));
}

void OutputFile::write(const void* data, std::size_t size) {
  if (!file_) throw OutputError(partial_path() + ": written after it was closed");
  if (size > 0 && std::fwrite(data, 1, size, file_) != size) fail("write failed", errno);
}

void OutputFile::print(const char* format, ...) {
  if (!file_) throw OutputError(partial_path() + ": written after it was closed");
  std::va_list args;
  va_start(args, format);
  const int n = std::vfprintf(file_, format, args);
  va_end(args);
  if (n < 0) fail("write failed", errno);
}

void OutputFile::flush() {
  if (file_ && std::fflush(file_) != 0) fail("write failed", errno);
}

void OutputFile::close() {
  if (!file_) return;
  std::FILE* f = std::exchange(file_, nullptr);
  const bool had_error = std::ferror(f) != 0;
  errno = 0;
  const bool flushed = std::fflush(f) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(f) == 0;
  const int close_errno = errno;
  if (had_error || !flushed || !closed) fail("write failed", !flushed ? flush_errno : close_errno);
  if (!RunOutputs::active()) rename_partial(path_);
}

}  // namespace vw::io
