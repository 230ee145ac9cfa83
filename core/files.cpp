#include "core/files.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "core/errors.hpp"

namespace duet {
namespace {

namespace fs = std::filesystem;

// A temporary name beside the target, unique per process and call, so that two writers of one
// path (parallel sweeps) never write into each other's temporary file.
fs::path temporary_path(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  return target.string() + ".tmp." + std::to_string(::getpid()) + "." +
         std::to_string(counter.fetch_add(1));
}

// The checks both the write and check_writable make before touching the disk.
fs::path writable_target(const std::string& path) {
  if (path.empty()) throw InputError("--out", "empty file name");
  const fs::path target(path);
  if (!target.has_filename()) throw InputError(path, "names a folder, not a file");
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw InputError(path, "is a folder, not a file");
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw InputError(path, "cannot create its folder (" + ec.message() + ")");
  }
  return target;
}

// Writes `text` to `file` with C stdio so that every error (a full disk, a file size limit)
// is seen, including the one close reports; returns the error number, 0 on success.
int write_all(const fs::path& file, const std::string& text) {
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (!out) return errno ? errno : EIO;
  int error = 0;
  if (!text.empty() && std::fwrite(text.data(), 1, text.size(), out) != text.size())
    error = errno ? errno : EIO;
  if (std::fflush(out) != 0 && !error) error = errno ? errno : EIO;
  if (std::fclose(out) != 0 && !error) error = errno ? errno : EIO;
  return error;
}

}  // namespace

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path, "cannot read the file (no such file)");
  // A pipe is a fine input (`duet verify cell.json <(...)`); a folder is not.
  if (fs::is_directory(status)) throw InputError(path, "cannot read: a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "cannot read the file");
  return ss.str();
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const fs::path target = writable_target(path);
  const fs::path tmp = temporary_path(target);
  std::error_code ec;
  if (const int error = write_all(tmp, text)) {
    fs::remove(tmp, ec);
    throw InputError(path, std::string("cannot write the file (") + std::strerror(error) + ")");
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(path, "cannot write the file (" + ec.message() + ")");
  }
}

std::string file_name_part(const std::string& name) {
  std::string out = name;
  for (char& c : out) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '-' || c == '_';
    if (!safe) c = '_';
  }
  if (out.empty() || out == "." || out == "..") return "_";
  return out;
}

void check_writable(const std::string& path) {
  const fs::path target = writable_target(path);
  const fs::path probe = temporary_path(target);
  std::error_code ec;
  const int error = write_all(probe, "");
  fs::remove(probe, ec);
  if (error)
    throw InputError(path, std::string("cannot write the file (") + std::strerror(error) + ")");
}

}  // namespace duet
