#pragma once
// Reading and writing whole files, for every format duet reads or writes.
#include <string>

namespace duet {

// The whole file; throws InputError(path, "cannot read ...").
std::string read_text_file(const std::string& path);

// Writes `text` to `path` atomically: a temporary file in the same folder, then a rename,
// so that a crash or a stop never leaves a half-written file. Creates missing folders.
// Throws InputError(path, ...) when the file cannot be written.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace duet
