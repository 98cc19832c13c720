#pragma once

// acrl-cli and the cluster's scripts run as separate processes by the cluster suites, their
// output captured: a shell command line with its stdout and stderr sent to files.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/io/text_file.h"

namespace acrl::test {

struct ProcessResult {
  int code = -1;  ///< exit status, or -1 if the process did not exit normally
  std::string out;
  std::string err;
};

inline std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Runs `command` (a shell command line) with stdout and stderr captured under `scratch`.
inline ProcessResult runShell(const std::string& command, const std::filesystem::path& scratch) {
  const std::filesystem::path outFile = scratch / "process-stdout.txt";
  const std::filesystem::path errFile = scratch / "process-stderr.txt";
  const std::string line = "(" + command + ") >" + shellQuoted(outFile.string()) + " 2>" +
                           shellQuoted(errFile.string()) + " </dev/null";
  const int status = std::system(line.c_str());
  ProcessResult result;
  if (status != -1 && WIFEXITED(status)) result.code = WEXITSTATUS(status);
  result.out = readTextFile(outFile);
  result.err = readTextFile(errFile);
  return result;
}

/// `acrl-cli ARGS` (ARGS already quoted for the shell), with `env` ("NAME=value ...") before it.
inline ProcessResult runCli(const std::string& args, const std::filesystem::path& scratch,
                            const std::string& env = "") {
  return runShell((env.empty() ? "" : env + " ") + shellQuoted(ACRL_CLI_PATH) + " " + args,
                  scratch);
}

}  // namespace acrl::test
