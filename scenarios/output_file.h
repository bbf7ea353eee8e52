// Output files appear whole or not at all: content goes to a temporary name beside the target and
// is renamed over it when complete.
#pragma once

#include <string>

namespace offroad::scenarios {

// Throws InputError when the folder of `path` does not exist or is not writable, so that a run can
// refuse before it starts.
void check_writable(const std::string& option, const std::string& path);

// A temporary path beside `path` ("out.csv" -> "out.csv.tmp-<pid>").
std::string temporary_beside(const std::string& path);

// Writes `content` to `path` atomically. Throws std::runtime_error on an I/O failure.
void write_file_atomically(const std::string& path, const std::string& content);

// Renames a finished temporary file into place. Throws std::runtime_error.
void commit_file(const std::string& temporary, const std::string& path);

}  // namespace offroad::scenarios
