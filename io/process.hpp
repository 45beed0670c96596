// Other programs (gnuplot, ffmpeg), started from an argument vector, never through a shell.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace evonav::io {

// Runs `argv` (searched on PATH) in `dir` (empty: this process's folder) with its input and output on /dev/null,
// and waits for it. Returns its exit code, -1 if it could not start, or 128 + the signal that killed it.
int run_program(const std::vector<std::string>& argv, const std::string& dir = "");

// A program that reads what this process writes to its standard input (an encoder fed raw frames); its output
// goes to /dev/null. Throws std::runtime_error naming the program if it cannot start. A program that exits early
// makes write() return false rather than killing this process with SIGPIPE.
class ProgramInput {
 public:
  explicit ProgramInput(const std::vector<std::string>& argv);
  ~ProgramInput();  // closes the pipe and waits, if finish() was not called
  ProgramInput(const ProgramInput&) = delete;
  ProgramInput& operator=(const ProgramInput&) = delete;

  bool write(const void* data, std::size_t size);
  // Closes the pipe and waits: the exit code as run_program gives it.
  int finish();

 private:
  int fd_ = -1;
  int pid_ = -1;
};

}  // namespace evonav::io
