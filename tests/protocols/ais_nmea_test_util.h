#pragma once
// Helpers shared by the NMEA and AIS tests: temp files, running the real decoders, reading the
// sample logs in VW_TEST_DATA_DIR (tests/data, provenance in tests/data/PROVENANCE.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace vw::protocols::test {

inline std::string samples_dir() { return std::string(VW_TEST_DATA_DIR) + "/samples"; }

// Writes `content` to a file in the test temp dir and returns its path. The process id keeps
// the tests of one executable, which CTest runs as parallel processes, apart.
inline std::string write_temp_file(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_" + name;
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

// Runs a shell command and returns its standard output.
inline std::string run_command(const std::string& command, int* status = nullptr) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int rc = ::pclose(pipe);
  if (status) *status = rc;
  return out;
}

inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// True if the file has a line equal to `line` (CR stripped).
inline bool file_has_line(const std::string& path, const std::string& line) {
  for (const auto& l : split_lines(read_file(path))) {
    if (l == line) return true;
  }
  return false;
}

// Unix time of a UTC calendar time, through the C library (independent of our encoder).
inline double unix_time(int year, int month, int day, int hour, int minute, double second) {
  std::tm t{};
  t.tm_year = year - 1900;
  t.tm_mon = month - 1;
  t.tm_mday = day;
  t.tm_hour = hour;
  t.tm_min = minute;
  t.tm_sec = 0;
  return static_cast<double>(::timegm(&t)) + second;
}

inline std::string strip_crlf(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

}  // namespace vw::protocols::test
