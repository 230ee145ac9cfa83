#pragma once
// Shared test helpers: paths into the source tree and running the duet binary.
#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace duet::test {

inline std::string source_path(const std::string& relative) {
  return std::string(DUET_SOURCE_DIR) + "/" + relative;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh empty folder under the system temp dir, unique per call.
inline std::string temp_dir(const std::string& tag) {
  static int counter = 0;
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("duet-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `duet ARGS` through the shell; stdout and stderr are captured separately.
inline RunResult run_duet(const std::string& args) {
  const std::string err_file = temp_dir("stderr") + "/err.txt";
  const std::string cmd = std::string(DUET_BINARY) + " " + args + " 2>" + err_file;
  RunResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_text(err_file);
  return r;
}

}  // namespace duet::test
