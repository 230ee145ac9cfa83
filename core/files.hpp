#pragma once
// Reading and writing whole files, for every format duet reads or writes. Every output goes
// through write_file_atomic, so no command ever leaves a half-written file or a stray .tmp.
#include <string>

namespace duet {

// The whole file; throws InputError(path, "cannot read ...") when it cannot be read or is a
// folder. A pipe is read to its end.
std::string read_text_file(const std::string& path);

// Writes `text` to `path` atomically: a temporary file in the same folder, then a rename,
// so that a crash or a stop never leaves a half-written file. Creates missing folders.
// Throws InputError(path, ...) when the file cannot be written (empty path, a folder, a full
// disk, no permission); the temporary file is removed on every failure.
void write_file_atomic(const std::string& path, const std::string& text);

// Checks, before any long computation, that write_file_atomic(path, ...) can succeed: the path
// is not empty and not a folder, its folder exists or can be created, and a file can be created
// in it. Creates missing folders; leaves no file behind. Throws the same InputError the write
// would throw.
void check_writable(const std::string& path);

// `name` (an instance name) made safe as one component of a path: every byte but letters,
// digits, '.', '-' and '_' becomes '_', and "", "." and ".." become "_", so that a default
// output path built from a name never leaves its folder.
std::string file_name_part(const std::string& name);

}  // namespace duet
