// Output files and the relation cache under hostile paths: every output goes through one
// atomic writer that leaves no temporary file on any failure, an unwritable --out is found
// before the work starts, and a cache path that is a FIFO or a folder is rebuilt around.
#include <sys/stat.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "tests/support.hpp"

using duet::test::run_duet;
using duet::test::source_path;
namespace fs = std::filesystem;

namespace {

// Every entry of `dir` (recursively) whose name contains ".tmp".
int temporary_files(const std::string& dir) {
  int count = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    count += e.path().filename().string().find(".tmp") != std::string::npos;
  return count;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

TEST_CASE("the atomic writer leaves no temporary file on any failure", "[app]") {
  const std::string dir = duet::test::temp_dir("writer");
  fs::create_directories(dir + "/folder");
  CHECK_THROWS_AS(duet::write_file_atomic(dir + "/folder", "x"), duet::InputError);
  CHECK_THROWS_AS(duet::write_file_atomic(dir + "/folder/", "x"), duet::InputError);
  CHECK_THROWS_AS(duet::write_file_atomic("", "x"), duet::InputError);
  std::ofstream(dir + "/plain") << "a file";
  CHECK_THROWS_AS(duet::write_file_atomic(dir + "/plain/below.json", "x"), duet::InputError);
  CHECK_THROWS_AS(duet::check_writable(dir + "/folder"), duet::InputError);
  CHECK_THROWS_AS(duet::check_writable(dir + "/plain/below.json"), duet::InputError);
  CHECK_NOTHROW(duet::check_writable(dir + "/new/sub/file.json"));
  CHECK_FALSE(fs::exists(dir + "/new/sub/file.json"));
  duet::write_file_atomic(dir + "/ok.json", "{}\n");
  CHECK(duet::test::read_text(dir + "/ok.json") == "{}\n");
  CHECK(temporary_files(dir) == 0);
}

TEST_CASE("a full disk fails the write with a one-line error and no temporary file", "[app]") {
  // A file size limit of 1 block stands in for a full disk (the write fails with EFBIG);
  // SIGXFSZ is ignored so that the process sees the error instead of being killed.
  const std::string dir = duet::test::temp_dir("full");
  const std::string cmd = "sh -c \"trap '' XFSZ; ulimit -f 1; exec " + std::string(DUET_BINARY) +
                          " generate paper102 --out " + dir + "/p.json\" 2>" + dir + "/err.txt";
  const int status = std::system(cmd.c_str());
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  const std::string err = duet::test::read_text(dir + "/err.txt");
  CHECK(err.find("cannot write the file") != std::string::npos);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(dir + "/p.json"));
  CHECK(temporary_files(dir) == 0);
}

TEST_CASE("an unwritable --out is reported before the work, not after it", "[app]") {
  const std::string dir = duet::test::temp_dir("unwritable");
  fs::create_directories(dir + "/folder");
  const std::string tiny = source_path("tests/data/tiny.json");
  const auto t0 = std::chrono::steady_clock::now();
  // The search would run 30 s; the error must come at once.
  const auto r =
      run_duet("solve " + tiny + " --time-limit 30 --quiet --no-cache --out " + dir + "/folder");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("folder") != std::string::npos);
  CHECK(seconds_since(t0) < 5.0);
  const auto plot = run_duet("plot " + tiny + " " + tiny + " --out ''");
  CHECK(plot.exit_code == 1);
  CHECK(plot.err.find("--out: empty file name") != std::string::npos);
  CHECK(temporary_files(dir) == 0);
}

TEST_CASE("a FIFO or a folder at the cache path is rebuilt around, never waited on", "[app]") {
  const std::string dir = duet::test::temp_dir("cachepath");
  const std::string tiny = source_path("tests/data/tiny.json");
  const auto first = run_duet("info " + tiny + " --json --cache-dir " + dir);
  REQUIRE(first.exit_code == 0);
  std::string cache_file;
  for (const auto& e : fs::directory_iterator(dir)) cache_file = e.path().string();
  REQUIRE_FALSE(cache_file.empty());

  fs::remove(cache_file);
  REQUIRE(::mkfifo(cache_file.c_str(), 0644) == 0);
  const auto t0 = std::chrono::steady_clock::now();
  // `timeout` so that a regression fails the test instead of hanging the suite.
  const auto timed = std::system(("timeout 20 " + std::string(DUET_BINARY) + " info " + tiny +
                                  " --cache-dir " + dir + " >/dev/null 2>&1")
                                     .c_str());
  CHECK(WEXITSTATUS(timed) == 0);
  CHECK(seconds_since(t0) < 15.0);

  fs::remove(cache_file);
  fs::create_directories(cache_file);
  const auto folder = run_duet("info " + tiny + " --cache-dir " + dir);
  CHECK(folder.exit_code == 0);
  CHECK(fs::is_directory(cache_file));
  CHECK(temporary_files(dir) == 0);
}

TEST_CASE("a default output path made from an instance name stays in its folder", "[app]") {
  CHECK(duet::file_name_part("paper102") == "paper102");
  CHECK(duet::file_name_part("random-500_s1.v2") == "random-500_s1.v2");
  CHECK(duet::file_name_part("../../etc/cell") == ".._.._etc_cell");
  CHECK(duet::file_name_part("..") == "_");
  CHECK(duet::file_name_part("") == "_");
  CHECK(duet::file_name_part("a b\\c") == "a_b_c");
}
