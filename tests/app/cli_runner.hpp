// Runs the built pipeflow executable for command-line tests.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace pf::app::testing
