// Runs the built pipeflow executable for command-line tests.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace pf::app::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

inline std::string pipeflow_binary() { return std::string(PIPEFLOW_BINARY_DIR) + "/app/pipeflow"; }

// `environment` goes before the command, e.g. "TMPDIR=/x ".
inline CommandResult run_pipeflow(const std::string& arguments,
                                  const std::string& environment = "") {
  const std::string command = environment + pipeflow_binary() + " " + arguments + " 2>&1";
  CommandResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

inline std::string write_temp_file(const std::string& name, const std::string& text) {
  const std::string path = std::string(PIPEFLOW_BINARY_DIR) + "/tests/" + name;
  std::ofstream(path) << text;
  return path;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline int count_lines(const std::string& path) {
  std::ifstream in(path);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

// Starts `program arguments...`, waits (up to 30 s) until `csv` holds more than
// `lines` lines, sends SIGINT and returns the exit code (128 + signal if killed).
inline int run_and_interrupt(const std::string& program, const std::vector<std::string>& arguments,
                             const std::string& csv, long lines) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(program.c_str(), argv.data());
    _exit(127);
  }
  for (int k = 0; k < 600; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::ifstream in(csv);
    if (std::count(std::istreambuf_iterator<char>(in), {}, '\n') > lines) break;
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace pf::app::testing
